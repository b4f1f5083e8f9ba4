#include "io/auto_settings.hpp"

#include <string>

namespace riprap::io {

namespace {

using OrderedJson = nlohmann::ordered_json;

// Evidence: bench/ladder on samples/paper-2.00.json (277 stones, 2.00 m/s, koch_hill_cfdem drag),
// page bench/ladder/results/paper-2.00/ladder.html (ladder.json beside it; docs/dem.md "Run time
// against error"). Reference: DEM step 0.05 x Rayleigh time, fluid load every substep, outer
// step 2.5 ms: 47.5 s. The automatic settings: 6.1 s (0.13 of the reference), largest class
// error 0.33 % on mean drift x and 0.30 % on mean settling time. Another packing of the same
// load (seed 2) differs from the reference by 2.57 % and 2.37 %. Wall times on the shared
// machine scatter widely (5 and 100 frames/s do the same stepping as auto: 8.5 s and 11.4 s
// against 6.1 s). Every number in the strings below is one of that page.
constexpr const char* kEvidence =
    "bench/ladder, samples/paper-2.00.json (277 stones): the automatic settings ran in 0.13 of "
    "the reference's time (6.1 s against 47.5 s) with the largest class error 0.33 % on mean "
    "drift x and 0.30 % on mean settling time; another packing of the same load (seed 2) "
    "differs from the reference by 2.57 % and 2.37 % (docs/dem.md \"Run time against error\")";
constexpr const char* kDemStep =
    "; fixed steps of 0.5 and 0.9 x the Rayleigh time were within target too (0.66 % and "
    "0.41 %) at 0.07 and 0.05 of the reference's time, but without the Hertz bound that keeps "
    "fast impacts stable, which this ladder does not test: not taken";
constexpr const char* kLoadTolerance =
    "; 0.05 was within target (0.30 %) at 7.7 s, 0 (every substep) cost 2.6 x auto (15.8 s) "
    "for no gain";
constexpr const char* kOuterStep = "; 0.0025 s and 0.04 s: 0.12 % and 0.41 %";
constexpr const char* kSleep = "; off: the same landings (0.33 %) in 1.9 x the time (11.7 s)";
constexpr const char* kStiffness =
    "never scaled automatically: the scene's modulus is the rock's. bench/ladder on "
    "samples/paper-2.00.json: E / 10 was within target (0.75 % on mean drift) at 0.06 of the "
    "reference's time; E / 100 and E / 1000 were stopped by the overlap guard (overlap above "
    "5 % of the radius)";
constexpr const char* kPoints =
    "point particles on samples/paper-2.00.json missed the contact reference by 13.11 % on "
    "class mean drift (no collisions), at any relaxation fraction from 0.01 to 0.2";

// Evidence of the two-way tier: bench_ladder --two-way on samples/paper-2.00.json, page
// bench/ladder/results/paper-2.00-two-way/ladder.html (ladder.json beside it; docs/dem.md "The
// two-way tier"). Times are CPU time (one thread) less the one-way companion each two-way run
// includes. Reference: cell 0.5 x auto (0.2258 m asked, 0.2252 m on the grid) and dt_max
// 0.00625 s: 494.2 s; the same cell at dt_max 0.0125 s: 0.85 % / 0.89 % (mean drift x / mean
// settling time). Cell 2 d50 = 0.4515 m at dt_max 0.05 s (auto until this ladder): 9.7 s (0.020),
// 1.53 % / 3.78 %; at dt_max 0.025 s (auto now): 12.7 s (0.026), 1.88 % / 1.09 %.
// Cells 0.5, 0.7, 1.41, 2 x auto at dt_max 0.05 s: 2.16 / 2.99, 1.82 / 3.15, 2.54 / 2.31,
// 5.13 / 1.52 %. dt_max 0.1, 0.025, 0.0125 s at the auto cell: 1.29 / 3.75, 1.88 / 1.09 (12.7 s,
// 0.026), 2.71 / 1.33 %. Oseen: 2.34 / 4.13 %. Centre-cell mapping: stopped by the overlap
// guard at the auto cell; at 2 x, 7.24 % from its kernel twin. Seed 2: 7.47 / 5.79 %. One-way
// with contacts: 57.48 / 47.68 %. Every number in the strings below is one of that page.
constexpr const char* kTwoWayLadder =
    "bench_ladder --two-way, samples/paper-2.00.json (277 stones), against the two-way "
    "reference (cell 0.5 x auto, dt_max 0.00625 s; 494.2 s of CPU time; at twice its step it "
    "moves by 0.85 % on mean drift x and 0.89 % on mean settling time): ";
constexpr const char* kCellSize =
    "the automatic cell (2 d50 = 0.45 m there) at dt_max 0.025 s was 1.88 % off on mean drift x "
    "and 1.09 % on mean settling time, within the 2 % target, at 0.026 of the reference's CPU "
    "time (12.7 s); at dt_max 0.05 s every cell from 0.5 to 1 x is 3.0-3.8 % off on settling "
    "time (the step's error) and on mean drift 0.5 to 1.41 x are 1.5-2.5 % off and 2 x 5.13 %: "
    "finer cells gain nothing and the rule max(2 d50, (V_box / 60000)^(1/3)) stays "
    "(docs/dem.md \"The two-way tier\")";
constexpr const char* kDtMax =
    "default 0.025 s (the step is min(CFL 0.8, dt_max)): within the 2 % target on both (1.88 % "
    "on mean drift x, 1.09 % on mean settling time) at 0.026 of the reference's CPU time; 0.05 s "
    "(the default before this ladder): 1.53 % and 3.78 %, outside it; 0.0125 s: 2.71 % and "
    "1.33 %; 0.1 s: 1.29 % and 3.75 %";
constexpr const char* kMapping =
    "default kernel (a stone-sized Gaussian); the centre-cell mapping at the automatic cell "
    "(cell / d50 = 2) was stopped by the overlap guard, and at 2 x the cell it landed 7.24 % "
    "from the kernel mapping on mean drift x";
constexpr const char* kSlip =
    "default none; oseen: 2.34 % on mean drift x and 4.13 % on mean settling time, no closer "
    "than none (1.53 % and 3.78 %) at the same cost";

OrderedJson entry(const char* key, OrderedJson value, bool automatic, const std::string& why) {
  return {{"key", key}, {"value", std::move(value)}, {"automatic", automatic}, {"why", why}};
}

}  // namespace

const char* const kTwoWayEvidence =
    "bench_ladder --two-way, samples/paper-2.00.json (277 stones): one-way with contacts landed "
    "57.48 % from the two-way reference on class mean drift x and 47.68 % on mean settling time "
    "(another packing of the same load: 7.47 % and 5.79 %; two-way with the automatic grid and "
    "step: 1.88 % and 1.09 %)";

OrderedJson auto_settings_json(const scene::Scene& sc, bool contacts, bool two_way) {
  const auto& t = sc.contact.dem.time;
  const std::string evidence = kEvidence;
  OrderedJson settings = OrderedJson::array();
  settings.push_back(entry("/contact/model", contacts ? "hertz_mindlin" : "none",
                           sc.contact.automatic,
                           sc.contact.automatic ? "auto: hertz_mindlin when the scene has two "
                                                  "stones or more (they can meet), else none; " +
                                                      std::string(kPoints)
                                                : std::string("set by the scene")));
  if (contacts) {
    const bool auto_step = t.dem_step <= 0.0;
    settings.push_back(entry(
        "/time/dem_step",
        auto_step ? OrderedJson("automatic: min(0.2 x Rayleigh time of the smallest stone, 0.05 x "
                                "Hertz contact time at the current v_max)")
                  : OrderedJson(t.dem_step),
        auto_step,
        auto_step ? "within target; " + evidence + kDemStep
                  : std::string("set by the scene (fixed contact step)")));
    settings.push_back(entry("/time/dem_load_tolerance", t.load_tolerance, true,
                             "default 0.01; " + evidence + kLoadTolerance));
    settings.push_back(entry("/time/outer_step", sc.time.outer_step, true,
                             "default 0.01 s; " + evidence + kOuterStep));
    settings.push_back(entry("/contact/sleep", sc.contact.dem.sleep.enabled, true,
                             "default true: resting stones take no steps; " + evidence + kSleep));
    settings.push_back(
        entry("/material/youngs_modulus", sc.contact.dem.stone.youngs_modulus, false, kStiffness));
  } else {
    settings.push_back(entry("/time/relaxation_fraction", sc.time.relaxation_fraction, true,
                             "default 0.05 x the drag relaxation time; " + std::string(kPoints)));
  }
  const bool coupling_auto = sc.fluid.coupling == coupling::CouplingRequest::automatic;
  settings.push_back(
      entry("/fluid/coupling", two_way ? "two_way" : "one_way", coupling_auto,
            std::string(coupling_auto ? "auto: run.fidelity says why; " : "set by the scene; ") +
                kTwoWayEvidence));
  if (two_way) {
    const std::string ev = kTwoWayLadder;
    const bool cell_auto = sc.fluid.cell_size <= 0.0;
    settings.push_back(entry("/fluid/cell_size",
                             cell_auto ? OrderedJson("automatic: max(2 d50, (V_box / 60000)^(1/3))")
                                       : OrderedJson(sc.fluid.cell_size),
                             cell_auto,
                             cell_auto ? ev + kCellSize : "set by the scene; " + ev + kCellSize));
    settings.push_back(entry("/fluid/dt_max", sc.fluid.dt_max, true, ev + kDtMax));
    settings.push_back(entry("/fluid/mapping",
                             sc.fluid.mapping == coupling::MapMode::centre ? "centre" : "kernel",
                             true, ev + kMapping));
    settings.push_back(
        entry("/fluid/slip_correction",
              sc.fluid.slip_correction == coupling::SlipCorrection::oseen ? "oseen" : "none", true,
              ev + kSlip));
  }
  return {{"target",
           {{"drift", kAutoTarget},
            {"settling", kAutoTarget},
            {"meaning",
             "every size class's mean drift x and mean settling time within this fraction of a "
             "converged reference run of the same scene"}}},
          {"settings", settings}};
}

}  // namespace riprap::io

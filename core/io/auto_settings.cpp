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

// Evidence of the two-way tier: bench_ladder --two-way on samples/paper-2.00.json at commit
// 92bbc9f, page bench/ladder/results/paper-2.00-two-way/ladder.html (ladder.json beside it;
// docs/dem.md "The two-way tier"). Times are CPU time (one thread) less the one-way companion
// each two-way run includes. Reference: cell 0.5 x auto (0.2252 m on the grid) and dt_max
// 0.00625 s: 504.8 s; the same cell at dt_max 0.0125 s: 0.78 % / 0.77 % (mean drift x / mean
// settling time). Auto (cell 2 d50 = 0.4545 m, dt_max 0.025 s): 14.3 s (0.028), 1.90 % / 0.98 %.
// Cells 0.5, 0.7, 1.41, 2 x auto: 2.23 / 2.75, 1.49 / 2.30, 5.10 / 2.11, 7.69 / 3.41 %. dt_max
// 0.1, 0.05, 0.0125 s at the auto cell: 1.39 / 3.89, 1.42 / 3.49, 3.35 / 1.96 %. Oseen: 1.32 /
// 1.84 %. Centre-cell mapping: stopped by the overlap guard at the auto cell; at 2 x, 9.93 %
// from its kernel twin. Seed 2: 4.35 / 3.67 %. One-way with contacts: 57.62 / 47.73 %. Every
// number in the strings below is one of that page.
constexpr const char* kTwoWayLadder =
    "bench_ladder --two-way, samples/paper-2.00.json (277 stones), against the two-way "
    "reference (cell 0.5 x auto, dt_max 0.00625 s; 504.8 s of CPU time; at twice its step it "
    "moves by 0.78 % on mean drift x and 0.77 % on mean settling time): ";
constexpr const char* kCellSize =
    "the automatic cell (2 d50 = 0.45 m there) was 1.90 % off on mean drift x and 0.98 % on "
    "mean settling time, within the 2 % target, at 0.028 of the reference's CPU time (14.3 s); "
    "0.7 x: 1.49 % and 2.30 % at 2.6 x the time, 0.5 x: 2.23 % and 2.75 %, 1.41 x: 5.10 %, 2 x: "
    "7.69 % on mean drift: the rule max(2 d50, (V_box / 60000)^(1/3)) stays (docs/dem.md \"The "
    "two-way tier\")";
constexpr const char* kDtMax =
    "default 0.025 s (the step is min(CFL 0.8, dt_max)): within the 2 % target on both (1.90 % "
    "on mean drift x, 0.98 % on mean settling time) at 0.028 of the reference's CPU time; 0.05 s "
    "(the default before this ladder): 1.42 % and 3.49 %, outside it; 0.0125 s: 3.35 % and "
    "1.96 %; 0.1 s: 1.39 % and 3.89 %";
constexpr const char* kMapping =
    "default kernel (a stone-sized Gaussian); the centre-cell mapping at the automatic cell "
    "(cell / d50 = 2) was stopped by the overlap guard, and at 2 x the cell it landed 9.93 % "
    "from the kernel mapping on mean drift x";
constexpr const char* kSlip =
    "default none; oseen: 1.32 % on mean drift x and 1.84 % on mean settling time, within the "
    "target as none is (1.90 % and 0.98 %) at the same cost, so the ladder does not ask for it";

OrderedJson entry(const char* key, OrderedJson value, bool automatic, const std::string& why) {
  return {{"key", key}, {"value", std::move(value)}, {"automatic", automatic}, {"why", why}};
}

/// A setting whose automatic choice is its default: automatic unless the scene gave the key.
OrderedJson defaulted(const scene::Scene& sc, const char* key, OrderedJson value,
                      const std::string& why) {
  const bool automatic = !sc.gave(key);
  return entry(key, std::move(value), automatic, automatic ? why : "set by the scene; " + why);
}

}  // namespace

const char* const kTwoWayEvidence =
    "bench_ladder --two-way, samples/paper-2.00.json (277 stones): one-way with contacts landed "
    "57.62 % from the two-way reference on class mean drift x and 47.73 % on mean settling time "
    "(another packing of the same load: 4.35 % and 3.67 %; two-way with the automatic grid and "
    "step: 1.90 % and 0.98 %)";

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
    settings.push_back(defaulted(sc, "/time/dem_load_tolerance", t.load_tolerance,
                                 "default 0.01; " + evidence + kLoadTolerance));
    settings.push_back(defaulted(sc, "/time/outer_step", sc.time.outer_step,
                                 "default 0.01 s; " + evidence + kOuterStep));
    settings.push_back(
        defaulted(sc, "/contact/sleep", sc.contact.dem.sleep.enabled,
                  "default true: resting stones take no steps; " + evidence + kSleep));
    settings.push_back(
        entry("/material/youngs_modulus", sc.contact.dem.stone.youngs_modulus, false, kStiffness));
  } else {
    settings.push_back(
        defaulted(sc, "/time/relaxation_fraction", sc.time.relaxation_fraction,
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
    settings.push_back(defaulted(sc, "/fluid/dt_max", sc.fluid.dt_max, ev + kDtMax));
    settings.push_back(defaulted(
        sc, "/fluid/mapping", sc.fluid.mapping == coupling::MapMode::centre ? "centre" : "kernel",
        ev + kMapping));
    settings.push_back(
        defaulted(sc, "/fluid/slip_correction",
                  sc.fluid.slip_correction == coupling::SlipCorrection::oseen ? "oseen" : "none",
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

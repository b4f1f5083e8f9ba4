#include "io/auto_settings.hpp"

#include <string>

namespace riprap::io {

namespace {

using OrderedJson = nlohmann::ordered_json;

// Evidence: bench/ladder on samples/paper-2.00.json (277 stones, 2.00 m/s), page
// bench/ladder/results/paper-2.00/ladder.html (ladder.json beside it; docs/dem.md "Run time
// against error"). Reference: DEM step 0.05 x Rayleigh time, fluid load every substep, outer
// step 2.5 ms: 63.9 s. The automatic settings: 9.6 s (0.15 of the reference), largest class
// error 0.29 % on mean drift x and 0.29 % on mean settling time. Another packing of the same
// load (seed 2) differs from the reference by 1.03 % and 1.51 %. Wall times on the shared
// machine scatter by about 25 % (frames-5 and auto do the same work: 7.1 s and 9.6 s). Every
// number in the strings below is one of that page.
constexpr const char* kEvidence =
    "bench/ladder, samples/paper-2.00.json (277 stones): the automatic settings ran in 0.15 of "
    "the reference's time (9.6 s against 63.9 s) with the largest class error 0.29 % on mean "
    "drift x and 0.29 % on mean settling time; another packing of the same load (seed 2) "
    "differs from the reference by 1.03 % and 1.51 % (docs/dem.md \"Run time against error\")";
constexpr const char* kDemStep =
    "; fixed steps of 0.5 and 0.9 x the Rayleigh time were within target too (0.75 % and "
    "0.58 %) at 0.06 and 0.04 of the reference's time, but without the Hertz bound that keeps "
    "fast impacts stable, which this ladder does not test: not taken";
constexpr const char* kLoadTolerance =
    "; 0.05 was within target (0.28 %) in the same time, 0 (every substep) cost 1.6 x (15.1 s) "
    "for no gain";
constexpr const char* kOuterStep = "; 0.0025 s and 0.04 s: 0.30 % and 0.29 %, same time";
constexpr const char* kSleep = "; off: the same landings (0.29 %) in the same time";
constexpr const char* kStiffness =
    "never scaled automatically: the scene's modulus is the rock's. bench/ladder on "
    "samples/paper-2.00.json: E / 10 was within target (0.42 % on mean drift) at 0.06 of the "
    "reference's time; E / 100 and E / 1000 were stopped by the overlap guard (overlap above "
    "5 % of the radius)";
constexpr const char* kPoints =
    "point particles on samples/paper-2.00.json missed the contact reference by 20.95 % on "
    "class mean drift (no collisions), at any relaxation fraction from 0.01 to 0.2";

OrderedJson entry(const char* key, OrderedJson value, bool automatic, const std::string& why) {
  return {{"key", key}, {"value", std::move(value)}, {"automatic", automatic}, {"why", why}};
}

}  // namespace

OrderedJson auto_settings_json(const scene::Scene& sc, bool contacts) {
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
  return {{"target",
           {{"drift", kAutoTarget},
            {"settling", kAutoTarget},
            {"meaning",
             "every size class's mean drift x and mean settling time within this fraction of a "
             "converged reference run of the same scene"}}},
          {"settings", settings}};
}

}  // namespace riprap::io

#pragma once
// summary.json run.time_stepping.auto: for each DEM and time setting that has an automatic
// choice, what the run used, whether the scene fixed it or the automatic choice made it, and
// why: the error target the automatic choices are held to and the measured evidence of the
// run-time-against-error ladder (bench/ladder, docs/dem.md "Run time against error").
// fluid.coupling's automatic choice is reported in run.fidelity (coupling/fidelity.hpp).
#include <nlohmann/json.hpp>

#include "scene/scene.hpp"

namespace riprap::io {

/// The target of the automatic DEM and time settings: every size class's mean drift x and mean
/// settling time within this fraction of the converged reference run of the scene
/// (bench/ladder/ladder.hpp kTargetDrift, kTargetSettling).
inline constexpr double kAutoTarget = 0.02;

/// `contacts`: the run had DEM contacts (else point particles).
nlohmann::ordered_json auto_settings_json(const scene::Scene& sc, bool contacts);

}  // namespace riprap::io

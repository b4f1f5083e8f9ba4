#pragma once
// summary.json run.time_stepping.auto: for each DEM and time setting that has an automatic
// choice, what the run used, whether the scene fixed it or the automatic choice made it, and
// why: the error target the automatic choices are held to and the measured evidence of the
// run-time-against-error ladder (bench/ladder, docs/dem.md "Run time against error").
// fluid.coupling's automatic choice and its reason are reported in run.fidelity
// (coupling/fidelity.hpp); here its entry carries the two-way ladder's evidence, and a two-way
// run lists its grid settings (fluid.cell_size, dt_max, mapping, slip_correction) with theirs.
#include <nlohmann/json.hpp>

#include "scene/scene.hpp"

namespace riprap::io {

/// The target of the automatic DEM and time settings: every size class's mean drift x and mean
/// settling time within this fraction of the converged reference run of the scene
/// (bench/ladder/ladder.hpp kTargetDrift, kTargetSettling).
inline constexpr double kAutoTarget = 0.02;

/// The two-way ladder's evidence for two-way coupling (bench_ladder --two-way on
/// samples/paper-2.00.json): how far one-way with contacts lands from the two-way reference.
extern const char* const kTwoWayEvidence;

/// `contacts`: the run had DEM contacts (else point particles); `two_way`: it ran two-way.
nlohmann::ordered_json auto_settings_json(const scene::Scene& sc, bool contacts,
                                          bool two_way = false);

}  // namespace riprap::io

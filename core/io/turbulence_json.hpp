#pragma once
// summary.json run.turbulence: the turbulence model that ran (docs/outputs.md). The model's name,
// the intensities and time scales it used (for nezu_nakagawa: the bed shear velocity u*, where
// it came from, and the profiles' values at mid-depth; for homogeneous: the given values), the
// walk's time step, the rule that derives every stone's random draws from the scene seed, which
// stones it reached (one-way: every stone in the water column; two-way: the sub-grid part on top
// of the grid's eddy-viscosity flow, core/coupling/turbulence/subgrid.hpp) and one sentence for
// the report. "model": "none" when the scene has no turbulence.
#include <nlohmann/json.hpp>

#include "scene/scene.hpp"

namespace riprap::io {

/// two_way: the run is two-way coupled (the walk adds the sub-grid variance only).
nlohmann::ordered_json turbulence_json(const scene::Scene& sc, bool two_way);

}  // namespace riprap::io

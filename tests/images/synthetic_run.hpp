#pragma once
// A fixed, hand-made run (no simulation): three size classes sinking from a moving release,
// drifting with the current and landing in three clusters, with a 24-frame history. The
// snapshot tests render it, so a figure changes only when the drawing code changes.
#include "render/run_data.hpp"

namespace riprap::test {

struct SyntheticOptions {
  double landing_shift_x = 0.0;  ///< moves every landing point (and the last frames) along x
  bool design_area = true;
  /// Adds a grid flow as a two-way run would have (results.h5 /flow): a rough-wall log profile
  /// whose speed the sinking cloud of stones raises (its downward velocity, 1.2 m/s at its
  /// centre, Gaussian of 1.5 m radius) and, near the bed, the outflow where it lands.
  bool grid_flow = false;
};

render::RunData synthetic_run(const SyntheticOptions& o = {});

}  // namespace riprap::test

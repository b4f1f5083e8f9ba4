#pragma once
// A cell-centred copy of the grid flow at one output time. The files (VTK, HDF5), the report's
// slices and the frame log of a checkpoint read this, never the solver itself, so core/io and
// render need no knowledge of the staggered lattices.
#include <vector>

#include "common/vec3.hpp"
#include "fluid/grid.hpp"

namespace riprap::fluid {

class FluidSolver;

struct FlowSnapshot {
  double time = 0.0;  ///< [s]
  Grid grid;
  // Unpadded cell arrays in Grid::cell_index order (i fastest, then j, then k):
  std::vector<Vec3> velocity;          ///< fluid velocity at the cell centre [m/s]
  std::vector<double> pressure;        ///< pressure without its hydrostatic part [Pa]
  std::vector<double> fluid_fraction;  ///< alpha_f [-]
  std::vector<Vec3> solid_velocity;    ///< mean stone velocity in the cell (0: no stone) [m/s]
};

/// Snapshot of the solver's current state: velocity (mean of the two faces per component),
/// pressure (kinematic pressure times the density), fluid fraction and the solid velocity of
/// the coupling sources it last stepped with.
FlowSnapshot snapshot(const FluidSolver& solver);

}  // namespace riprap::fluid

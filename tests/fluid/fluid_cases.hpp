#pragma once
// Small builders shared by the fluid tests: 2-D-like boxes one cell thick.
#include "fluid/piso.hpp"

namespace riprap::fluid::test {

/// Box [0, lx] x [0, ly] x [0, lz] with cubic cells of size h, every face slip, alpha = 1.
inline FluidSpec box_spec(double lx, double ly, double lz, double h, double nu) {
  FluidSpec s;
  s.grid.origin = Vec3::Zero();
  s.grid.length = Vec3(lx, ly, lz);
  s.grid.cell_size = h;
  s.kinematic_viscosity = nu;
  for (auto& f : s.boundary.face) f = FaceBc{BcType::slip};
  return s;
}

}  // namespace riprap::fluid::test

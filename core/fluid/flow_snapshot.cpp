#include "fluid/flow_snapshot.hpp"

#include "fluid/piso.hpp"

namespace riprap::fluid {

FlowSnapshot snapshot(const FluidSolver& solver) {
  const Grid& g = solver.grid();
  const Box cells = g.cells();
  const FlowFields& f = solver.fields();
  const double rho = solver.spec().density;
  FlowSnapshot s;
  s.time = solver.time();
  s.grid = g;
  const std::size_t n = g.cell_count();
  s.velocity.resize(n);
  s.pressure.resize(n);
  s.fluid_fraction.resize(n);
  s.solid_velocity = solver.sources().u_solid;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const std::size_t c = g.cell_index(i, j, k);
        s.velocity[c] = solver.cell_velocity(i, j, k);
        s.pressure[c] = rho * solver.cell_pressure(i, j, k);
        s.fluid_fraction[c] = f.alpha[cells.id(i, j, k)];
      }
  if (s.solid_velocity.size() != n) s.solid_velocity.assign(n, Vec3::Zero());
  return s;
}

}  // namespace riprap::fluid

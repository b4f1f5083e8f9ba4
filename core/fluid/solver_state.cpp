// Checkpoint of the grid solver and of its snapshots (solver_state.hpp, piso.hpp). Every array
// a later step reads is stored with its exact bits, ghosts included: the boundary ghosts of a
// steady boundary are filled once and then carried from step to step (piso.cpp, step 1), so
// they are state, not something restore could recompute.
#include "fluid/solver_state.hpp"

#include <string>

#include "fluid/piso.hpp"

namespace riprap::fluid {

namespace {

constexpr std::uint32_t kSolverLayout = 1;

template <class T>
void get_sized(ArchiveReader& ar, std::vector<T>& v, std::size_t n, const char* what) {
  ar.get(v);
  if (v.size() != n)
    throw CheckpointError(std::string("checkpoint: fluid ") + what + " holds " +
                          std::to_string(v.size()) + " values, this grid needs " +
                          std::to_string(n));
}

void check_cells(const FlowSnapshot& s) {
  const std::size_t n = s.grid.cell_count();
  if (s.velocity.size() != n || s.pressure.size() != n || s.fluid_fraction.size() != n ||
      s.solid_velocity.size() != n)
    throw CheckpointError("checkpoint: flow snapshot at t = " + std::to_string(s.time) +
                          " does not hold one value per cell (" + std::to_string(n) + ")");
}

}  // namespace

bool same_grid(const Grid& a, const Grid& b) {
  return a.n == b.n && a.h == b.h && a.origin == b.origin;
}

void save(ArchiveWriter& ar, const Grid& g) {
  ar.begin("fluid::Grid", 1);
  ar.put(g.origin);
  for (int d = 0; d < 3; ++d) ar.put(g.n[d]);
  for (int d = 0; d < 3; ++d) ar.put(g.h[d]);
}

void restore(ArchiveReader& ar, Grid& g) {
  ar.begin("fluid::Grid", 1);
  ar.get(g.origin);
  for (int d = 0; d < 3; ++d) ar.get(g.n[d]);
  for (int d = 0; d < 3; ++d) ar.get(g.h[d]);
  for (int d = 0; d < 3; ++d)
    if (g.n[d] < 1 || !(g.h[d] > 0.0))
      throw CheckpointError("checkpoint: fluid grid with " + std::to_string(g.n[d]) + " cells of " +
                            std::to_string(g.h[d]) + " m along axis " + std::to_string(d));
}

void save(ArchiveWriter& ar, const FlowSnapshot& s) {
  check_cells(s);
  ar.begin("fluid::FlowSnapshot", kFlowSnapshotLayout);
  ar.put(s.time);
  save(ar, s.grid);
  ar.put(s.velocity);
  ar.put(s.pressure);
  ar.put(s.fluid_fraction);
  ar.put(s.solid_velocity);
}

void restore(ArchiveReader& ar, FlowSnapshot& s) {
  ar.begin("fluid::FlowSnapshot", kFlowSnapshotLayout);
  ar.get(s.time);
  restore(ar, s.grid);
  const std::size_t n = s.grid.cell_count();
  get_sized(ar, s.velocity, n, "snapshot velocity");
  get_sized(ar, s.pressure, n, "snapshot pressure");
  get_sized(ar, s.fluid_fraction, n, "snapshot fluid fraction");
  get_sized(ar, s.solid_velocity, n, "snapshot solid velocity");
}

void FluidSolver::save_state(ArchiveWriter& ar) const {
  ar.begin("fluid::FluidSolver", kSolverLayout);
  save(ar, grid_);
  ar.put(time_);
  ar.put(last_dt_);
  ar.put(rate_);
  ar.put(static_cast<std::uint8_t>(first_step_));
  ar.put(static_cast<std::uint8_t>(transpose_term_));
  for (int c = 0; c < 3; ++c)
    for (const auto* v : {&f_.u[c], &f_.flux[c], &f_.hbya[c], &f_.rau[c], &f_.eps_f[c],
                          &f_.eps_f_old[c], &f_.k_f[c], &f_.src_f[c]})
      ar.put(*v);
  for (const auto* v : {&f_.p, &f_.alpha, &f_.alpha_old, &f_.nu_eff, &enu_, &k_cell_}) ar.put(*v);
  for (int c = 0; c < 3; ++c) {
    ar.put(us_cell_[c]);
    ar.put(fb_cell_[c]);
  }
  ar.put(sources_.alpha);
  ar.put(sources_.k_exchange);
  ar.put(sources_.u_solid);
  ar.put(sources_.body_force);
}

void FluidSolver::restore_state(ArchiveReader& ar) {
  ar.begin("fluid::FluidSolver", kSolverLayout);
  Grid g;
  restore(ar, g);
  if (!same_grid(g, grid_))
    throw CheckpointError("checkpoint: fluid grid " + std::to_string(g.n[0]) + " x " +
                          std::to_string(g.n[1]) + " x " + std::to_string(g.n[2]) +
                          " does not match this scene's " + std::to_string(grid_.n[0]) + " x " +
                          std::to_string(grid_.n[1]) + " x " + std::to_string(grid_.n[2]));
  ar.get(time_);
  ar.get(last_dt_);
  ar.get(rate_);
  first_step_ = ar.get<std::uint8_t>() != 0;
  transpose_term_ = ar.get<std::uint8_t>() != 0;
  for (int c = 0; c < 3; ++c) {
    const std::size_t m = grid_.lattice(c).padded_size();
    for (auto* v : {&f_.u[c], &f_.flux[c], &f_.hbya[c], &f_.rau[c], &f_.eps_f[c], &f_.eps_f_old[c],
                    &f_.k_f[c], &f_.src_f[c]})
      get_sized(ar, *v, m, "face field");
  }
  const std::size_t m = grid_.cells().padded_size();
  for (auto* v : {&f_.p, &f_.alpha, &f_.alpha_old, &f_.nu_eff, &enu_, &k_cell_})
    get_sized(ar, *v, m, "cell field");
  for (int c = 0; c < 3; ++c) {
    get_sized(ar, us_cell_[c], m, "solid velocity field");
    get_sized(ar, fb_cell_[c], m, "body force field");
  }
  const std::size_t n = grid_.cell_count();
  get_sized(ar, sources_.alpha, n, "source alpha");
  get_sized(ar, sources_.k_exchange, n, "source exchange coefficient");
  get_sized(ar, sources_.u_solid, n, "source solid velocity");
  get_sized(ar, sources_.body_force, n, "source body force");
}

}  // namespace riprap::fluid

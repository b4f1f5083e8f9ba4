// PISO step of the volume-averaged equations; numbers (1)-(2) are the equations and 1.-5. the
// steps listed in piso.hpp.
#include "fluid/piso.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.hpp"
#include "common/timer.hpp"
#include "fluid/momentum.hpp"
#include "fluid/parallel.hpp"

namespace riprap::fluid {
namespace {

std::string cell_name(int i, int j, int k) {
  return "cell (" + std::to_string(i) + ", " + std::to_string(j) + ", " + std::to_string(k) + ")";
}

void check_spec(const FluidSpec& s) {
  if (!(s.kinematic_viscosity >= 0.0))
    throw InputError("/water/kinematic_viscosity", std::to_string(s.kinematic_viscosity), ">= 0");
  if (!(s.density > 0.0)) throw InputError("/water/density", std::to_string(s.density), "> 0");
  if (s.piso_correctors < 1 || s.piso_correctors > 4)
    throw InputError("/fluid/piso_correctors", std::to_string(s.piso_correctors), "1 to 4");
  if (s.time.fixed_dt < 0.0)
    throw InputError("/fluid/time/fixed_dt", std::to_string(s.time.fixed_dt), ">= 0");
  if (s.time.fixed_dt == 0.0 && !(s.time.cfl_target > 0.0 && s.time.cfl_target <= s.time.cfl_max))
    throw InputError("/fluid/time/cfl_target", std::to_string(s.time.cfl_target),
                     "in (0, cfl_max]");
  if (!(s.pressure.tolerance > 0.0))
    throw InputError("/fluid/pressure/tolerance", std::to_string(s.pressure.tolerance), "> 0");
}

}  // namespace

FluidSolver::FluidSolver(const FluidSpec& spec)
    : spec_(spec), grid_((check_spec(spec), spec.grid)), team_(omp_get_max_threads()) {
  const Current current(spec.current, grid_.n[2] * grid_.h[2]);
  bc_ = Boundaries(grid_, spec.boundary, current);
  steady_bc_ = spec.current.ramp_time <= 0.0;
  for (int c = 0; c < 3; ++c) {
    const std::size_t m = grid_.lattice(c).padded_size();
    for (auto* v : {&f_.u[c], &f_.flux[c], &f_.hbya[c], &f_.rau[c], &f_.eps_f[c], &f_.eps_f_old[c],
                    &f_.k_f[c], &f_.src_f[c]})
      v->assign(m, 0.0);
    f_.eps_f[c].assign(m, 1.0);
    f_.eps_f_old[c].assign(m, 1.0);
    mom_[c].resize(grid_.lattice(c));
  }
  const Box cells = grid_.cells();
  f_.p.assign(cells.padded_size(), 0.0);
  f_.alpha.assign(cells.padded_size(), 1.0);
  f_.alpha_old = f_.alpha;
  f_.nu_eff.assign(cells.padded_size(), spec.kinematic_viscosity);
  enu_ = f_.nu_eff;
  for (auto* v : {&k_cell_, &us_cell_[0], &us_cell_[1], &us_cell_[2], &fb_cell_[0], &fb_cell_[1],
                  &fb_cell_[2]})
    v->assign(cells.padded_size(), 0.0);
  peqn_.resize(cells);
  peqn_.symmetric = true;  // the only Dirichlet link is on the high side (outlet, x_max)
  psolver_ = PressureSolver(cells, spec.pressure);
  pwork_.assign(cells.padded_size(), 0.0);
  const std::size_t n = grid_.cell_count();
  sources_.alpha.assign(n, 1.0);
  sources_.k_exchange.assign(n, 0.0);
  sources_.u_solid.assign(n, Vec3::Zero());
  sources_.body_force.assign(n, Vec3::Zero());
  apply_boundaries(0.0);
}

void FluidSolver::apply_boundaries(double t) {
  for (int c = 0; c < 3; ++c) {
    bc_.set_normal_nodes(c, f_.u[c], t);
    bc_.fill_velocity_ghosts(c, f_.u[c], t);
  }
  bc_.fill_pressure_ghosts(f_.p);
}

// Step 1 (sources): copy the coupling fields to padded cells, check alpha, average to faces.
void FluidSolver::load_sources() {
  const Box cells = grid_.cells();
  if (sources_.alpha.size() != grid_.cell_count() ||
      sources_.k_exchange.size() != grid_.cell_count() ||
      sources_.u_solid.size() != grid_.cell_count() ||
      sources_.body_force.size() != grid_.cell_count())
    throw NumericalError("coupling sources", "FluidSolver::sources()", "arrays resized");
  f_.alpha_old = f_.alpha;
  double amin = 2.0, amax = -1.0;
  for (int k = 0; k < grid_.n[2]; ++k)
    for (int j = 0; j < grid_.n[1]; ++j)
      for (int i = 0; i < grid_.n[0]; ++i) {
        const std::size_t s = grid_.cell_index(i, j, k);
        const std::ptrdiff_t q = cells.id(i, j, k);
        const double a = sources_.alpha[s];
        if (!(a > 0.0 && a <= 1.0))
          throw NumericalError("fluid fraction", cell_name(i, j, k),
                               "alpha_f = " + std::to_string(a) + " outside (0, 1]");
        const double kx = sources_.k_exchange[s];
        if (!(kx >= 0.0 && std::isfinite(kx)))
          throw NumericalError("exchange coefficient", cell_name(i, j, k),
                               "K_sl/rho = " + std::to_string(kx));
        if (!sources_.u_solid[s].allFinite())
          throw NumericalError("particle velocity", cell_name(i, j, k), "U_s is not finite");
        if (!sources_.body_force[s].allFinite())
          throw NumericalError("body force", cell_name(i, j, k), "f is not finite");
        f_.alpha[q] = a, k_cell_[q] = kx;
        amin = std::min(amin, a), amax = std::max(amax, a);
        for (int c = 0; c < 3; ++c) {
          us_cell_[c][q] = sources_.u_solid[s][c];
          fb_cell_[c][q] = sources_.body_force[s][c];
        }
      }
  if (first_step_) f_.alpha_old = f_.alpha;
  if (!sources_.alpha_previous.empty()) {  // solids that entered this step (CellSources)
    if (sources_.alpha_previous.size() != grid_.cell_count())
      throw NumericalError("coupling sources", "FluidSolver::sources()", "alpha_previous resized");
    for (int k = 0; k < grid_.n[2]; ++k)
      for (int j = 0; j < grid_.n[1]; ++j)
        for (int i = 0; i < grid_.n[0]; ++i) {
          const double a = sources_.alpha_previous[grid_.cell_index(i, j, k)];
          if (!(a > 0.0 && a <= 1.0))
            throw NumericalError("previous fluid fraction", cell_name(i, j, k),
                                 "alpha_f = " + std::to_string(a) + " outside (0, 1]");
          f_.alpha_old[cells.id(i, j, k)] = a;
        }
    sources_.alpha_previous.clear();
  }
  // Only the fluid fraction needs ghosts: the face averages of the exchange and the body force
  // that read a ghost cell belong to boundary-normal faces, whose rows are identities.
  for (auto* v : {&f_.alpha, &f_.alpha_old}) bc_.fill_cell_ghosts(*v);
  for (int c = 0; c < 3; ++c) {
    const Box L = grid_.lattice(c);
    const std::ptrdiff_t sc = cells.stride(c);
    for_rows(L.n[2], L.n[1], L.real_size(), [&](int k, int j) {
      for (int i = 0; i < L.n[0]; ++i) {
        const std::ptrdiff_t q = L.id(i, j, k), a = cells.id(i, j, k), b = a - sc;
        f_.eps_f[c][q] = 0.5 * (f_.alpha[a] + f_.alpha[b]);
        f_.eps_f_old[c][q] = 0.5 * (f_.alpha_old[a] + f_.alpha_old[b]);
        const double kf = 0.5 * (k_cell_[a] + k_cell_[b]);
        f_.k_f[c][q] = kf;
        f_.src_f[c][q] = 0.5 * (k_cell_[a] * us_cell_[c][a] + k_cell_[b] * us_cell_[c][b]) +
                         0.5 * (fb_cell_[c][a] + fb_cell_[c][b]);
      }
    });
  }
  transpose_term_ = spec_.eddy_viscosity != EddyViscosity::none || amax - amin > 1e-12;
  first_step_ = false;
}

double FluidSolver::cfl(double dt, std::array<int, 3>* where) const {
  const Box cells = grid_.cells();
  double best = 0.0;
  for (int k = 0; k < grid_.n[2]; ++k)
    for (int j = 0; j < grid_.n[1]; ++j)
      for (int i = 0; i < grid_.n[0]; ++i) {
        double s = 0.0;
        for (int c = 0; c < 3; ++c) {
          const Box L = grid_.lattice(c);
          const std::ptrdiff_t q = L.id(i, j, k);
          s += std::max(std::abs(f_.u[c][q]), std::abs(f_.u[c][q + L.stride(c)])) / grid_.h[c];
        }
        if (!(s <= best)) {  // also catches NaN
          best = s;
          if (where) *where = {i, j, k};
          if (!std::isfinite(s)) return s;
        }
      }
  (void)cells;
  return best * dt;
}

double FluidSolver::next_dt() const {
  if (spec_.time.fixed_dt > 0.0) return spec_.time.fixed_dt;
  const double rate = rate_ >= 0.0 ? rate_ : cfl(1.0, nullptr);
  double dt = rate > 0.0 ? spec_.time.cfl_target / rate : spec_.time.dt_max;
  if (last_dt_ > 0.0) dt = std::min(dt, last_dt_ * spec_.time.dt_growth);
  return std::min(dt, spec_.time.dt_max);
}

StepStats FluidSolver::step(double dt) {
  StepStats st;
  const ScopedTeam team(team_.next(), wall_seconds() + team_.allowance());
  {
    ScopedTimer total(st.t_total);
    if (!(dt > 0.0)) dt = next_dt();
    if (!(dt > 0.0) || !std::isfinite(dt))
      throw NumericalError("time step", "fluid", "dt = " + std::to_string(dt));
    const double t_new = time_ + dt;
    // 1. sources, boundary values at t + dt, eddy viscosity, fluxes F = eps_old u^n
    const bool refill = !steady_bc_ || first_step_;
    load_sources();
    // a steady boundary leaves the ghosts and boundary nodes of the last step (or of
    // set_velocity) valid: nothing else writes them
    if (refill) apply_boundaries(t_new);
    update_eddy_viscosity();
    for (int c = 0; c < 3; ++c)
      for (std::size_t q = 0; q < f_.u[c].size(); ++q)
        f_.flux[c][q] = f_.eps_f_old[c][q] * f_.u[c][q];
    // 2.-3. momentum matrices and predictor
    {
      ScopedTimer tm(st.t_momentum);
      momentum_predictor(dt, t_new, st);
    }
    // 4. PISO correctors
    {
      ScopedTimer tp(st.t_pressure);
      for (int n = 0; n < spec_.piso_correctors; ++n)
        piso_corrector(n + 1 == spec_.piso_correctors, n, dt, st);
    }
    for (int c = 0; c < 3; ++c) bc_.fill_velocity_ghosts(c, f_.u[c], t_new);
    bc_.fill_pressure_ghosts(f_.p);
    last_dt_ = dt;
    time_ = t_new;
    st.dt = dt;
    st.time = time_;
    // 5. guards
    check_guards(dt, st);
  }
  team_.record(st.t_total, team.cut());
  return st;
}

// Steps 2-3: assemble eq. (1) per component, then a_P u = H(u) - c grad p^n by RB-GS sweeps.
void FluidSolver::momentum_predictor(double dt, double t_new, StepStats& st) {
  const MomentumInputs in{
      grid_, bc_, f_, enu_, dt, t_new, spec_.convection, transpose_term_, spec_.reference_assembly};
  for (int c = 0; c < 3; ++c) assemble_momentum(c, in, mom_[c]);
  for (int c = 0; c < 3; ++c) {
    add_pressure_gradient(c, -1.0);  // added back by the first compute_hbya
    double res = 0.0;
    st.momentum_sweeps += solve_gauss_seidel(mom_[c], f_.u[c], spec_.momentum_tolerance,
                                             spec_.momentum_max_sweeps, res);
  }
  check_finite_velocity("after the momentum predictor");
}

// b += sign * c_f * dp/dx_c at the interior nodes of lattice c (c_f = eps_f for model A).
void FluidSolver::add_pressure_gradient(int c, double sign) {
  const Box L = grid_.lattice(c), cells = grid_.cells();
  const std::ptrdiff_t sc = cells.stride(c);
  const double ih = 1.0 / grid_.h[c];
  const bool model_a = spec_.model == CouplingModel::A;
  Stencil7& a = mom_[c];
  const int nc = grid_.n[c];
  for_rows(L.n[2], L.n[1], L.real_size(), [&](int k, int j) {
    if ((c == 1 && (j == 0 || j == nc)) || (c == 2 && (k == 0 || k == nc))) return;
    const int i0 = c == 0 ? 1 : 0, i1 = c == 0 ? nc : L.n[0];
    const std::ptrdiff_t q0 = L.id(0, j, k), p0 = cells.id(0, j, k);
    const double* eps = f_.eps_f[c].data();
    const double* p = f_.p.data();
    double* b = a.b.data();
    for (int i = i0; i < i1; ++i) {
      const double cf = model_a ? eps[q0 + i] : 1.0;
      b[q0 + i] += sign * cf * (p[p0 + i] - p[p0 + i - sc]) * ih;
    }
  });
}

// Step 4: one PISO corrector (Issa 1986, eqs. 14-16 in the incompressible form).
void FluidSolver::piso_corrector(bool final_corrector, int n, double dt, StepStats& st) {
  compute_hbya(n == 0);
  assemble_pressure(dt, n == 0);
  const Box cells = grid_.cells();
  // pwork_ ghosts are zero from construction (the solver writes real nodes only)
  for (int k = 0; k < grid_.n[2]; ++k)
    for (int j = 0; j < grid_.n[1]; ++j)
      std::copy_n(f_.p.begin() + cells.id(0, j, k), grid_.n[0], pwork_.begin() + cells.id(0, j, k));
  const SolveReport rep = psolver_.solve(peqn_, pwork_, !bc_.has_outlet(), final_corrector, n == 0);
  st.pressure[std::size_t(n)] = rep;
  st.pressure_iterations += rep.iterations;
  for (int k = 0; k < grid_.n[2]; ++k)
    for (int j = 0; j < grid_.n[1]; ++j)
      std::copy_n(pwork_.begin() + cells.id(0, j, k), grid_.n[0], f_.p.begin() + cells.id(0, j, k));
  correct_velocity();
}

}  // namespace riprap::fluid

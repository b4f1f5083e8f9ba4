#pragma once
// Volume-averaged incompressible Navier-Stokes on a uniform Cartesian grid, PISO time stepping:
// the equations of CFDEM's cfdemSolverPiso (Goniva et al. 2012; Zhou et al. 2010) for riprap's box
// of water.
//
// Equations (kinematic pressure p/rho, eps = fluid fraction alpha_f, K = K_sl/rho [1/s]):
//   (1) d(eps u)/dt - u d(eps)/dt + div(F u) - u div(F) - div(eps nu_eff (grad u + grad u^T
//       - 2/3 (div u) I)) = -c grad p - K u + K U_s + f,      F = eps u (superficial flux)
//       c = eps (model A) or 1 (model B); f = body force [m/s^2] (fvOptions analogue)
//   (2) div(eps u) = -d(eps)/dt   (the right side only when ddt_fluid_fraction is on)
// The two "- u (...)" terms make (1) the non-conservative form eps Du/Dt, so a uniform flow
// through a non-uniform eps(y, z) stays uniform.
//
// Why a staggered (MAC) grid: on a box, velocity components on the faces make the discrete
// divergence of the corrected velocity equal the pressure-equation residual exactly, with no
// Rhie-Chow interpolation, no checkerboard pressure and no cell/face velocity mismatch; the
// face velocities are the fluxes the coupling needs. Cost: three lattices and a little index
// bookkeeping, which a box makes cheap.
//
// One step (piso.cpp cites these numbers):
//   1. dt from the CFL target (or fixed); boundary values at t + dt; eddy viscosity nu_t.
//   2. Momentum matrices, one 7-point system per component on its lattice (momentum.cpp):
//      Euler implicit ddt, upwind convection implicit plus the linear-upwind (or central)
//      correction explicit (deferred correction, Khosla & Rubin 1974), implicit Laplacian,
//      implicit drag K, explicit transpose-stress term, boundary rules folded into a_P and b.
//   3. Momentum predictor: a_P u = H(u) - c grad p^n, Gauss-Seidel sweeps to the momentum
//      tolerance (OpenFOAM: smoothSolver symGaussSeidel).
//   4. PISO corrector (Issa 1986), twice: HbyA = H(u)/a_P, rAU = 1/a_P at every face;
//      pressure equation div(eps c rAU grad p) = div(eps HbyA) + d(eps)/dt solved by MG-PCG
//      (pressure_solver.hpp); face velocities u = HbyA - rAU c grad p. The last corrector
//      solves to the absolute tolerance, the first to rel_tol as in OpenFOAM's pFinal.
//   5. Guards: NaN or Inf in u or p, CFL above cfl_max, |div(eps u)| dt / eps above
//      divergence_max: NumericalError naming the cell (i, j, k).
// Linear solvers: momentum Gauss-Seidel (lexicographic up to kParallelMinNodes, red-black above,
// on any number of threads);
// pressure multigrid-preconditioned CG (pressure_solver.hpp), coarse operators rebuilt once
// per step (a_P, hence rAU, is the same in both correctors, so later correctors rebuild only
// the right-hand side of the pressure equation).
// Loops run under OpenMP only above kParallelMinNodes and with more than one thread, the team
// size chosen per step from wall times (thread_team.hpp); no result depends on it
// (parallel.hpp). A steady boundary (no ramp) is applied once: the boundary nodes and the
// ghosts refilled after each step stay valid for the next one.
// Not implemented: periodic boundaries, a second-order time scheme, retrying a rejected step,
// near-wall damping of the Smagorinsky length.
// References: Harlow & Welch (1965) Phys. Fluids 8:2182; Issa (1986) J. Comput. Phys. 62:40;
// Zhou et al. (2010) J. Fluid Mech. 661:482; Smagorinsky (1963) Mon. Weather Rev. 91:99.
#include <array>
#include <vector>

#include "common/archive.hpp"
#include "fluid/boundary.hpp"
#include "fluid/fluid_spec.hpp"
#include "fluid/grid.hpp"
#include "fluid/pressure_solver.hpp"
#include "fluid/stencil.hpp"
#include "fluid/thread_team.hpp"

namespace riprap::fluid {

/// What the coupling layer supplies per cell before each step (unpadded, Grid::cell_index).
struct CellSources {
  std::vector<double> alpha;       ///< fluid fraction alpha_f in (0, 1]
  std::vector<double> k_exchange;  ///< implicit exchange coefficient K_sl/rho [1/s]
  std::vector<Vec3> u_solid;       ///< mean particle velocity U_s [m/s]
  std::vector<Vec3> body_force;    ///< kinematic body force f [m/s^2]
  /// Fluid fraction at the step start of the solids that `alpha` holds, for d(alpha_f)/dt in
  /// the continuity equation (2); empty (the usual case): the last step's alpha. A coupler gives
  /// it when solids enter the grid in this step without having moved in (a stone released under
  /// water, where it was already displacing water, or one crossing the surface, whose volume the
  /// free surface takes up): their volume in both, so their entry is no source. Used once: the
  /// solver clears it after the step's sources are loaded.
  std::vector<double> alpha_previous;
};

struct StepStats {
  double dt = 0.0, time = 0.0;
  double cfl = 0.0;                       ///< max over cells after the step
  int momentum_sweeps = 0;                ///< all three components
  std::array<SolveReport, 4> pressure{};  ///< per corrector
  int pressure_iterations = 0;            ///< all correctors
  double continuity_residual = 0.0;       ///< normalised |div(eps u) + d eps/dt|_1 after the step
  double max_divergence = 0.0;            ///< max |div(eps u) + d(eps)/dt| dt / eps [-]
  double t_momentum = 0.0, t_pressure = 0.0, t_total = 0.0;  ///< wall seconds
};

/// Padded field arrays (grid.hpp); lattices u[c], cells for the rest.
struct FlowFields {
  std::array<std::vector<double>, 3> u, flux, hbya, rau;
  std::array<std::vector<double>, 3> eps_f, eps_f_old, k_f, src_f;
  std::vector<double> p, alpha, alpha_old, nu_eff;
};

class FluidSolver {
 public:
  /// Throws InputError for an inconsistent spec (pointer under /fluid).
  explicit FluidSolver(const FluidSpec& spec);

  const Grid& grid() const { return grid_; }
  const FluidSpec& spec() const { return spec_; }
  /// Coupling sources for the next step (alpha = 1, no exchange, no body force by default).
  CellSources& sources() { return sources_; }
  const CellSources& sources() const { return sources_; }
  /// Initial condition: u(x) on every face node, p = 0; boundary values applied.
  template <class F>
  void set_velocity(F&& u_of_x);

  /// Step size the next step would take with the adaptive rule (or the fixed step).
  double next_dt() const;
  /// Advance one step of `dt` (<= 0: next_dt()). Throws NumericalError from the guards.
  StepStats step(double dt = 0.0);
  /// The per-step thread choice (thread_team.hpp); `threads().fix(n)` pins n threads.
  ThreadTeam& threads() { return team_; }
  const ThreadTeam& threads() const { return team_; }
  double time() const { return time_; }

  /// Trilinear velocity at x [m/s] (walls and ghosts included, so no-slip gives 0 on a wall).
  Vec3 velocity(const Vec3& x) const;
  /// Trilinear gradient of the kinematic pressure at x [m/s^2]; times density for Pa/m.
  Vec3 kinematic_pressure_gradient(const Vec3& x) const;
  /// Cell-centred velocity (mean of the two faces per component) and pressure of a cell.
  Vec3 cell_velocity(int i, int j, int k) const;
  double cell_pressure(int i, int j, int k) const { return f_.p[grid_.cells().id(i, j, k)]; }
  /// Face value of component c at lattice node (i, j, k).
  double face_velocity(int c, int i, int j, int k) const {
    return f_.u[c][grid_.lattice(c).id(i, j, k)];
  }
  const FlowFields& fields() const { return f_; }
  /// Max over cells of the continuity error |div(eps u) + d(eps)/dt| / eps [1/s] (the time
  /// derivative only with ddt_fluid_fraction) and the cell where it occurs.
  /// sum_abs: sum over cells of |div(eps u) + d(eps)/dt| [1/s].
  double max_divergence(std::array<int, 3>* where = nullptr, double* sum_abs = nullptr) const;

  /// Checkpoint of everything a later step reads (solver_state.cpp): the padded fields, the
  /// coupling sources, clock, last step, CFL rate and first-step flag. Between steps only.
  void save_state(ArchiveWriter& ar) const;
  /// Restores a save_state() into a solver built from the same spec; stepping on is then
  /// bit-identical to never having stopped. Throws CheckpointError if the grid or an array
  /// size does not match.
  void restore_state(ArchiveReader& ar);

 private:
  void load_sources();
  void update_eddy_viscosity();
  void momentum_predictor(double dt, double t_new, StepStats& st);
  void add_pressure_gradient(int c, double sign);
  void piso_corrector(bool final_corrector, int n, double dt, StepStats& st);
  void compute_hbya(bool restore_gradient);
  void assemble_pressure(double dt, bool coefficients);
  void correct_velocity();
  void apply_boundaries(double t);
  void check_guards(double dt, StepStats& st);
  void check_finite_velocity(const char* stage) const;
  double cfl(double dt, std::array<int, 3>* where) const;

  FluidSpec spec_;
  Grid grid_;
  Boundaries bc_;
  FlowFields f_;
  CellSources sources_;
  std::array<Stencil7, 3> mom_;
  Stencil7 peqn_;
  PressureSolver psolver_;
  std::vector<double> pwork_, enu_, k_cell_;
  std::array<std::vector<double>, 3> us_cell_, fb_cell_;  ///< padded copies of the sources
  std::array<std::vector<double>, 3> uc_;  ///< eddy viscosity: cell-centred velocity (work)
  double time_ = 0.0, last_dt_ = 0.0;
  double rate_ = -1.0;  ///< CFL rate max(|u|/dx + ...) [1/s] of the last guard pass; < 0: stale
  bool transpose_term_ = false, first_step_ = true;
  bool steady_bc_ = true;  ///< boundary values independent of time (no ramp): no refill needed
  ThreadTeam team_;        ///< threads per step (never part of the state: no result depends on it)
};

template <class F>
void FluidSolver::set_velocity(F&& u_of_x) {
  for (int c = 0; c < 3; ++c) {
    const Box b = grid_.lattice(c);
    for (int k = 0; k < b.n[2]; ++k)
      for (int j = 0; j < b.n[1]; ++j)
        for (int i = 0; i < b.n[0]; ++i) f_.u[c][b.id(i, j, k)] = u_of_x(grid_.node(c, i, j, k))[c];
  }
  apply_boundaries(time_);
  rate_ = -1.0;
}

}  // namespace riprap::fluid

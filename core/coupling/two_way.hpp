#pragma once
// Two-way CFD-DEM coupling: the grid fluid (fluid/piso.hpp) and the stones (dem/advance.hpp)
// in one loop, each moving the other. One coupled step of length dt (the loop of CFDEM's
// cfdemSolverPiso, CFDEMcoupling-PUBLIC applications/solvers/cfdemSolverPiso; equations of
// Zhou et al. 2010, J. Fluid Mech. 661:482, model A or B):
//   1. Solids to the grid (cfdemCloud::evolve -> setVoidFraction): every stone in the water is
//      mapped with its kernel (solid_map.hpp): alpha_f per cell (clamped, counted), and the drag
//      coefficient beta_p of each stone, evaluated at its slip at the start of the step, gives
//      the implicit exchange K_c = sum_p w_pc beta_p / (rho V_c) (CFDEM implicitCouple; the
//      particle velocity does not enter K, so the split below is exact, which CFDEM's
//      K = |sum F| / |U - U_s| is not).
//   2. Fluid step (PISO, dt from the CFL target and dt_max): -K u implicit, and as the explicit
//      body force the rest of the previous step's exchange (below).
//   3. Flow at the stones, one sampling call each (grid_flow.hpp): u, Du/Dt, grad p, eps as the
//      weighted means over the stone's row, after the fluid step. The loads (fluid_load.hpp) are
//      frozen over the step, as CFDEM freezes u_f and K over a coupling interval.
//   4. DEM sub-steps over dt (contacts, sleeping, drag integrated exactly inside each sub-step);
//      the DEM accumulates what the load gave each stone (DemState::load_impulse).
//   5. Exchange bookkeeping. The stones' exchange impulse J_p = load impulse - (m g + weight and
//      pressure parts not exchanged, fluid_load.hpp) x time integrated (+ the load at rest for a
//      sleeping stone, a fixed solid). Its implicit share beta_p u_p dt was taken by the fluid in
//      step 2 (u_p is the weighted mean of the same cells, so sum_p beta_p u_p = sum_c rho V_c K_c
//      u_c exactly); the rest, J_p - beta_p u_p dt, goes back through the stone's weights as the
//      explicit body force of the next fluid step. What the stones receive is what the fluid
//      loses, to round-off, per step (audit below).
//   6. Events (landing, deposit landing, exit, rest) by the caller.
// Joins: a stone due at a step's start is mapped with the others. One that enters the water (or
// is released under it) inside a step joins in step 4, never by cutting the fluid step: it flies
// alone to the step's end if nothing can meet it before then, else the DEM part is cut at its
// entry (coupling/joins.hpp, as the one-way contact run does); until the step's end it sees the
// grid's flow at its entry point, frozen like the other loads, with the drag at its own slip,
// and the fluid takes it from the next step on (a joiner of map_solids). So for less than one
// fluid step the fluid does not feel it, and the audit (over the mapped stones) stays exact.
// Cutting the fluid step at every entry made a dump of N stones cost N extra fluid steps, and
// the growth-limited adaptive step several more after each (barge-300t: 6 698 fluid steps
// instead of 320 in its first 8 s).
// Sleeping stones stay in the map as fixed solids (U_s = 0, their drag in K). The flow a sleeper
// sees is low-pass filtered (first order, time constant tau_p = (m + m_a) w_s / (2 W'), the
// linearised drag response time of the stone at its terminal speed w_s, W' its submerged weight):
// a resting stone responds to its load with that time constant, so a load change shorter than
// tau_p cannot move it, and the step-to-step noise of the grid flow (Du/Dt and grad p above
// all) would otherwise wake it every step (the DEM's load-change rule, dem/advance.hpp 6b).
// Drag, the exchange and the wake test all use the filtered flow, so the audit stays exact; the
// filter restarts from the instantaneous flow when the stone wakes. The filtered flow is part of
// the coupler's saved state (a resume, or a frame recorded ahead, must not lose it).
// Wall layer: over a flat rough-wall bed (wall function, fluid/boundary.hpp) the first cell
// centres lie at z_P = h/2, and the wall function assumes the log law of a rough wall below
// them (Nikuradse 1933, z0 = k_s / 30); a stone whose centre lies below z_P sees that log law
// continued down, its sampled horizontal velocity times ln(z / z0) / ln(z_P / z0) (0 below z0):
// the near-bed law of the one-way current (one_way.hpp near_bed_velocity), which the grid
// cannot resolve inside its first cell. Like the slip correction it changes what the stone
// sees, not the exchange bookkeeping, so the audit stays exact. Cells below a
// sloped or heightmap bed are solid: Brinkman penalisation K_bed (u -> 0 there within 1 / K_bed).
// Audit: for each step n, S_n (the stones' exchange impulse) + I_n (the fluid's implicit
// exchange in step n, from the solver's face fields) + E_{n+1} (its explicit exchange in step
// n + 1, also from the face fields) = 0; the largest |S + I + E| / sum_p |J_p| is reported.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "coupling/flow_source.hpp"
#include "coupling/fluid_load.hpp"
#include "coupling/grid_flow.hpp"
#include "coupling/one_way.hpp"
#include "coupling/solid_map.hpp"
#include "dem/dem_model.hpp"
#include "fluid/flow_snapshot.hpp"
#include "fluid/piso.hpp"

namespace riprap::coupling {

/// Undisturbed-velocity treatment of the sampled slip (research note 2.2-2.3; off by default:
/// the kernel of width ~ d keeps the error at ~1 %).
enum class SlipCorrection {
  none,
  /// Oseen estimate of the stone's own disturbance at its centre for deposit and sampling
  /// kernels of variance s^2 each (s^2 = sigma^2 + dx^2 / 12: the kernel convolved with its
  /// cell), Delta u = |f| R(Re) / (4 pi rho |u_r| 2 s^2), R from the regularised Oseenlet
  /// (-> 1 at high Re), capped at 0.3 |u_r|; added back along the slip. For the centre mode
  /// (s^2 = dx^2 / 12) this is the particle-centroid mean |f| / (2 rho |u_r| dx^2) of the note.
  oseen,
};

struct TwoWaySetup {
  bool enabled = false;
  fluid::FluidSpec fluid;  ///< grid box, boundaries, model A/B, time step rules
  MapSpec map;
  SlipCorrection correction = SlipCorrection::none;
  double bed_solid_k = 1.0e3;  ///< Brinkman coefficient of cells below the bed [1/s]
};

/// What the coupled loop did (summary.json run.fidelity).
struct TwoWayTotals {
  std::int64_t fluid_steps = 0;
  double dt_min = 0.0, dt_max = 0.0;
  std::int64_t pressure_iterations = 0;
  std::int64_t clamped_cell_steps = 0;  ///< sum over steps of the clamped cells
  std::size_t max_clamped_cells = 0;
  double clamped_volume_max = 0.0;  ///< largest solid volume left out by the clamp in a step [m^3]
  double audit_max = 0.0;           ///< largest relative momentum residual of a step
  std::int64_t audited_steps = 0;
  std::size_t bed_solid_cells = 0;
  double wall_fluid = 0.0, wall_dem = 0.0;  ///< wall seconds in the fluid step and the DEM
};

struct RunState;  // run_state.hpp (which holds the coupler)

/// The run the coupled step advances: its state (particles, tracks, DEM state, the stones' join
/// states and rest speeds) and the fixed model and contact model beside it (simulation.hpp).
struct CoupledRun {
  const OneWayModel& model;
  const dem::DemModel& dem;
  RunState& state;
};

class TwoWayCoupler {
 public:
  /// Throws InputError for a grid the coupling cannot use (fewer than 2 cells a direction).
  TwoWayCoupler(const TwoWaySetup& setup, const OneWayModel& model);
  TwoWayCoupler(const TwoWayCoupler&) = delete;  // source_ refers to this coupler's members
  TwoWayCoupler& operator=(const TwoWayCoupler&) = delete;

  // turb (issue 13): the stones see the grid through a FlowSource (flow_source.hpp), the grid
  // flow at their mapping row plus an optional per-stone perturbation (the turbulent walk's
  // sub-grid part, coupling/turbulence/subgrid.hpp). The perturbation's state is saved with the
  // coupler's (save_state). Without one the samples are the grid's, bit for bit.
  void set_flow_perturbation(std::shared_ptr<FlowPerturbation> perturbation);

  /// Advances the stones and the grid from their time to t1 in coupled steps (joins stones at
  /// their water entry, records events). Returns the DEM statistics summed over the steps.
  dem::AdvanceStats advance(CoupledRun& run, double t1);

  const fluid::FluidSolver& solver() const { return *solver_; }
  const TwoWayTotals& totals() const { return totals_; }
  /// Force of the water on each stone over the last step (exchange + weight-free held part) [N].
  const std::vector<Vec3>& stone_fluid_force() const { return force_; }
  /// Frozen loads of the last step (index = stone; valid where the stone was in the water).
  const std::vector<StoneLoad>& stone_loads() const { return load_; }
  /// Records the flow at the current time as the snapshot of the next stone frame.
  void record_flow_frame();
  /// Flow snapshots are streamed, not kept: the run holds those of frames [first, recorded)
  /// until their files are written (release_flow_frames), and always the latest one (for the
  /// full last field of results.h5).
  std::size_t flow_frames_recorded() const { return flow_base_ + flow_frames_.size(); }
  /// The snapshot of stone frame k, or null if it is released (or not recorded).
  const fluid::FlowSnapshot* flow_frame(std::size_t k) const;
  /// Drops the snapshots of frames before k, except the latest recorded one.
  void release_flow_frames(std::size_t k);
  /// Resume: frames [0, n) were recorded before the checkpoint (their files are on disk); the
  /// coupler holds none of them.
  void resume_flow_frames(std::size_t n) {
    flow_frames_.clear();
    flow_base_ = n;
  }
  /// Everything the coupled steps change except the flow frames (two_way_state.cpp): for
  /// checkpoints and for frames recorded from a copy advanced ahead. Restoring into a coupler
  /// built from the same setup and stepping on is bit-identical to never having stopped.
  void save_state(ArchiveWriter& ar) const;
  void restore_state(ArchiveReader& ar);
  /// Audit of the last completed step: S_n, I_n + E_{n+1} [N s].
  Vec3 last_stone_impulse() const { return audit_s_; }
  Vec3 last_fluid_impulse() const { return audit_f_; }

 private:
  /// One coupled step of dt from t_; cand: the stones that join inside it (join time before
  /// its end), in its DEM part.
  void coupled_step(CoupledRun& r, double dt, std::vector<std::uint32_t>& cand,
                    dem::AdvanceStats& sum);
  /// Step 4: the DEM over the step, with the joins inside it (joins.hpp).
  void dem_with_joins(CoupledRun& r, double dt, std::vector<std::uint32_t>& cand,
                      dem::AdvanceStats& sum);
  /// Stone i (at its entry state) joins the DEM inside the step; its entry time is recorded.
  void join_inside(CoupledRun& r, std::uint32_t i, double t_entry);
  /// The flow a stone joining inside the step sees until its end (the grid at its entry point).
  void set_join_flow(const dem::Particles& p, std::uint32_t i, double t_entry);
  void map_solids(CoupledRun& r);
  /// The flow stone i sees this step: the sample itself while awake, filtered while asleep.
  FlowSample seen_flow(const CoupledRun& r, std::size_t i, const FlowSample& f, double dt);
  /// The wall layer below the first cell centres (two_way.hpp) applied to a sample at x.
  void wall_layer(const Vec3& x, FlowSample& f) const;
  void set_fluid_sources(double dt);
  void exchange_bookkeeping(CoupledRun& r, double dt);
  /// -(implicit, explicit) exchange the fluid took in its last step, from its face fields [N s].
  void measured_exchange(double dt, Vec3& implicit, Vec3& explicit_part) const;

  TwoWaySetup setup_;
  std::shared_ptr<FlowSource> source_;              ///< the grid (+ perturbation) at the stones
  std::shared_ptr<FlowPerturbation> perturbation_;  ///< null: none
  LoadParams load_params_;
  std::unique_ptr<fluid::FluidSolver> solver_;
  GridFlow flow_;
  SolidMap map_;
  std::vector<std::int32_t> row_;        ///< mapping row of each stone, -1: not in the water
  std::vector<double> beta_;             ///< frozen drag coefficient of the step [kg/s]
  std::vector<StoneLoad> load_;          ///< frozen load of the step
  std::vector<Vec3> u_int_;              ///< interior-face velocity at the stone
  std::vector<Vec3> correction_;         ///< undisturbed-velocity correction taken off u [m/s]
  std::vector<Vec3> force_;              ///< last fluid force on each stone [N]
  std::vector<double> k_stone_, k_bed_;  ///< K_sl / rho per cell [1/s]
  std::vector<Vec3> rest_;            ///< explicit exchange impulse waiting for the next step [N s]
  std::vector<FlowSample> seen_;      ///< low-pass filtered flow at each stone (a sleeper sees it)
  std::vector<double> tau_;           ///< filter time constant per stone [s]; < 0: not in water yet
  std::vector<std::uint8_t> asleep_;  ///< stone asleep at the start of this step
  std::vector<std::uint32_t> entered_;  ///< stones joined at this step's start (map_solids)
  std::vector<double> diameter_;        ///< of every stone (a joiner's grid sample, GridSource)
  std::vector<std::uint8_t> joined_;    ///< 1: joined inside this step, not mapped yet
  std::vector<FlowSample> join_flow_;   ///< the flow such a stone sees until the step's end
  std::vector<fluid::FlowSnapshot> flow_frames_;  ///< of frames flow_base_, flow_base_ + 1, ...
  std::size_t flow_base_ = 0;
  TwoWayTotals totals_;
  Vec3 audit_s_ = Vec3::Zero(), audit_f_ = Vec3::Zero();
  Vec3 pending_s_ = Vec3::Zero(), pending_i_ = Vec3::Zero(), step_implicit_ = Vec3::Zero();
  double pending_scale_ = 0.0;
  double wall_z0_ = 0.0;  ///< roughness length of a flat wall-function bed; 0: no wall layer
  bool pending_ = false;
  double t_ = 0.0;
};

}  // namespace riprap::coupling

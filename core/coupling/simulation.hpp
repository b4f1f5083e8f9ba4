#pragma once
// The run loop of every fidelity. It advances every stone frame by frame (output cadence in
// simulated time), records a frame after each, and stops when every stone has landed and come to
// rest or left the domain ("auto") or at a fixed end time. Three ways to move stones:
//  - point particles in the prescribed current (one-way, contact model "none"): each stone
//    sub-steps on its own drag relaxation time with RK4 and exact event location, and the bed
//    stops it at first contact (one_way.hpp);
//  - with contacts in the prescribed current (one-way, Hertz-Mindlin DEM, dem/advance.hpp):
//    contact-sized steps only for stones in or near contact, per-stone drag-relaxation steps in
//    free flight; stones bounce, roll and pile up on the bed (contact_run.cpp);
//  - two-way: the grid fluid and the DEM stones in one coupled step (two_way.hpp,
//    two_way_run.cpp).
// The DEM paths advance in outer steps on a fixed time grid, never cut at frame times, so the
// output cadence changes no result. A stone released above the water falls ballistically (air
// drag neglected) to its exact water-entry point before it joins the DEM.
// What the run changes lives in one RunState (run_state.hpp); writers and reports read it
// through view(), never through this class.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coupling/flow_source.hpp"
#include "coupling/one_way.hpp"
#include "coupling/run_state.hpp"
#include "coupling/two_way.hpp"
#include "dem/dem_model.hpp"
#include "dem/particles.hpp"

namespace riprap::coupling {

/// One stone as the release preset produced it.
struct StoneInit {
  std::int64_t id = 0;
  int cls = 0;            ///< size class index
  double diameter = 0.0;  ///< [m]
  double density = 0.0;   ///< [kg/m^3]
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
  double release_time = 0.0;  ///< [s]
};

struct RunControls {
  bool auto_end = true;          ///< until every stone has landed and rests, or exited
  double end_time = 0.0;         ///< fixed end [s] when !auto_end
  double frame_interval = 0.05;  ///< [s] of simulated time between recorded frames
  /// Contacts: length of the DEM's outer steps [s] (advance() calls; cut at a water entry or
  /// release only where something could meet the joining stone before the next grid time,
  /// contact_run.cpp). They run on the grid k x outer_step whatever the output cadence; a frame
  /// time off that grid is recorded from a copy of the state advanced to it and then dropped, so
  /// output cadence never changes the integration.
  double outer_step = 0.01;
};

struct ContactSetup {
  bool enabled = false;
  dem::DemSpec spec;
};

class Simulation {
 public:
  /// two_way.enabled: the grid fluid and the stones in one coupled loop (two_way.hpp); it runs
  /// the DEM (contacts on) whatever `contacts` says.
  Simulation(OneWayModel model, const std::vector<StoneInit>& stones, RunControls controls,
             ContactSetup contacts = {}, const TwoWaySetup& two_way = {});

  /// Adds a per-stone velocity perturbation to the flow the stones feel (flow_source.hpp; e.g.
  /// turbulent dispersion); call before the first advance_frame(). Its state is saved with the
  /// run (save_state).
  void add_flow_perturbation(std::shared_ptr<FlowPerturbation> perturbation);
  /// The flow the one-way paths sample (the prescribed current and any perturbations).
  const FlowSource& flow() const { return *s_.flow; }

  bool finished() const { return s_.finished; }
  /// Advances to the next frame time (or to the end), records the frame.
  void advance_frame();

  /// The read-only view of this run for writers and reports (run_state.hpp); it follows the run
  /// and is valid while the simulation lives.
  RunView view() const { return RunView(model_, s_, dem_model_ ? &*dem_model_ : nullptr); }
  Progress progress() const { return view().progress(); }
  double time() const { return s_.t; }
  std::int64_t steps() const { return view().steps(); }
  bool contacts() const { return dem_model_.has_value(); }
  /// Contacts with sleeping of resting stones (dem/advance.hpp, "Sleeping").
  bool contact_sleep() const { return view().contact_sleep(); }
  /// Stones crushed between two bodies so far (docs/dem.md, "Crushed stones").
  std::size_t crushed_stones() const { return view().crushed_stones(); }
  const ContactTotals& contact_totals() const { return s_.totals; }
  /// Guard for "auto" runs: if stones are still moving at this time the run stops with an error.
  double time_cap() const { return s_.time_cap; }
  const OneWayModel& model() const { return model_; }
  const dem::Particles& particles() const { return s_.particles; }
  const std::vector<StoneTrack>& tracks() const { return s_.tracks; }
  const std::vector<Frame>& frames() const { return s_.frames; }
  /// Two-way coupling: the coupler (grid solver, totals); null otherwise.
  const TwoWayCoupler* two_way() const { return s_.two_way.get(); }
  /// Two-way: the grid flow at the time of frames()[k], while the run holds it (flow snapshots
  /// are streamed: each is held until release_flow_frames() passes it, the latest always);
  /// null otherwise.
  const fluid::FlowSnapshot* flow_frame(std::size_t k) const { return view().flow_frame(k); }
  /// Two-way: the files (and a checkpoint's frame log) have taken the snapshots of the frames
  /// before k; the run drops them, except the latest. No-op for one-way runs.
  void release_flow_frames(std::size_t k);
  /// Still-water terminal speed of each stone under the model's drag law [m/s].
  const std::vector<double>& terminal_speeds() const { return s_.terminal_speed; }

  /// Checkpoint of the whole mutable run state except the recorded frames (which a checkpoint
  /// keeps in its append-only frame log): particles, tracks, clocks, DEM state with contact
  /// histories and neighbour list, step statistics. Taken between advance_frame() calls.
  void save_state(ArchiveWriter& ar) const { view().save_state(ar); }
  /// Restores a save_state() of a simulation built from the same scene, with the frames it had
  /// recorded; continuing from here is bit-identical to never having stopped. Throws
  /// CheckpointError if the checkpoint does not fit this simulation. A two-way run holds no flow
  /// snapshot of the restored frames (their files were written before the checkpoint).
  void restore_state(ArchiveReader& ar, std::vector<Frame> frames);

 private:
  void advance_point_particles(double t1);
  void advance_with_contacts(double t1);  // contact_run.cpp
  /// DEM paths: advances on the outer-step grid to the next frame time, records the frame.
  void advance_frame_on_grid();
  /// The outer step of the DEM paths: time.outer_step with contacts; two-way: the coupled
  /// step's bound fluid.dt_max (or the fixed fluid step; each outer step is split into equal
  /// coupled steps).
  double outer_step() const;
  /// One outer step of the run's step strategy to t1 (one-way contacts or two-way).
  void advance_outer(double t1);
  /// DEM paths: records the frame at t_f (between two outer steps) from a copy of the state
  /// advanced to t_f; the state itself stays at t_.
  void record_frame_ahead(double t_f);
  void advance_two_way(double t1);  // two_way_run.cpp
  /// The time-cap guard of "auto" runs: throws NumericalError naming the stones still moving.
  [[noreturn]] void throw_time_cap() const;
  /// Fluid load of stone i at state (x, v), time t, for the DEM (contact_run.cpp).
  dem::ParticleLoad stone_load(std::size_t i, const Vec3& x, const Vec3& v, double t) const;
  /// Stone i has landed (on the bed or the deposit, dem_state_.landing_time): it feels the
  /// near-bed current.
  bool near_bed(std::size_t i) const;
  void prepare_contacts(const ContactSetup& c);
  void record_frame();
  bool all_settled() const;

  OneWayModel model_;
  LoadParams load_params_;  ///< the load equation's parameters (fluid_load.hpp)
  RunControls controls_;
  std::optional<dem::DemModel> dem_model_;  ///< contacts and two-way only
  RunState s_;                              ///< everything the run changes (run_state.hpp)
};

}  // namespace riprap::coupling

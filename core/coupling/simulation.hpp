#pragma once
// The run loop of one-way coupling (the prescribed current moves the stones; the stones do not
// move the water). It advances every stone frame by frame (output cadence in simulated time),
// records a frame after each, and stops when every stone has landed and come to rest or left
// the domain ("auto") or at a fixed end time. Two ways to move stones:
//  - point particles (contact model "none"): each stone sub-steps on its own drag relaxation
//    time with RK4 and exact event location, and the bed stops it at first contact
//    (one_way.hpp);
//  - with contacts (Hertz-Mindlin DEM, dem/advance.hpp): contact-sized steps only for stones in
//    or near contact, per-stone drag-relaxation steps in free flight; stones bounce, roll and
//    pile up on the bed. The DEM advances in outer steps of RunControls::outer_step on a fixed
//    time grid, never cut at frame times, so the output cadence changes no result. A stone released
//    above the water falls ballistically (air drag neglected) to its exact water-entry point before
//    it joins the DEM.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coupling/flow_source.hpp"
#include "coupling/one_way.hpp"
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

/// State of every stone at one output time (index = stone index of particles()).
struct Frame {
  double time = 0.0;
  std::vector<Vec3> x, v, omega;
  std::vector<Vec3> fluid_force;    ///< drag + buoyancy + pressure/added-mass terms [N]
  std::vector<Vec3> contact_force;  ///< bed and stone contacts [N]
  std::vector<StoneStatus> status;
};
inline constexpr std::uint32_t kFrameLayout = 1;  ///< checkpoint layout of Frame
void save(ArchiveWriter& ar, const Frame& f);
void restore(ArchiveReader& ar, Frame& f);

struct Progress {
  double time = 0.0, expected_end = 0.0;
  std::size_t landed = 0, exited = 0, total = 0;
};

/// What the contact stepping did over the run (zero without contacts).
struct ContactTotals {
  std::int64_t contact_substeps = 0, free_substeps = 0, particle_steps = 0;
  double dt_min = 0.0, dt_max = 0.0;  ///< DEM substeps used [s]
  std::size_t max_contacts = 0;
  int fallbacks = 0;
  std::int64_t outer_steps = 0;                   ///< dem::advance calls (frames, join events)
  double outer_dt_min = 0.0, outer_dt_max = 0.0;  ///< their lengths [s]
  std::int64_t contact_particle_steps = 0;        ///< stone-steps taken at the contact step
  std::size_t max_contact_mode = 0;               ///< most stones in contact mode in one call
  std::size_t sleeps = 0, wakes = 0;              ///< stones that fell asleep / were woken
  std::size_t max_sleeping = 0, sleeping_at_end = 0;
};
void save(ArchiveWriter& ar, const ContactTotals& c);
void restore(ArchiveReader& ar, ContactTotals& c);
/// Adds one outer step of length dt (one dem::advance call, or the DEM sub-steps of one two-way
/// outer step) with its statistics to the run's totals; the one sum of both DEM paths.
void add_outer_step(ContactTotals& c, const dem::AdvanceStats& st, double dt);

class OneWaySimulation {
 public:
  /// two_way.enabled: the grid fluid and the stones in one coupled loop (two_way.hpp); it runs
  /// the DEM (contacts on) whatever `contacts` says.
  OneWaySimulation(OneWayModel model, const std::vector<StoneInit>& stones, RunControls controls,
                   ContactSetup contacts = {}, const TwoWaySetup& two_way = {});

  /// Adds a per-stone velocity perturbation to the flow the stones feel (flow_source.hpp; e.g.
  /// turbulent dispersion); call before the first advance_frame(). Its state is saved with the
  /// run (save_state).
  void add_flow_perturbation(std::shared_ptr<FlowPerturbation> perturbation);
  /// The flow the one-way paths sample (the prescribed current and any perturbations).
  const FlowSource& flow() const { return *flow_; }

  bool finished() const { return finished_; }
  /// Advances to the next frame time (or to the end), records the frame.
  void advance_frame();
  Progress progress() const;

  double time() const { return t_; }
  std::int64_t steps() const;
  bool contacts() const { return dem_model_.has_value(); }
  /// Contacts with sleeping of resting stones (dem/advance.hpp, "Sleeping").
  bool contact_sleep() const { return contacts() && dem_model_->sleep.enabled; }
  /// Stones crushed between two bodies so far (docs/dem.md, "Crushed stones").
  std::size_t crushed_stones() const {
    return static_cast<std::size_t>(
        std::count(dem_state_.crushed.begin(), dem_state_.crushed.end(), std::uint8_t{1}));
  }
  const ContactTotals& contact_totals() const { return totals_; }
  /// Guard for "auto" runs: if stones are still moving at this time the run stops with an error.
  double time_cap() const { return time_cap_; }
  const OneWayModel& model() const { return model_; }
  const dem::Particles& particles() const { return p_; }
  const std::vector<StoneTrack>& tracks() const { return tracks_; }
  const std::vector<Frame>& frames() const { return frames_; }
  /// Two-way coupling: the coupler (grid solver, totals); null otherwise.
  const TwoWayCoupler* two_way() const { return two_way_.get(); }
  /// Two-way: the grid flow at the time of frames()[k], while the run holds it (flow snapshots
  /// are streamed: each is held until release_flow_frames() passes it, the latest always);
  /// null otherwise.
  const fluid::FlowSnapshot* flow_frame(std::size_t k) const;
  /// Two-way: the files (and a checkpoint's frame log) have taken the snapshots of the frames
  /// before k; the run drops them, except the latest. No-op for one-way runs.
  void release_flow_frames(std::size_t k);
  /// Still-water terminal speed of each stone under the model's drag law [m/s].
  const std::vector<double>& terminal_speeds() const { return w_s_; }

  /// Checkpoint of the whole mutable run state except the recorded frames (which a checkpoint
  /// keeps in its append-only frame log): particles, tracks, clocks, DEM state with contact
  /// histories and neighbour list, step statistics. Taken between advance_frame() calls.
  void save_state(ArchiveWriter& ar) const;
  /// Restores a save_state() of a simulation built from the same scene, with the frames it had
  /// recorded; continuing from here is bit-identical to never having stopped. Throws
  /// CheckpointError if the checkpoint does not fit this simulation. A two-way run holds no flow
  /// snapshot of the restored frames (their files were written before the checkpoint).
  void restore_state(ArchiveReader& ar, std::vector<Frame> frames);

 private:
  void advance_point_particles(double t1);
  void advance_with_contacts(double t1);  // contact_run.cpp
  double plan_joins(double t, double t1, std::vector<std::uint32_t>& cand,
                    std::vector<std::uint32_t>& early, dem::AdvanceStats& pre);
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
  LoadParams load_params_;            ///< the load equation's parameters (fluid_load.hpp)
  std::shared_ptr<FlowSource> flow_;  ///< what the stones feel (one-way paths)
  RunControls controls_;
  dem::Particles p_;
  std::vector<StoneTrack> tracks_;
  std::vector<double> w_s_;
  std::vector<Frame> frames_;
  double t_ = 0.0, expected_end_ = 0.0, time_cap_ = 0.0;
  bool finished_ = false;
  // Contacts only:
  std::optional<dem::DemModel> dem_model_;
  dem::DemState dem_state_;
  std::vector<double> join_time_;  ///< when each stone joins the DEM (release or water entry)
  std::vector<Vec3> join_x_, join_v_;
  std::vector<double> rest_speed_;  ///< below this a landed stone counts as at rest [m/s]
  ContactTotals totals_;
  std::shared_ptr<TwoWayCoupler> two_way_;  ///< two-way coupling only
};

}  // namespace riprap::coupling

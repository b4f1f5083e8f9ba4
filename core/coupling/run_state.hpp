#pragma once
// The state of a run, in one plain struct (RunState), and the read-only view of it that the
// writers (core/io) and the app's reports take (RunView). The simulation (simulation.hpp) owns
// the state and advances it; everything else reads it through the view, which cannot advance,
// restore or change the run.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

#include "common/archive.hpp"
#include "coupling/flow_source.hpp"
#include "coupling/one_way.hpp"
#include "coupling/two_way.hpp"
#include "dem/dem_model.hpp"
#include "dem/particles.hpp"
#include "fluid/flow_snapshot.hpp"

namespace riprap::coupling {

/// State of every stone at one output time (index = stone index of the run's particles).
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

/// Everything a run changes as it goes, and what it derived from its stones at the start and
/// keeps in its checkpoints. The model, the controls and the contact model are fixed for the run
/// and live beside it (simulation.hpp).
struct RunState {
  dem::Particles particles;
  std::vector<StoneTrack> tracks;
  std::vector<double> terminal_speed;  ///< still-water terminal speed per stone [m/s]
  std::vector<Frame> frames;           ///< recorded so far (index = frame number)
  double t = 0.0;                      ///< simulated time [s]
  double expected_end = 0.0;           ///< for the progress line [s]
  double time_cap = 0.0;  ///< guard of "auto" runs: stones still moving then stop the run [s]
  bool finished = false;
  /// What the stones feel on the one-way paths (the prescribed current and any perturbation,
  /// whose state is part of the run's).
  std::shared_ptr<FlowSource> flow;
  // The DEM paths (one-way with contacts, two-way):
  dem::DemState dem;
  std::vector<double> join_time;  ///< when each stone joins the DEM (release or water entry) [s]
  std::vector<Vec3> join_x, join_v;
  std::vector<double> rest_speed;  ///< below this a landed stone counts as at rest [m/s]
  ContactTotals totals;
  /// Two-way coupling only (the grid solver, the exchange, the flow snapshots); else null.
  std::shared_ptr<TwoWayCoupler> two_way;
};

/// The joins of the DEM paths (contact_run.cpp, two_way.cpp), the part they share. Stone i at
/// time t: released if its release time has come (pending -> moving, submerged if released under
/// water); true while it has still to join the DEM (not active, not exited, not landed).
bool release_for_join(RunState& s, const OneWayModel& m, std::size_t i, double t, double eps);
/// A stone released but not yet in the water: on its ballistic path at t (for the frames), from
/// its release point to its water entry (join_x, join_v at join_time).
void place_in_air(RunState& s, const Vec3& gravity, std::size_t i, double t);

/// A read-only view of a run: references into its live state (a view taken before the loop
/// follows the run as it goes) and the figures derived from it. For the writers of core/io and
/// the app's reports; valid while the simulation it came from lives.
class RunView {
 public:
  /// dem: the run's contact model, null for point particles.
  RunView(const OneWayModel& model, const RunState& state, const dem::DemModel* dem)
      : model_(&model), state_(&state), dem_(dem) {}

  const OneWayModel& model() const { return *model_; }
  const dem::Particles& particles() const { return state_->particles; }
  const std::vector<StoneTrack>& tracks() const { return state_->tracks; }
  const std::vector<Frame>& frames() const { return state_->frames; }
  /// Still-water terminal speed of each stone under the model's drag law [m/s].
  const std::vector<double>& terminal_speeds() const { return state_->terminal_speed; }
  double time() const { return state_->t; }
  bool finished() const { return state_->finished; }
  /// Integration steps so far: the DEM's stone-steps with contacts, else the stones' own.
  std::int64_t steps() const;
  Progress progress() const;
  bool contacts() const { return dem_ != nullptr; }
  /// Contacts with sleeping of resting stones (dem/advance.hpp, "Sleeping").
  bool contact_sleep() const { return dem_ != nullptr && dem_->sleep.enabled; }
  const ContactTotals& contact_totals() const { return state_->totals; }
  /// Stones crushed between two bodies so far (docs/dem.md, "Crushed stones").
  std::size_t crushed_stones() const {
    return static_cast<std::size_t>(
        std::count(state_->dem.crushed.begin(), state_->dem.crushed.end(), std::uint8_t{1}));
  }
  /// Two-way coupling: the coupler (grid solver, totals); null otherwise.
  const TwoWayCoupler* two_way() const { return state_->two_way.get(); }
  /// Two-way: the grid flow at the time of frames()[k], while the run holds it (flow snapshots
  /// are streamed, simulation.hpp release_flow_frames); null otherwise.
  const fluid::FlowSnapshot* flow_frame(std::size_t k) const {
    return state_->two_way ? state_->two_way->flow_frame(k) : nullptr;
  }
  /// Writes the checkpoint of the run's whole mutable state except the recorded frames (a
  /// checkpoint keeps those in its append-only frame log): particles, tracks, clocks, DEM state
  /// with contact histories and neighbour list, step statistics, the flow source's state and
  /// the two-way coupler's. Read back by the simulation (restore_state).
  void save_state(ArchiveWriter& ar) const;

 private:
  const OneWayModel* model_;
  const RunState* state_;
  const dem::DemModel* dem_;
};

}  // namespace riprap::coupling

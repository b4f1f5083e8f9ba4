#pragma once
// The run loop. Advances every stone frame by frame (output cadence in simulated time), records
// a frame of the state after each, and stops when every stone has landed or left the domain
// ("auto") or at a fixed end time. With one-way coupling each stone sub-steps on its own drag
// relaxation time inside the frame interval (see one_way.hpp).
#include <cstdint>
#include <string>
#include <vector>

#include "coupling/one_way.hpp"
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
  bool auto_end = true;          ///< until every stone has landed (and rests) or exited
  double end_time = 0.0;         ///< fixed end [s] when !auto_end
  double frame_interval = 0.05;  ///< [s] of simulated time between recorded frames
};

/// State of every stone at one output time (index = stone index of particles()).
struct Frame {
  double time = 0.0;
  std::vector<Vec3> x, v, omega;
  std::vector<Vec3> fluid_force;    ///< drag + buoyancy + pressure/added-mass terms [N]
  std::vector<Vec3> contact_force;  ///< bed and stone contacts [N] (zero until DEM is wired in)
  std::vector<StoneStatus> status;
};

struct Progress {
  double time = 0.0, expected_end = 0.0;
  std::size_t landed = 0, exited = 0, total = 0;
};

class OneWaySimulation {
 public:
  OneWaySimulation(OneWayModel model, const std::vector<StoneInit>& stones, RunControls controls);

  bool finished() const { return finished_; }
  /// Advances to the next frame time (or to the end), records the frame.
  void advance_frame();
  Progress progress() const;

  double time() const { return t_; }
  std::int64_t steps() const;
  /// Guard for "auto" runs: if stones are still moving at this time the run stops with an error.
  double time_cap() const { return time_cap_; }
  const OneWayModel& model() const { return model_; }
  const dem::Particles& particles() const { return p_; }
  const std::vector<StoneTrack>& tracks() const { return tracks_; }
  const std::vector<Frame>& frames() const { return frames_; }
  /// Still-water terminal speed of each stone under the model's drag law [m/s].
  const std::vector<double>& terminal_speeds() const { return w_s_; }

 private:
  void record_frame();
  bool all_settled() const;

  OneWayModel model_;
  RunControls controls_;
  dem::Particles p_;
  std::vector<StoneTrack> tracks_;
  std::vector<double> w_s_;
  std::vector<Frame> frames_;
  double t_ = 0.0, expected_end_ = 0.0, time_cap_ = 0.0;
  bool finished_ = false;
};

}  // namespace riprap::coupling

#include "coupling/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

#include "common/error.hpp"

namespace riprap::coupling {

Simulation::Simulation(OneWayModel model, const std::vector<StoneInit>& stones,
                       RunControls controls, ContactSetup contacts, const TwoWaySetup& two_way)
    : model_(std::move(model)), load_params_(load_params(model_)), controls_(controls) {
  s_.flow = std::make_shared<PrescribedFlow>(model_);
  s_.particles.reserve(stones.size());
  s_.tracks.resize(stones.size());
  s_.terminal_speed.resize(stones.size());
  double last_release = 0.0, slowest_fall = 0.0;
  for (std::size_t i = 0; i < stones.size(); ++i) {
    const StoneInit& s = stones[i];
    s_.particles.add_sphere(s.id, s.cls, s.position, s.diameter, s.density);
    s_.particles.v[i] = s.velocity;
    s_.particles.omega[i] = s.angular_velocity;
    s_.particles.active[i] = 0;
    s_.tracks[i].release_time = s.release_time;
    s_.tracks[i].release_point = s.position;
    const StoneBody body{s.diameter, s_.particles.mass[i]};
    const double fall = std::max(
        0.0, s.position.z() - 0.5 * s.diameter - model_.bed.height(s.position.x(), s.position.y()));
    double t_fall;
    if (model_.water.present) {
      s_.terminal_speed[i] = terminal_speed(model_, body);
      t_fall = fall / s_.terminal_speed[i];
    } else {
      s_.terminal_speed[i] = 0.0;
      t_fall = std::sqrt(2.0 * fall / std::max(model_.gravity.norm(), 1e-12));
    }
    last_release = std::max(last_release, s.release_time);
    slowest_fall = std::max(slowest_fall, t_fall);
    s_.expected_end = std::max(s_.expected_end, s.release_time + t_fall);
  }
  // A stone sinks at least at a fraction of its terminal speed once spun up; 20x the slowest
  // still-water fall plus a minute leaves room for any current profile and still stops a run
  // that could never end (a guard, not a physics limit).
  s_.time_cap = last_release + 20.0 * slowest_fall + 60.0;
  if (!controls_.auto_end) s_.expected_end = controls_.end_time;
  if (two_way.enabled) {  // the coupled loop moves the stones with the DEM
    contacts.enabled = true;
    s_.two_way = std::make_shared<TwoWayCoupler>(two_way, model_);
  }
  if (contacts.enabled) prepare_contacts(contacts);
  record_frame();
}

void Simulation::add_flow_perturbation(std::shared_ptr<FlowPerturbation> perturbation) {
  if (s_.two_way) {  // the coupler samples the grid through its own source (two_way.hpp)
    s_.two_way->set_flow_perturbation(std::move(perturbation));
    return;
  }
  s_.flow = std::make_shared<PerturbedFlow>(std::move(s_.flow), std::move(perturbation));
}

bool Simulation::all_settled() const {
  for (std::size_t i = 0; i < s_.tracks.size(); ++i) {
    const StoneTrack& tr = s_.tracks[i];
    if (tr.status == StoneStatus::exited) continue;
    if (tr.status != StoneStatus::landed) return false;
    if (contacts() && s_.particles.v[i].norm() >= s_.rest_speed[i]) return false;  // still rolling
  }
  return true;
}

void Simulation::advance_frame() {
  if (s_.finished) return;
  // The DEM paths (one-way with contacts, two-way) run on a fixed outer-step grid whatever the
  // output cadence (contact_run.cpp); point particles step stone by stone.
  if (contacts()) {
    advance_frame_on_grid();
    return;
  }
  double t1 = s_.t + controls_.frame_interval;
  if (!controls_.auto_end) t1 = std::min(t1, controls_.end_time);
  advance_point_particles(t1);
  s_.t = t1;
  if (controls_.auto_end && all_settled()) {
    // Point particles end at the last event rather than at the frame boundary after it.
    double t_last = s_.frames.back().time;
    for (const auto& tr : s_.tracks) {
      t_last = std::max(t_last, tr.status == StoneStatus::landed ? tr.rest_time : tr.exit_time);
    }
    s_.t = t_last;
    s_.finished = true;
  } else if (!controls_.auto_end && s_.t >= controls_.end_time) {
    s_.finished = true;
  } else if (controls_.auto_end && s_.t > s_.time_cap) {
    throw_time_cap();
  }
  record_frame();
}

// The guard of "auto" runs: name what keeps the run going, how many stones and the fastest.
void Simulation::throw_time_cap() const {
  // Name what keeps the run going: how many stones, and the fastest of them.
  std::size_t moving = 0, fastest = 0;
  for (std::size_t i = 0; i < s_.tracks.size(); ++i) {
    const StoneTrack& tr = s_.tracks[i];
    if (tr.status == StoneStatus::exited) continue;
    if (tr.status == StoneStatus::landed &&
        (!contacts() || s_.particles.v[i].norm() < s_.rest_speed[i]))
      continue;
    if (moving++ == 0 || s_.particles.v[i].norm() > s_.particles.v[fastest].norm()) fastest = i;
  }
  const Vec3& x = s_.particles.x[fastest];
  throw NumericalError(
      "time cap", "t = " + std::to_string(s_.t) + " s",
      std::to_string(moving) + " stones are still moving long after their expected landing (" +
          "fastest: stone " + std::to_string(s_.particles.id[fastest]) + ", " +
          (s_.tracks[fastest].status == StoneStatus::landed ? "landed" : "not landed") + ", " +
          std::to_string(s_.particles.v[fastest].norm()) + " m/s at (" + std::to_string(x.x()) +
          ", " + std::to_string(x.y()) + ", " + std::to_string(x.z()) +
          ") m); the run was stopped instead of running on (a fixed time.end avoids this)");
}

void Simulation::advance_point_particles(double t1) {
  const auto n = static_cast<std::ptrdiff_t>(s_.particles.size());
  // Stones are independent in one-way coupling; each writes only its own slots, so the result
  // does not depend on the thread count or schedule. An exception must not leave the parallel
  // region (that terminates the program): the one of the lowest stone index is kept and rethrown.
  std::exception_ptr error;
  std::ptrdiff_t error_index = n;
  // Threads pay off only for large groups: a frame of a few hundred stones is ~0.1 ms of work,
  // less than waking a thread team on a loaded machine.
#pragma omp parallel for schedule(dynamic, 8) if (n >= 2048)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    try {
      const StoneBody body{2.0 * s_.particles.radius[i], s_.particles.mass[i]};
      advance_stone(model_, *s_.flow, load_params_, i, body, s_.particles.id[i], s_.t, t1,
                    s_.particles.x[i], s_.particles.v[i], s_.tracks[i]);
      s_.particles.active[i] = s_.tracks[i].status == StoneStatus::moving ? 1 : 0;
    } catch (...) {
#pragma omp critical(riprap_one_way_error)
      if (k < error_index) {
        error_index = k;
        error = std::current_exception();
      }
    }
  }
  if (error) std::rethrow_exception(error);
}

void Simulation::record_frame() {
  Frame f;
  f.time = s_.t;
  f.x = s_.particles.x;
  f.v = s_.particles.v;
  f.omega = s_.particles.omega;
  f.status.reserve(s_.tracks.size());
  f.fluid_force.reserve(s_.tracks.size());
  for (std::size_t i = 0; i < s_.tracks.size(); ++i) {
    const StoneTrack& tr = s_.tracks[i];
    f.status.push_back(tr.status);
    const bool in_water = tr.status != StoneStatus::pending && tr.submerged;
    if (!in_water) {
      f.fluid_force.push_back(Vec3::Zero());
      continue;
    }
    FlowSample w = s_.flow->sample(i, s_.particles.x[i], s_.t);
    w.water = true;  // the track's surface event decides (a point particle's entry is on it)
    const bool free = tr.status == StoneStatus::moving && !(contacts() && near_bed(i));
    f.fluid_force.push_back(water_force(load_params_, 2.0 * s_.particles.radius[i],
                                        s_.particles.mass[i], w, s_.particles.v[i], free));
  }
  f.contact_force = contacts() ? s_.dem.force : std::vector<Vec3>(s_.tracks.size(), Vec3::Zero());
  if (s_.two_way) {  // the grid's force on the stones, and the flow at this frame's time
    if (s_.two_way->stone_fluid_force().size() == s_.tracks.size())
      f.fluid_force = s_.two_way->stone_fluid_force();
    s_.two_way->record_flow_frame();
  }
  s_.frames.push_back(std::move(f));
}

// Reads what RunView::save_state (run_state.cpp) wrote, field for field.
void Simulation::restore_state(ArchiveReader& ar, std::vector<Frame> frames) {
  ar.begin("coupling::Simulation", 3);
  if (ar.get<std::uint64_t>() != frames.size())
    throw CheckpointError("checkpoint: frame log and state disagree on the number of frames");
  const std::vector<std::int64_t> ids = s_.particles.id;
  dem::restore(ar, s_.particles);
  if (s_.particles.id != ids)
    throw CheckpointError("checkpoint: its stones (" + std::to_string(s_.particles.size()) +
                          ") are not the stones of the scene (" + std::to_string(ids.size()) + ")");
  ar.get_structs("coupling::StoneTrack", kStoneTrackLayout, s_.tracks);
  ar.get(s_.terminal_speed);
  ar.get(s_.t);
  ar.get(s_.expected_end);
  ar.get(s_.time_cap);
  ar.get(s_.finished);
  if (ar.get<bool>() != contacts())
    throw CheckpointError("checkpoint: contact model differs from the scene's");
  if (contacts()) {
    dem::restore(ar, s_.dem);
    ar.get(s_.join_time);
    ar.get(s_.join_x);
    ar.get(s_.join_v);
    ar.get(s_.rest_speed);
    restore(ar, s_.totals);
  }
  ar.begin("coupling::FlowSource", 1);
  s_.flow->restore(ar);
  if (ar.get<bool>() != (s_.two_way != nullptr))
    throw CheckpointError(
        "checkpoint: fluid coupling (one-way / two-way) differs from the scene's");
  if (s_.two_way) {
    s_.two_way->restore_state(ar);
    s_.two_way->resume_flow_frames(frames.size());
  }
  if (s_.tracks.size() != s_.particles.size() || s_.terminal_speed.size() != s_.particles.size())
    throw CheckpointError("checkpoint corrupt: per-stone arrays of different lengths");
  s_.frames = std::move(frames);
}

}  // namespace riprap::coupling

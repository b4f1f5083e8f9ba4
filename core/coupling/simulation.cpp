#include "coupling/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

#include "common/error.hpp"

namespace riprap::coupling {

OneWaySimulation::OneWaySimulation(OneWayModel model, const std::vector<StoneInit>& stones,
                                   RunControls controls, ContactSetup contacts,
                                   const TwoWaySetup& two_way)
    : model_(std::move(model)),
      load_params_(load_params(model_)),
      flow_(std::make_shared<PrescribedFlow>(model_)),
      controls_(controls) {
  p_.reserve(stones.size());
  tracks_.resize(stones.size());
  w_s_.resize(stones.size());
  double last_release = 0.0, slowest_fall = 0.0;
  for (std::size_t i = 0; i < stones.size(); ++i) {
    const StoneInit& s = stones[i];
    p_.add_sphere(s.id, s.cls, s.position, s.diameter, s.density);
    p_.v[i] = s.velocity;
    p_.omega[i] = s.angular_velocity;
    p_.active[i] = 0;
    tracks_[i].release_time = s.release_time;
    tracks_[i].release_point = s.position;
    const StoneBody body{s.diameter, p_.mass[i]};
    const double fall = std::max(
        0.0, s.position.z() - 0.5 * s.diameter - model_.bed.height(s.position.x(), s.position.y()));
    double t_fall;
    if (model_.water.present) {
      w_s_[i] = terminal_speed(model_, body);
      t_fall = fall / w_s_[i];
    } else {
      w_s_[i] = 0.0;
      t_fall = std::sqrt(2.0 * fall / std::max(model_.gravity.norm(), 1e-12));
    }
    last_release = std::max(last_release, s.release_time);
    slowest_fall = std::max(slowest_fall, t_fall);
    expected_end_ = std::max(expected_end_, s.release_time + t_fall);
  }
  // A stone sinks at least at a fraction of its terminal speed once spun up; 20x the slowest
  // still-water fall plus a minute leaves room for any current profile and still stops a run
  // that could never end (a guard, not a physics limit).
  time_cap_ = last_release + 20.0 * slowest_fall + 60.0;
  if (!controls_.auto_end) expected_end_ = controls_.end_time;
  if (two_way.enabled) {  // the coupled loop moves the stones with the DEM
    contacts.enabled = true;
    two_way_ = std::make_shared<TwoWayCoupler>(two_way, model_);
  }
  if (contacts.enabled) prepare_contacts(contacts);
  record_frame();
}

void OneWaySimulation::add_flow_perturbation(std::shared_ptr<FlowPerturbation> perturbation) {
  if (two_way_) {  // the coupler samples the grid through its own source (two_way.hpp)
    two_way_->set_flow_perturbation(std::move(perturbation));
    return;
  }
  flow_ = std::make_shared<PerturbedFlow>(std::move(flow_), std::move(perturbation));
}

std::int64_t OneWaySimulation::steps() const {
  if (contacts()) return totals_.particle_steps;
  std::int64_t n = 0;
  for (const auto& tr : tracks_) n += tr.steps;
  return n;
}

bool OneWaySimulation::all_settled() const {
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    const StoneTrack& tr = tracks_[i];
    if (tr.status == StoneStatus::exited) continue;
    if (tr.status != StoneStatus::landed) return false;
    if (contacts() && p_.v[i].norm() >= rest_speed_[i]) return false;  // still rolling
  }
  return true;
}

void OneWaySimulation::advance_frame() {
  if (finished_) return;
  // The DEM paths (one-way with contacts, two-way) run on a fixed outer-step grid whatever the
  // output cadence (contact_run.cpp); point particles step stone by stone.
  if (contacts()) {
    advance_frame_on_grid();
    return;
  }
  double t1 = t_ + controls_.frame_interval;
  if (!controls_.auto_end) t1 = std::min(t1, controls_.end_time);
  advance_point_particles(t1);
  t_ = t1;
  if (controls_.auto_end && all_settled()) {
    // Point particles end at the last event rather than at the frame boundary after it.
    double t_last = frames_.back().time;
    for (const auto& tr : tracks_) {
      t_last = std::max(t_last, tr.status == StoneStatus::landed ? tr.rest_time : tr.exit_time);
    }
    t_ = t_last;
    finished_ = true;
  } else if (!controls_.auto_end && t_ >= controls_.end_time) {
    finished_ = true;
  } else if (controls_.auto_end && t_ > time_cap_) {
    throw_time_cap();
  }
  record_frame();
}

// The guard of "auto" runs: name what keeps the run going, how many stones and the fastest.
void OneWaySimulation::throw_time_cap() const {
  // Name what keeps the run going: how many stones, and the fastest of them.
  std::size_t moving = 0, fastest = 0;
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    const StoneTrack& tr = tracks_[i];
    if (tr.status == StoneStatus::exited) continue;
    if (tr.status == StoneStatus::landed && (!contacts() || p_.v[i].norm() < rest_speed_[i]))
      continue;
    if (moving++ == 0 || p_.v[i].norm() > p_.v[fastest].norm()) fastest = i;
  }
  const Vec3& x = p_.x[fastest];
  throw NumericalError(
      "time cap", "t = " + std::to_string(t_) + " s",
      std::to_string(moving) + " stones are still moving long after their expected landing (" +
          "fastest: stone " + std::to_string(p_.id[fastest]) + ", " +
          (tracks_[fastest].status == StoneStatus::landed ? "landed" : "not landed") + ", " +
          std::to_string(p_.v[fastest].norm()) + " m/s at (" + std::to_string(x.x()) + ", " +
          std::to_string(x.y()) + ", " + std::to_string(x.z()) +
          ") m); the run was stopped instead of running on (a fixed time.end avoids this)");
}

void OneWaySimulation::advance_point_particles(double t1) {
  const auto n = static_cast<std::ptrdiff_t>(p_.size());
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
      const StoneBody body{2.0 * p_.radius[i], p_.mass[i]};
      advance_stone(model_, *flow_, load_params_, i, body, p_.id[i], t_, t1, p_.x[i], p_.v[i],
                    tracks_[i]);
      p_.active[i] = tracks_[i].status == StoneStatus::moving ? 1 : 0;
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

void OneWaySimulation::record_frame() {
  Frame f;
  f.time = t_;
  f.x = p_.x;
  f.v = p_.v;
  f.omega = p_.omega;
  f.status.reserve(tracks_.size());
  f.fluid_force.reserve(tracks_.size());
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    const StoneTrack& tr = tracks_[i];
    f.status.push_back(tr.status);
    const bool in_water = tr.status != StoneStatus::pending && tr.submerged;
    if (!in_water) {
      f.fluid_force.push_back(Vec3::Zero());
      continue;
    }
    FlowSample w = flow_->sample(i, p_.x[i], t_);
    w.water = true;  // the track's surface event decides (a point particle's entry is on it)
    const bool free = tr.status == StoneStatus::moving && !(contacts() && near_bed(i));
    f.fluid_force.push_back(
        water_force(load_params_, 2.0 * p_.radius[i], p_.mass[i], w, p_.v[i], free));
  }
  f.contact_force = contacts() ? dem_state_.force : std::vector<Vec3>(tracks_.size(), Vec3::Zero());
  if (two_way_) {  // the grid's force on the stones, and the flow at this frame's time
    if (two_way_->stone_fluid_force().size() == tracks_.size())
      f.fluid_force = two_way_->stone_fluid_force();
    two_way_->record_flow_frame();
  }
  frames_.push_back(std::move(f));
}

Progress OneWaySimulation::progress() const {
  Progress pr;
  pr.time = t_;
  pr.expected_end = expected_end_;
  pr.total = tracks_.size();
  for (const auto& tr : tracks_) {
    pr.landed += tr.status == StoneStatus::landed;
    pr.exited += tr.status == StoneStatus::exited;
  }
  return pr;
}

}  // namespace riprap::coupling

namespace riprap::coupling {

void save(ArchiveWriter& ar, const Frame& f) {
  ar.put(f.time);
  ar.put(f.x);
  ar.put(f.v);
  ar.put(f.omega);
  ar.put(f.fluid_force);
  ar.put(f.contact_force);
  ar.put(f.status);
}

void restore(ArchiveReader& ar, Frame& f) {
  ar.get(f.time);
  ar.get(f.x);
  ar.get(f.v);
  ar.get(f.omega);
  ar.get(f.fluid_force);
  ar.get(f.contact_force);
  ar.get(f.status);
}

void add_outer_step(ContactTotals& c, const dem::AdvanceStats& st, double dt) {
  c.contact_substeps += st.contact_substeps;
  c.free_substeps += st.free_substeps;
  c.particle_steps += st.particle_steps;
  c.max_contacts = std::max(c.max_contacts, st.max_contacts);
  c.fallbacks += st.fallbacks;
  c.outer_dt_min = c.outer_steps ? std::min(c.outer_dt_min, dt) : dt;
  c.outer_dt_max = std::max(c.outer_dt_max, dt);
  ++c.outer_steps;
  c.contact_particle_steps += st.particle_steps - st.free_substeps;  // free flight: one stone
  c.max_contact_mode = std::max(c.max_contact_mode, st.contact_mode);
  c.sleeps += st.sleeps;
  c.wakes += st.wakes;
  c.max_sleeping = std::max(c.max_sleeping, st.sleeping);
  c.sleeping_at_end = st.sleeping;
  if (st.dt_max > 0.0) {
    c.dt_min = c.dt_min > 0.0 ? std::min(c.dt_min, st.dt_min) : st.dt_min;
    c.dt_max = std::max(c.dt_max, st.dt_max);
  }
}

// ContactTotals layout 2: + outer steps, contact particle-steps, contact mode and sleep counts.
void save(ArchiveWriter& ar, const ContactTotals& c) {
  ar.begin("coupling::ContactTotals", 2);
  ar.put(c.contact_substeps);
  ar.put(c.free_substeps);
  ar.put(c.particle_steps);
  ar.put(c.dt_min);
  ar.put(c.dt_max);
  ar.put(static_cast<std::uint64_t>(c.max_contacts));
  ar.put(c.fallbacks);
  ar.put(c.outer_steps);
  ar.put(c.outer_dt_min);
  ar.put(c.outer_dt_max);
  ar.put(c.contact_particle_steps);
  for (std::size_t v : {c.max_contact_mode, c.sleeps, c.wakes, c.max_sleeping, c.sleeping_at_end})
    ar.put(static_cast<std::uint64_t>(v));
}

void restore(ArchiveReader& ar, ContactTotals& c) {
  ar.begin("coupling::ContactTotals", 2);
  ar.get(c.contact_substeps);
  ar.get(c.free_substeps);
  ar.get(c.particle_steps);
  ar.get(c.dt_min);
  ar.get(c.dt_max);
  c.max_contacts = static_cast<std::size_t>(ar.get<std::uint64_t>());
  ar.get(c.fallbacks);
  ar.get(c.outer_steps);
  ar.get(c.outer_dt_min);
  ar.get(c.outer_dt_max);
  ar.get(c.contact_particle_steps);
  for (std::size_t* v :
       {&c.max_contact_mode, &c.sleeps, &c.wakes, &c.max_sleeping, &c.sleeping_at_end})
    *v = static_cast<std::size_t>(ar.get<std::uint64_t>());
}

// The model (current, drag law, domain) and the controls are immutable and rebuilt from the
// scene; everything the loop changes is here. Hook for the fluid grid solver: when it joins the
// loop, its fields (velocity, pressure, fluid fraction, exchange terms, old time levels of PISO)
// are saved here, after the DEM state, with their own save()/restore() next to the fluid state
// struct, and the layout version below goes up. Layout 2: + the flow source's state and the
// two-way coupler's (TwoWayCoupler::save_state, with the grid solver's fields).
void OneWaySimulation::save_state(ArchiveWriter& ar) const {
  ar.begin("coupling::OneWaySimulation", 2);
  ar.put(static_cast<std::uint64_t>(frames_.size()));
  dem::save(ar, p_);
  ar.put_structs("coupling::StoneTrack", kStoneTrackLayout, tracks_);
  ar.put(w_s_);
  ar.put(t_);
  ar.put(expected_end_);
  ar.put(time_cap_);
  ar.put(finished_);
  ar.put(contacts());
  if (contacts()) {
    dem::save(ar, dem_state_);
    ar.put(join_time_);
    ar.put(join_x_);
    ar.put(join_v_);
    ar.put(rest_speed_);
    save(ar, totals_);
  }
  ar.begin("coupling::FlowSource", 1);  // the flow source's own state (perturbations)
  flow_->save(ar);
  ar.put(two_way_ != nullptr);
  if (two_way_) two_way_->save_state(ar);  // solver fields, exchange, audit, totals, clock
}

void OneWaySimulation::restore_state(ArchiveReader& ar, std::vector<Frame> frames) {
  ar.begin("coupling::OneWaySimulation", 2);
  if (ar.get<std::uint64_t>() != frames.size())
    throw CheckpointError("checkpoint: frame log and state disagree on the number of frames");
  const std::vector<std::int64_t> ids = p_.id;
  dem::restore(ar, p_);
  if (p_.id != ids)
    throw CheckpointError("checkpoint: its stones (" + std::to_string(p_.size()) +
                          ") are not the stones of the scene (" + std::to_string(ids.size()) + ")");
  ar.get_structs("coupling::StoneTrack", kStoneTrackLayout, tracks_);
  ar.get(w_s_);
  ar.get(t_);
  ar.get(expected_end_);
  ar.get(time_cap_);
  ar.get(finished_);
  if (ar.get<bool>() != contacts())
    throw CheckpointError("checkpoint: contact model differs from the scene's");
  if (contacts()) {
    dem::restore(ar, dem_state_);
    ar.get(join_time_);
    ar.get(join_x_);
    ar.get(join_v_);
    ar.get(rest_speed_);
    restore(ar, totals_);
  }
  ar.begin("coupling::FlowSource", 1);
  flow_->restore(ar);
  if (ar.get<bool>() != (two_way_ != nullptr))
    throw CheckpointError(
        "checkpoint: fluid coupling (one-way / two-way) differs from the scene's");
  if (two_way_) {
    two_way_->restore_state(ar);
    two_way_->resume_flow_frames(frames.size());
  }
  if (tracks_.size() != p_.size() || w_s_.size() != p_.size())
    throw CheckpointError("checkpoint corrupt: per-stone arrays of different lengths");
  frames_ = std::move(frames);
}

}  // namespace riprap::coupling

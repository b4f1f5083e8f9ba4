#include "coupling/run_state.hpp"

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

bool release_for_join(RunState& s, const OneWayModel& m, std::size_t i, double t, double eps) {
  StoneTrack& tr = s.tracks[i];
  if (tr.status == StoneStatus::pending && tr.release_time <= t + eps) {
    tr.status = StoneStatus::moving;
    tr.submerged = m.water.present && s.particles.x[i].z() < m.water.depth;
  }
  return !(s.particles.active[i] != 0 || tr.status == StoneStatus::exited ||
           tr.status == StoneStatus::landed);
}

void place_in_air(RunState& s, const Vec3& gravity, std::size_t i, double t) {
  const StoneTrack& tr = s.tracks[i];
  const double dt = t - tr.release_time;
  const Vec3 v0 = s.join_v[i] - (s.join_time[i] - tr.release_time) * gravity;
  s.particles.x[i] = tr.release_point + dt * v0 + 0.5 * dt * dt * gravity;
  s.particles.v[i] = v0 + dt * gravity;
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

std::int64_t RunView::steps() const {
  if (contacts()) return state_->totals.particle_steps;
  std::int64_t n = 0;
  for (const auto& tr : state_->tracks) n += tr.steps;
  return n;
}

Progress RunView::progress() const {
  Progress pr;
  pr.time = state_->t;
  pr.expected_end = state_->expected_end;
  pr.total = state_->tracks.size();
  for (const auto& tr : state_->tracks) {
    pr.landed += tr.status == StoneStatus::landed;
    pr.exited += tr.status == StoneStatus::exited;
  }
  return pr;
}

// The model (current, drag law, domain) and the controls are immutable and rebuilt from the
// scene; everything the loop changes is here. Layout 2: + the flow source's state and the
// two-way coupler's (TwoWayCoupler::save_state, with the grid solver's fields). Layout 3: the
// tag follows the class's name (coupling::OneWaySimulation v2 is refused by name). Read back by
// Simulation::restore_state (simulation.cpp), field for field.
void RunView::save_state(ArchiveWriter& ar) const {
  const RunState& s = *state_;
  ar.begin("coupling::Simulation", 3);
  ar.put(static_cast<std::uint64_t>(s.frames.size()));
  dem::save(ar, s.particles);
  ar.put_structs("coupling::StoneTrack", kStoneTrackLayout, s.tracks);
  ar.put(s.terminal_speed);
  ar.put(s.t);
  ar.put(s.expected_end);
  ar.put(s.time_cap);
  ar.put(s.finished);
  ar.put(contacts());
  if (contacts()) {
    dem::save(ar, s.dem);
    ar.put(s.join_time);
    ar.put(s.join_x);
    ar.put(s.join_v);
    ar.put(s.rest_speed);
    save(ar, s.totals);
  }
  ar.begin("coupling::FlowSource", 1);  // the flow source's own state (perturbations)
  s.flow->save(ar);
  ar.put(s.two_way != nullptr);
  if (s.two_way) s.two_way->save_state(ar);  // solver fields, exchange, audit, totals, clock
}

}  // namespace riprap::coupling

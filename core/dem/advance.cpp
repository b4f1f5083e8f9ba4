#include <algorithm>
#include <cmath>
#include <string>

#include "dem/advance.hpp"

namespace riprap::dem::detail {

void non_finite_error(const Particles& p, std::size_t i, const char* what) {
  throw NumericalError("non_finite", "stone " + std::to_string(p.id[i]),
                       std::string("non-finite or invalid ") + what);
}

void substep_error(const Particles& p, std::size_t i, double n, double limit) {
  throw NumericalError("too_many_substeps", "stone " + std::to_string(p.id[i]),
                       std::to_string(n) + " substeps needed, dem::StepSpec::max_substeps is " +
                           std::to_string(limit));
}

double deviation_of(const DemModel& m, const DemState& st, const Particles& p, std::size_t i,
                    double dt) {
  const ParticleLoad& l = st.load[i];
  const Vec3 a = (l.force + st.force[i] + l.drag_coeff * (l.fluid_velocity - p.v[i])) /
                 (p.mass[i] + l.added_mass);
  return m.time.reach_safety * 0.5 * a.norm() * dt * dt + m.time.margin * m.skin;
}

int chunk_count(const DemModel& m, const DemState& st, const Particles& p, double dt_outer) {
  if (!m.time.free_flight || !(m.skin > 0.0)) return 1;
  double v_max = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.active[i] && !st.sleeping[i]) v_max = std::max(v_max, p.v[i].norm());
  const double c = std::ceil(v_max * dt_outer / m.skin * (1.0 - 1e-12));
  return static_cast<int>(std::clamp(c, 1.0, static_cast<double>(m.time.max_chunks)));
}

void apply_transitions(DemState& st, Particles& p, std::vector<std::uint32_t>& to_sleep,
                       AdvanceStats& s) {
  for (const std::uint32_t i : to_sleep) {
    st.sleeping[i] = 1;
    st.still_time[i] = 0.0;
    st.window_speed[i] = 0.0;
    p.v[i].setZero();
    p.omega[i].setZero();
    const ParticleLoad& l = st.load[i];
    st.sleep_load[i] = l.force + l.drag_coeff * l.fluid_velocity;  // the load at v = 0
    // st.force / st.torque keep the contact sums of this substep: they are the frozen stone's
    // contact load (output) and its first half-kick if it wakes.
  }
  if (!to_sleep.empty())
    std::erase_if(st.members, [&](std::uint32_t i) { return st.sleeping[i] != 0; });
  for (const std::uint32_t j : st.woken) {
    st.sleeping[j] = 0;
    st.wake_flag[j] = 0;
    st.still_time[j] = 0.0;
    st.window_speed[j] = 0.0;
    st.contact_mode[j] = 1;
    st.members.insert(std::lower_bound(st.members.begin(), st.members.end(), j), j);
  }
  s.sleeps += to_sleep.size();
  s.wakes += st.woken.size();
  // The owner of their mixed pairs changes: moved in place (the list is rebuilt anyway when a
  // crush left it dirty).
  if (!st.pairs_dirty) {
    st.pairs.reown(to_sleep, st.sleeping);
    st.pairs.reown(st.woken, st.sleeping);
  }
  to_sleep.clear();
  st.woken.clear();
}

void crush(DemState& st, Particles& p, double t, AdvanceStats& s) {
  for (const std::uint32_t i : st.to_crush) {
    if (std::isnan(st.landing_time[i])) {  // squeezed onto the deposit: it stays in it
      st.landing_time[i] = t;
      st.landing_position[i] = p.x[i];
      st.landing_velocity[i] = p.v[i];  // before it is frozen
    }
    st.crushed[i] = 1;
    st.sleeping[i] = 1;  // frozen: never integrated, never in free flight
    st.still_time[i] = 0.0;
    st.window_speed[i] = 0.0;
    st.contact_mode[i] = 0;
    p.v[i].setZero();
    p.omega[i].setZero();
    st.force[i].setZero();
    st.torque[i].setZero();
    ++s.crushed;
  }
  const auto gone = [&](std::uint32_t i) { return st.crushed[i] != 0; };
  std::erase_if(st.members, gone);
  std::erase_if(st.list_set, gone);
  st.to_crush.clear();
  st.pairs_dirty = true;  // out of the pair list: its partners lose the contact
}

void wake_on_load_change(const DemModel& m, DemState& st, const Particles& p, AdvanceStats& s) {
  std::vector<std::uint32_t> woken;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    if (!p.active[i] || !st.sleeping[i] || st.crushed[i]) continue;
    const ParticleLoad& l = st.load[i];
    const Vec3 now = l.force + l.drag_coeff * l.fluid_velocity;
    const double tol = m.sleep.load_fraction * l.force.norm();
    if ((now - st.sleep_load[i]).squaredNorm() > tol * tol) {
      st.sleeping[i] = 0;
      st.still_time[i] = 0.0;
      st.window_speed[i] = 0.0;
      woken.push_back(i);
      ++s.wakes;
    }
  }
  if (!st.pairs_dirty) st.pairs.reown(woken, st.sleeping);
}

}  // namespace riprap::dem::detail

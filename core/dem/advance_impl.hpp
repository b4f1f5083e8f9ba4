#pragma once
// Template bodies of dem/advance.hpp (included from there only).
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace riprap::dem::detail {

[[noreturn]] void non_finite_error(const Particles& p, std::size_t i, const char* what);
[[noreturn]] void substep_error(const Particles& p, std::size_t i, double n, double limit);

/// Velocity half-kick with the drag integrated exactly over the half step (exponential
/// integrator for m_e dv/dt = F + beta (u_f - v) with F, beta, u_f frozen; see dem/advance.hpp).
inline void half_kick(Particles& p, const DemState& st, std::size_t i, const Vec3& fc,
                      const Vec3& tc, const ParticleLoad& l, double hh) {
  if (l.drag_coeff == 0.0 && l.added_mass == 0.0) {
    p.v[i] += (hh * st.inv_mass[i]) * (fc + l.force);
  } else {
    const double me = p.mass[i] + l.added_mass, x = hh * l.drag_coeff / me;
    const double one_minus_phi = -std::expm1(-x);                    // 1 - exp(-x)
    const double g = x > 1e-12 ? one_minus_phi / x : 1.0 - 0.5 * x;  // (1 - exp(-x)) / x
    p.v[i] = (1.0 - one_minus_phi) * p.v[i] + one_minus_phi * l.fluid_velocity +
             (hh / me * g) * (fc + l.force);
  }
  p.omega[i] += (hh * st.inv_inertia[i]) * (tc + l.torque);
}

/// Drift of position and orientation (q' = 1/2 (0, w) q with the midpoint angular velocity of
/// velocity Verlet, renormalised).
inline void drift(Particles& p, std::size_t i, double h) {
  p.x[i] += h * p.v[i];
  const Vec3& w = p.omega[i];
  if (w.x() == 0.0 && w.y() == 0.0 && w.z() == 0.0) return;
  Quat& q = p.q[i];
  const Quat dq(0.0, w.x(), w.y(), w.z());
  q.coeffs() += (0.5 * h) * (dq * q).coeffs();
  // Renormalise with one Newton step for 1/sqrt(|q|^2) about 1: |q| stays 1 to O(|h w|^4)
  // per step, without a square root and division in the per-stone loop.
  q.coeffs() *= 1.5 - 0.5 * q.coeffs().squaredNorm();
}

/// Evaluates the load of stone i. A non-finite load shows up in the state after the next
/// half-kick and is caught there (check_finite, naming the stone); signs are checked here.
template <class Loads>
inline void eval_load(DemState& st, Particles& p, std::size_t i, double t, Loads& loads) {
  const ParticleLoad l = loads(i, p.x[i], p.v[i], t);
  if (!(l.drag_coeff >= 0.0) || !(l.added_mass >= 0.0))
    non_finite_error(p, i, "load (drag_coeff or added_mass negative or NaN)");
  st.load[i] = l;
}

inline void check_finite(const Particles& p, std::size_t i) {
  if (!std::isfinite(p.x[i].squaredNorm() + p.v[i].squaredNorm() + p.omega[i].squaredNorm()))
    non_finite_error(p, i, "state (position, velocity or angular velocity; check the load)");
}

/// Contact-mode substeps over st.members; false if a stone left its slack (roll back).
template <class Loads>
bool contact_phase(const DemModel& m, DemState& st, Particles& p, double t0, double dt_outer,
                   const std::vector<Vec3>& x0, Loads& loads, AdvanceStats& s) {
  if (st.members.empty()) return true;
  double v_max = 0.0;
  for (auto i : st.members) {
    const ParticleLoad& l = st.load[i];
    // External loads only: contacts redistribute the approach speed, they do not raise it.
    const Vec3 a =
        (l.force + l.drag_coeff * (l.fluid_velocity - p.v[i])) / (p.mass[i] + l.added_mass);
    v_max = std::max(v_max, p.v[i].norm() + a.norm() * dt_outer);
  }
  const double dtc = contact_step(m, st, p, 2.0 * v_max);
  const double nd = std::ceil(dt_outer / dtc * (1.0 - 1e-12));
  if (!(nd <= static_cast<double>(m.time.max_substeps)))
    substep_error(p, st.members.front(), nd, static_cast<double>(m.time.max_substeps));
  const auto n = static_cast<std::int64_t>(nd);
  const double h = dt_outer / nd, hh = 0.5 * h;
  // Keep the list of the previous call if it covers the same stones and is still valid.
  if (st.pairs.skin != m.skin || st.pairs.built_for != st.members ||
      st.pairs.needs_rebuild(p, st.members)) {
    st.pairs.skin = m.skin;
    st.pairs.rebuild(p, st.members, m.r_max, st.grid);
    ++s.rebuilds;
  }
  bool check_slack = false;
  for (auto i : st.members) check_slack |= std::isfinite(st.slack[i]);
  for (std::int64_t k = 0; k < n; ++k) {
    const double t = t0 + static_cast<double>(k + 1) * h;
    double moved2 = 0.0;  // largest squared displacement since the last list build
    for (auto i : st.members) {
      half_kick(p, st, i, st.force[i], st.torque[i], st.load[i], hh);
      drift(p, i, h);
      moved2 = std::max(moved2, (p.x[i] - st.pairs.x_build[i]).squaredNorm());
    }
    if (check_slack)
      for (auto i : st.members)
        if ((p.x[i] - x0[i]).squaredNorm() > st.slack[i] * st.slack[i]) return false;
    if (moved2 > 0.25 * m.skin * m.skin) {
      st.pairs.rebuild(p, st.members, m.r_max, st.grid);
      ++s.rebuilds;
    }
    contact_forces(m, st, p, h, t);
    s.max_contacts = std::max(s.max_contacts, st.contacts);
    for (auto i : st.members) {
      eval_load(st, p, i, t, loads);
      half_kick(p, st, i, st.force[i], st.torque[i], st.load[i], hh);
      check_finite(p, i);
    }
  }
  s.contact_substeps += n;
  s.particle_steps += n * static_cast<std::int64_t>(st.members.size());
  s.dt_min = std::min(s.dt_min, h);
  s.dt_max = std::max(s.dt_max, h);
  return true;
}

/// Free flight of stone i on its own sub-steps; false if it left its reach (roll back).
template <class Loads>
bool free_flight(const DemModel& m, DemState& st, Particles& p, std::size_t i, double t0,
                 double dt_outer, double reach, Loads& loads, AdvanceStats& s) {
  st.force[i].setZero();
  st.torque[i].setZero();
  st.touching[i] = 0;
  st.wall_history[i].fill(ContactHistory{});
  st.wall_touch[i] = 0;
  const ParticleLoad& l0 = st.load[i];
  double nd = 1.0;
  if (l0.drag_coeff > 0.0) {
    const double tau = (p.mass[i] + l0.added_mass) / l0.drag_coeff;
    nd = std::ceil(dt_outer / (m.time.drag_fraction * tau) * (1.0 - 1e-12));
  }
  if (!(nd <= static_cast<double>(m.time.max_substeps)))
    substep_error(p, i, nd, static_cast<double>(m.time.max_substeps));
  const auto n = static_cast<std::int64_t>(nd);
  const double h = dt_outer / nd, hh = 0.5 * h;
  const Vec3 x0 = p.x[i], zero = Vec3::Zero();
  for (std::int64_t k = 0; k < n; ++k) {
    half_kick(p, st, i, zero, zero, st.load[i], hh);
    drift(p, i, h);
    if ((p.x[i] - x0).squaredNorm() > reach * reach) return false;
    eval_load(st, p, i, t0 + static_cast<double>(k + 1) * h, loads);
    half_kick(p, st, i, zero, zero, st.load[i], hh);
    check_finite(p, i);
  }
  s.free_substeps += n;
  s.particle_steps += n;
  s.dt_min = std::min(s.dt_min, h);
  s.dt_max = std::max(s.dt_max, h);
  return true;
}

/// Kinematic state saved for a roll-back.
struct Snapshot {
  std::vector<Vec3> x, v, omega;
  std::vector<Quat> q;
  DemState st;
};

double reach_of(const DemModel& m, const DemState& st, const Particles& p, std::size_t i,
                double dt);

}  // namespace riprap::dem::detail

namespace riprap::dem {

template <LoadFunction Loads>
AdvanceStats advance(const DemModel& m, DemState& st, Particles& p, double dt_outer,
                     Loads&& loads) {
  if (!(dt_outer > 0.0) || !std::isfinite(dt_outer))
    throw NumericalError("outer_step", "dem::advance", "dt_outer must be > 0 and finite");
  st.resize(p);
  const std::size_t n = p.size();
  const double t0 = st.t;
  AdvanceStats s;
  s.dt_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i)
    if (p.active[i]) detail::eval_load(st, p, i, t0, loads);
  bool all_contact = !m.time.free_flight;
  detail::Snapshot snap;
  if (!all_contact) snap = {p.x, p.v, p.omega, p.q, st};
  std::vector<double> reach(n, 0.0);
  for (int attempt = 0;; ++attempt) {
    if (!all_contact)
      for (std::size_t i = 0; i < n; ++i)
        if (p.active[i]) reach[i] = detail::reach_of(m, st, p, i, dt_outer);
    detail::classify(m, st, p, reach, all_contact);
    bool ok = detail::contact_phase(m, st, p, t0, dt_outer, all_contact ? p.x : snap.x, loads, s);
    for (std::size_t i = 0; ok && i < n; ++i)
      if (p.active[i] && !st.contact_mode[i])
        ok = detail::free_flight(m, st, p, i, t0, dt_outer, reach[i], loads, s);
    if (ok || all_contact) break;
    p.x = snap.x, p.v = snap.v, p.omega = snap.omega, p.q = snap.q, st = snap.st;
    all_contact = true;
    ++s.fallbacks;
  }
  s.contact_mode = st.members.size();
  for (std::size_t i = 0; i < n; ++i) s.free_mode += p.active[i] && !st.contact_mode[i];
  if (st.members.empty()) st.contacts = 0;
  s.contacts = st.contacts;
  if (!std::isfinite(s.dt_min)) s.dt_min = s.dt_max = dt_outer;
  st.t = t0 + dt_outer;
  return s;
}

}  // namespace riprap::dem

#pragma once
// Template bodies of dem/advance.hpp (included from there only).
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

namespace riprap::dem::detail {

[[noreturn]] void non_finite_error(const Particles& p, std::size_t i, const char* what);
[[noreturn]] void substep_error(const Particles& p, std::size_t i, double n, double limit);

/// Sleeping (dem/advance.hpp): puts `to_sleep` to sleep and wakes st.woken; the owner of their
/// mixed pairs changes, moved in place (PairList::reown). Clears both lists.
void apply_transitions(DemState& st, Particles& p, std::vector<std::uint32_t>& to_sleep,
                       AdvanceStats& s);
/// Crushes the stones in st.to_crush (docs/dem.md, "Crushed stones"): frozen where they are,
/// landed there if they had not landed, out of st.members and, at the next list build, of the
/// pair list. Clears st.to_crush.
void crush(DemState& st, Particles& p, double t, AdvanceStats& s);
/// Wakes sleepers whose load at zero velocity changed by more than load_fraction x |F_explicit|.
void wake_on_load_change(const DemModel& m, DemState& st, const Particles& p, AdvanceStats& s);

/// Rest criterion of stone i after a substep of length h: touching something, centre and rim
/// slower than its rest speed v_r, net force below force_fraction x |F_explicit|. Returns true
/// once it has held for T_w = 2 (m + m_a) v_w / (force_fraction |F_explicit|), v_w the largest
/// centre or rim speed over the window (at least SleepSpec::min_window x v_r). A stone whose
/// speed stays within v_w over T_w has changed its velocity by at most 2 v_w, so its mean
/// acceleration is at most force_fraction |F_explicit| / (m + m_a): a stone that is in fact
/// accelerating by more fails the speed test (or raises v_w and with it T_w) before it could
/// fall asleep. At v_w = v_r this is the window of session 2 (twice the time in which the
/// tolerated net force takes a stone from rest past v_r).
inline bool rests(const DemModel& m, DemState& st, const Particles& p, std::uint32_t i, double h) {
  const ParticleLoad& l = st.load[i];
  const double vr = m.sleep.rest_speed[i];
  const double f = m.sleep.force_fraction * l.force.norm();
  const Vec3 net = st.force[i] + l.force + l.drag_coeff * (l.fluid_velocity - p.v[i]);
  const double r = p.radius[i];
  const double v2 = std::max(p.v[i].squaredNorm(), r * r * p.omega[i].squaredNorm());
  if (!st.touching[i] || v2 >= vr * vr || net.squaredNorm() >= f * f) {
    st.still_time[i] = 0.0;
    st.window_speed[i] = 0.0;
    return false;
  }
  st.still_time[i] += h;
  // The window scales with the largest speed seen in it (at least min_window x v_r).
  st.window_speed[i] = std::max(st.window_speed[i], std::sqrt(v2));
  const double vw = std::max(st.window_speed[i], m.sleep.min_window * vr);
  return st.still_time[i] * f >= 2.0 * (p.mass[i] + l.added_mass) * vw;
}

/// Velocity half-kick with the drag integrated exactly over the half step (exponential
/// integrator for m_e dv/dt = F + beta (u_f - v) with F, beta, u_f frozen; see dem/advance.hpp):
///   v <- decay v + relax u_f + gain (F_contact + F_ext). The coefficients depend on the load and
/// the half step only, so they are computed once per load evaluation (kick_coeff).
inline KickCoeff kick_coeff(const Particles& p, const DemState& st, std::size_t i,
                            const ParticleLoad& l, double hh) {
  if (l.drag_coeff == 0.0 && l.added_mass == 0.0) return {false, 1.0, 0.0, hh * st.inv_mass[i]};
  const double me = p.mass[i] + l.added_mass, x = hh * l.drag_coeff / me;
  const double one_minus_phi = -std::expm1(-x);                    // 1 - exp(-x)
  const double g = x > 1e-12 ? one_minus_phi / x : 1.0 - 0.5 * x;  // (1 - exp(-x)) / x
  return {true, 1.0 - one_minus_phi, one_minus_phi, hh / me * g};
}

inline void half_kick(Particles& p, DemState& st, std::size_t i, const Vec3& fc, const Vec3& tc,
                      const ParticleLoad& l, const KickCoeff& k, double hh) {
  const Vec3 v0 = p.v[i];
  if (!k.drag) {
    p.v[i] += k.gain * (fc + l.force);
  } else {
    p.v[i] = k.decay * p.v[i] + k.relax * l.fluid_velocity + k.gain * (fc + l.force);
  }
  if (!st.load_impulse.empty()) {  // two-way coupling: what the load gave (DemState)
    st.load_impulse[i] += p.mass[i] * (p.v[i] - v0) - hh * fc;
    st.load_time[i] += hh;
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

/// Contact mode with StepSpec::load_tolerance = eps > 0: the load of stone i is evaluated anew
/// only when its velocity has changed by more than eps x its slip |u_f - v| at the last
/// evaluation (the drag coefficient follows the slip), its centre has moved more than eps x its
/// radius (the current profile varies with height), or drag_fraction x (m + m_a) / beta has
/// passed (the free-flight cadence). Frozen between, like the free-flight loads (and like the
/// coupling interval of CFD-DEM codes, which hold the fluid force for tens of DEM steps).
inline void mark_load(const DemModel& m, DemState& st, const Particles& p, std::size_t i,
                      double t) {
  LoadRef& r = st.load_ref[i];
  const ParticleLoad& l = st.load[i];
  const double eps = m.time.load_tolerance;
  r.x = p.x[i];
  r.v = p.v[i];
  r.dv2 = eps * eps * (l.fluid_velocity - p.v[i]).squaredNorm();
  r.dx2 = eps * eps * p.radius[i] * p.radius[i];
  r.t_next = l.drag_coeff > 0.0
                 ? t + m.time.drag_fraction * (p.mass[i] + l.added_mass) / l.drag_coeff
                 : std::numeric_limits<double>::infinity();
}

inline bool load_stale(const DemState& st, const Particles& p, std::size_t i, double t) {
  const LoadRef& r = st.load_ref[i];
  return (p.v[i] - r.v).squaredNorm() > r.dv2 || (p.x[i] - r.x).squaredNorm() > r.dx2 ||
         t >= r.t_next;
}

inline void check_finite(const Particles& p, std::size_t i) {
  if (!std::isfinite(p.x[i].squaredNorm() + p.v[i].squaredNorm() + p.omega[i].squaredNorm()))
    non_finite_error(p, i, "state (position, velocity or angular velocity; check the load)");
}

/// Rebuilds the pair list over st.list_set; a sleeper whose touching pair left the list (its
/// partner was deactivated) is woken after the next substep (dem/advance.hpp, "Sleeping").
inline void rebuild_pairs(const DemModel& m, DemState& st, const Particles& p,
                          std::span<const std::uint8_t> asleep) {
  std::vector<std::uint32_t> lost;
  st.pairs.rebuild(p, st.list_set, m.r_max, st.grid, asleep, asleep.empty() ? nullptr : &lost);
  st.pairs_dirty = false;
  for (const std::uint32_t j : lost)
    if (st.sleeping[j] && !st.wake_flag[j] && !st.crushed[j]) {
      st.wake_flag[j] = 1;
      st.woken.push_back(j);
    }
}

/// Contact-mode substeps over st.members; false if a stone strayed from its straight line
/// x0 + v0 (t - t0) by more than its slack (roll back).
template <class Loads>
bool contact_phase(const DemModel& m, DemState& st, Particles& p, double t0, double dt_outer,
                   const std::vector<Vec3>& x0, const std::vector<Vec3>& v0, Loads& loads,
                   AdvanceStats& s) {
  if (st.members.empty()) return true;
  // Bound on the closing speed of any contact within the chunk: |v_i - v_j| <= |v_i| + |v_j|
  // <= v1 + v2, the two largest speeds of the members (a sleeper is at rest; the bed and walls
  // are at rest), each grown by its external acceleration over the chunk. Before: 2 v1, which
  // overstates the usual case of one fast stone arriving at a deposit at rest by up to 2x (the
  // Hertz step goes as v^-1/5: 15 % more substeps).
  double v1 = 0.0, v2 = 0.0;
  for (auto i : st.members) {
    const ParticleLoad& l = st.load[i];
    // External loads only: contacts redistribute the approach speed, they do not raise it.
    const Vec3 a =
        (l.force + l.drag_coeff * (l.fluid_velocity - p.v[i])) / (p.mass[i] + l.added_mass);
    const double v = p.v[i].norm() + a.norm() * dt_outer;
    if (v > v1) {
      v2 = v1;
      v1 = v;
    } else if (v > v2) {
      v2 = v;
    }
  }
  const double dtc = contact_step(m, st, p, v1 + v2);
  const double nd = std::ceil(dt_outer / dtc * (1.0 - 1e-12));
  if (!(nd <= static_cast<double>(m.time.max_substeps)))
    substep_error(p, st.members.front(), nd, static_cast<double>(m.time.max_substeps));
  const auto n = static_cast<std::int64_t>(nd);
  const double h = dt_outer / nd, hh = 0.5 * h;
  const bool sleep = m.sleep.enabled;
  const std::span<const std::uint8_t> asleep =
      sleep ? std::span<const std::uint8_t>(st.sleeping) : std::span<const std::uint8_t>();
  // Keep the list of the previous call if it covers the same stones and is still valid.
  if (st.pairs.skin != m.skin || st.pairs.built_for != st.list_set || st.pairs_dirty ||
      st.pairs.needs_rebuild(p, st.members)) {
    st.pairs.skin = m.skin;
    rebuild_pairs(m, st, p, asleep);
    ++s.rebuilds;
  }
  bool check_slack = false;
  for (auto i : st.list_set) check_slack |= std::isfinite(st.slack[i]);
  const bool lazy = m.time.load_tolerance > 0.0;
  const auto refresh = [&](std::uint32_t i, double t) {
    st.kick[i] = kick_coeff(p, st, i, st.load[i], hh);
    if (lazy) mark_load(m, st, p, i, t);
  };
  for (auto i : st.members) refresh(i, t0);
  std::vector<std::uint32_t> to_sleep;
  std::int64_t done = 0, member_steps = 0, evaluations = 0;
  for (std::int64_t k = 0; k < n && !st.members.empty(); ++k, ++done) {
    const double t = t0 + static_cast<double>(k + 1) * h;
    double moved2 = 0.0;  // largest squared displacement since the last list build
    for (auto i : st.members) {
      half_kick(p, st, i, st.force[i], st.torque[i], st.load[i], st.kick[i], hh);
      drift(p, i, h);
      moved2 = std::max(moved2, (p.x[i] - st.pairs.x_build[i]).squaredNorm());
    }
    if (check_slack) {
      const double tk = static_cast<double>(k + 1) * h;
      for (auto i : st.members)
        if ((p.x[i] - x0[i] - tk * v0[i]).squaredNorm() > st.slack[i] * st.slack[i]) return false;
    }
    if (moved2 > 0.25 * m.skin * m.skin || st.pairs_dirty) {
      rebuild_pairs(m, st, p, asleep);
      ++s.rebuilds;
    }
    contact_forces(m, st, p, h, t);
    if (!st.to_crush.empty()) crush(st, p, t, s);
    s.max_contacts = std::max(s.max_contacts, st.contacts);
    member_steps += static_cast<std::int64_t>(st.members.size());
    for (auto i : st.members) {
      if (!lazy || load_stale(st, p, i, t)) {
        eval_load(st, p, i, t, loads);
        refresh(i, t);
        ++evaluations;
      }
      half_kick(p, st, i, st.force[i], st.torque[i], st.load[i], st.kick[i], hh);
      check_finite(p, i);
      if (sleep && rests(m, st, p, i, h)) to_sleep.push_back(i);
    }
    if (!to_sleep.empty() || !st.woken.empty()) {
      for (auto j : st.woken) refresh(j, t);  // from rest, with the load of the chunk start
      apply_transitions(st, p, to_sleep, s);
    }
  }
  s.contact_substeps += done;
  s.load_evaluations += evaluations;
  s.particle_steps += member_steps;
  s.dt_min = std::min(s.dt_min, h);
  s.dt_max = std::max(s.dt_max, h);
  return true;
}

/// Free flight of stone i on its own sub-steps; false if it strayed from its straight line
/// x0 + v0 (t - t0) by more than its predicted deviation `dev` (roll back).
/// With `reach`, the largest distance of the centre from its start over the sub-step ends is
/// stored there (the path is straight between them, so that is the largest over the whole step).
template <class Loads>
bool free_flight(const DemModel& m, DemState& st, Particles& p, std::size_t i, double t0,
                 double dt_outer, double dev, Loads& loads, AdvanceStats& s,
                 double* reach = nullptr) {
  st.force[i].setZero();
  st.torque[i].setZero();
  st.touching[i] = 0;
  st.support_height[i] = std::numeric_limits<double>::quiet_NaN();
  st.wall_history[i].fill(ContactHistory{});
  st.wall_touch[i] = 0;
  st.still_time[i] = 0.0;
  st.window_speed[i] = 0.0;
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
  const Vec3 x0 = p.x[i], v0 = p.v[i], zero = Vec3::Zero();
  KickCoeff kc = kick_coeff(p, st, i, st.load[i], hh);
  double reach2 = 0.0;
  for (std::int64_t k = 0; k < n; ++k) {
    half_kick(p, st, i, zero, zero, st.load[i], kc, hh);
    drift(p, i, h);
    if (reach) reach2 = std::max(reach2, (p.x[i] - x0).squaredNorm());
    if ((p.x[i] - x0 - (static_cast<double>(k + 1) * h) * v0).squaredNorm() > dev * dev)
      return false;
    eval_load(st, p, i, t0 + static_cast<double>(k + 1) * h, loads);
    kc = kick_coeff(p, st, i, st.load[i], hh);
    half_kick(p, st, i, zero, zero, st.load[i], kc, hh);
    check_finite(p, i);
  }
  s.free_substeps += n;
  s.particle_steps += n;
  s.dt_min = std::min(s.dt_min, h);
  s.dt_max = std::max(s.dt_max, h);
  if (reach) *reach = std::sqrt(reach2);
  return true;
}

/// Kinematic state saved for a roll-back.
struct Snapshot {
  std::vector<Vec3> x, v, omega;
  std::vector<Quat> q;
  DemState st;
};

/// Predicted bound on how far stone i strays from its straight line x + v t within dt:
/// reach_safety x |a| dt^2 / 2 (a from its load and last contact force) + margin x skin.
double deviation_of(const DemModel& m, const DemState& st, const Particles& p, std::size_t i,
                    double dt);
/// Number of classification chunks an outer step is cut into: the fastest awake stone moves
/// at most one skin per chunk, so the free-flight split (classify) stays tight.
int chunk_count(const DemModel& m, const DemState& st, const Particles& p, double dt_outer);

/// One chunk of advance(): loads, classification, contact phase, free flight, roll-back.
template <class Loads>
void advance_chunk(const DemModel& m, DemState& st, Particles& p, double dt, Loads& loads,
                   AdvanceStats& s) {
  const std::size_t n = p.size();
  const double t0 = st.t;
  for (std::size_t i = 0; i < n; ++i)
    if (p.active[i]) eval_load(st, p, i, t0, loads);
  if (m.sleep.enabled) wake_on_load_change(m, st, p, s);
  const std::size_t sleeps0 = s.sleeps, wakes0 = s.wakes, crushed0 = s.crushed;
  bool all_contact = !m.time.free_flight;
  // The roll-back copy is needed in about one chunk in a thousand; its buffers are kept between
  // calls (copy-assignment reuses their capacity), so a chunk costs a copy, not fresh
  // allocations and page faults of a full DemState (barge-300t: 7 % of the run time).
  thread_local Snapshot snap;
  if (!all_contact) {
    snap.x = p.x;
    snap.v = p.v;
    snap.omega = p.omega;
    snap.q = p.q;
    snap.st = st;
  }
  std::vector<double> dev(n, 0.0);
  for (;;) {
    if (!all_contact)
      for (std::size_t i = 0; i < n; ++i)
        if (p.active[i] && !st.sleeping[i]) dev[i] = deviation_of(m, st, p, i, dt);
    classify(m, st, p, dev, dt, all_contact);
    s.contact_mode = std::max(s.contact_mode, st.members.size());
    bool ok = contact_phase(m, st, p, t0, dt, all_contact ? p.x : snap.x,
                            all_contact ? p.v : snap.v, loads, s);
    for (std::size_t i = 0; ok && i < n; ++i)
      if (p.active[i] && !st.contact_mode[i] && !st.sleeping[i])
        ok = free_flight(m, st, p, i, t0, dt, dev[i], loads, s);
    if (ok || all_contact) break;
    p.x = snap.x, p.v = snap.v, p.omega = snap.omega, p.q = snap.q, st = snap.st;
    all_contact = true;
    ++s.fallbacks;
    s.sleeps = sleeps0;  // the redo counts its own transitions
    s.wakes = wakes0;
    s.crushed = crushed0;
  }
  if (st.members.empty()) st.contacts = 0;
  st.t = t0 + dt;
}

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
  int chunks = detail::chunk_count(m, st, p, dt_outer);
  // A fixed contact step: chunks hold whole numbers of one uniform substep dt_outer / N, so
  // velocity Verlet keeps a constant step across chunks (a varying step is not symplectic).
  std::int64_t grid = 0;
  if (m.time.dem_step > 0.0) {
    grid = static_cast<std::int64_t>(std::ceil(dt_outer / m.time.dem_step * (1.0 - 1e-12)));
    chunks = static_cast<int>(std::min<std::int64_t>(chunks, grid));
  }
  s.chunks = chunks;
  const double h_grid = grid > 0 ? dt_outer / static_cast<double>(grid) : 0.0;
  for (int c = 0; c < chunks; ++c) {
    double dt = 0.0, t1 = 0.0;
    if (grid > 0) {
      const std::int64_t k0 = grid * c / chunks, k1 = grid * (c + 1) / chunks;
      dt = static_cast<double>(k1 - k0) * h_grid;
      t1 = c + 1 == chunks ? t0 + dt_outer : t0 + static_cast<double>(k1) * h_grid;
    } else {
      t1 = c + 1 == chunks ? t0 + dt_outer : t0 + dt_outer * static_cast<double>(c + 1) / chunks;
      dt = t1 - st.t;
    }
    detail::advance_chunk(m, st, p, dt, loads, s);
    st.t = t1;
  }
  for (std::size_t i = 0; i < n; ++i) {
    s.free_mode += p.active[i] && !st.contact_mode[i] && !st.sleeping[i];
    s.sleeping += p.active[i] && st.sleeping[i] && !st.crushed[i];
  }
  s.contacts = st.contacts;
  if (!std::isfinite(s.dt_min)) s.dt_min = s.dt_max = dt_outer;
  return s;
}

template <LoadFunction Loads>
double fly_alone(const DemModel& m, DemState& st, Particles& p, std::size_t i, double t, double dt,
                 Loads&& loads, AdvanceStats& s) {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw NumericalError("outer_step", "dem::fly_alone", "dt must be > 0 and finite");
  st.resize(p);
  detail::eval_load(st, p, i, t, loads);
  double reach = 0.0;
  detail::free_flight(m, st, p, i, t, dt, std::numeric_limits<double>::infinity(), loads, s,
                      &reach);
  return reach;
}

}  // namespace riprap::dem

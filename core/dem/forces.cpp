#include "dem/forces.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "common/error.hpp"

namespace riprap::dem::detail {

namespace {

[[noreturn]] void overlap_error(const Particles& p, std::uint32_t i, std::int64_t other,
                                double overlap, double limit) {
  throw NumericalError("overlap", "stone " + std::to_string(p.id[i]),
                       "overlap " + std::to_string(overlap) + " m with " +
                           (other >= 0 ? "stone " + std::to_string(other) : std::string("a wall")) +
                           " exceeds " + std::to_string(limit) + " m (time step too large?)");
}

/// Stamps the landing of stone a at its first contact with the bed or with a landed stone: the
/// contact began within the last step dt, so go back along the approach speed vn (> 0 closing)
/// to zero overlap (linear in the step, so the stamp does not depend on where the substeps
/// fall), at most dt; its velocity then is the one it approached with (p.v, before this
/// contact's force acts). The stone counts as landed for others from the next contact pass on
/// (so a landing never chains through a touching cluster within one pass, whatever the pair
/// order).
inline void stamp_landing(DemState& st, const Particles& p, std::uint32_t a, double overlap,
                          double vn, double dt, double t) {
  const double back = vn > 0.0 ? std::min(overlap / vn, dt) : 0.0;
  st.landing_time[a] = t - back;
  st.landing_position[a] = p.x[a] - back * p.v[a];
  st.landing_velocity[a] = p.v[a];
  st.landed_now[a] = 1;
  st.new_landings.push_back(a);
}

/// Landed before this contact pass (see stamp_landing).
inline bool landed(const DemState& st, std::uint32_t i) {
  return !std::isnan(st.landing_time[i]) && !st.landed_now[i];
}

/// Pair contacts of the Verlet list, templated on the law so the kernel inlines (STYLE 2.6).
/// Sleep: partners may be asleep (v = w = 0): they act as fixed obstacles (no reaction is
/// applied to them) and are woken when the stone touching them moves faster at its contact
/// rim than their rest speed, or when the force of the contact differs from the one the
/// sleeper was held by (ContactHistory::force) by more than force_fraction x its explicit load
/// (a support slides away or is lost, or a stone comes to lie on it).
template <bool Sleep, class Law, class Roll>
std::size_t pair_loop(const Law& law, const Roll& roll, const Particles& p, DemState& st, double dt,
                      double t, double overlap_limit, const double* rest_speed,
                      double force_fraction) {
  PairList& pl = st.pairs;
  std::size_t touching = 0;
  for (const std::uint32_t i : st.members) {
    const std::uint32_t kb = pl.offset[i], ke = pl.row_end(i);
    if (kb == ke) continue;
    const Vec3 xi = p.x[i], vi = p.v[i], wi = p.omega[i];
    const double ri = p.radius[i], mi = p.mass[i];
    const double ei = mi + st.load[i].added_mass;  // inertia against contact forces (advance.hpp)
    Vec3 fi = Vec3::Zero(), ti = Vec3::Zero();
    double abs_i = 0.0;
    bool any = false;
    [[maybe_unused]] double rim_speed = 0.0;
    if constexpr (Sleep) rim_speed = vi.norm() + ri * wi.norm();
    for (std::uint32_t k = kb; k < ke; ++k) {
      const std::uint32_t j = pl.partner[k];
      const Vec3 d = xi - p.x[j];
      const double rj = p.radius[j], rs = ri + rj, d2 = d.squaredNorm();
      ContactHistory& h = pl.history[k];
      [[maybe_unused]] const auto wake = [&](const Vec3& f) {
        if (!st.sleeping[j] || st.wake_flag[j]) return;
        const double tol = force_fraction * st.load[j].force.norm();
        if ((f - h.force).squaredNorm() > tol * tol) {
          st.wake_flag[j] = 1;
          st.woken.push_back(j);
        }
      };
      if (d2 >= rs * rs) {
        if constexpr (Sleep) wake(Vec3::Zero());  // contact lost
        h = ContactHistory{};
        continue;
      }
      const double dist = std::sqrt(d2), overlap = rs - dist;
      if (overlap > overlap_limit * std::min(ri, rj) || !(dist > 0.0))
        overlap_error(p, i, p.id[j], overlap, overlap_limit * std::min(ri, rj));
      const double mj = p.mass[j], ej = mj + st.load[j].added_mass;
      const ContactGeom g{
          d / dist,           overlap,     ri * rj / rs, ei * ej / (ei + ej), ri - 0.5 * overlap,
          rj - 0.5 * overlap, vi - p.v[j], wi,           p.omega[j],          mi * ri * ri,
          mj * rj * rj};
      const ContactForce c = contact(law, roll, g, h, dt);
      // Landing on the deposit: first contact with a stone that has landed.
      if (std::isnan(st.landing_time[i]) != std::isnan(st.landing_time[j])) {
        const double vn = -g.v_rel.dot(g.n);  // closing speed
        if (std::isnan(st.landing_time[i]) && landed(st, j))
          stamp_landing(st, p, i, overlap, vn, dt, t);
        else if (std::isnan(st.landing_time[j]) && landed(st, i))
          stamp_landing(st, p, j, overlap, vn, dt, t);
      }
      // Deposit height reference: a landed stone resting on a landed stone below it.
      if (!std::isnan(st.landing_time[i]) && !std::isnan(st.landing_time[j])) {
        if (g.n.z() > 0.0)
          st.support_height[i] = std::fmax(st.support_height[i], g.arm_i * g.n.z());
        else if (g.n.z() < 0.0 && !st.sleeping[j])  // a sleeper's stays frozen
          st.support_height[j] = std::fmax(st.support_height[j], -g.arm_j * g.n.z());
      }
      fi += c.force;
      ti += c.torque_i;
      const double fa = c.force.norm();
      abs_i += fa;
      any = true;
      ++touching;
      if constexpr (Sleep) {
        if (st.sleeping[j]) {
          if (rim_speed > rest_speed[j] && !st.wake_flag[j]) {
            st.wake_flag[j] = 1;
            st.woken.push_back(j);
          }
          wake(c.force);  // the force it is held by changed
          continue;       // h.force keeps the reference of the sleeper
        }
        h.force = c.force;
      }
      st.force[j] -= c.force;
      st.torque[j] += c.torque_j;
      st.load_abs[j] += fa;
      st.touching[j] = 1;
    }
    if (any) st.touching[i] = 1;
    st.load_abs[i] += abs_i;
    st.force[i] += fi;
    st.torque[i] += ti;
  }
  return touching;
}

/// One plane contact of stone i: signed distance `dist` of the centre from the plane along
/// the unit normal n (into the domain). Slot bit `bit` of st.wall_touch marks live history.
template <class Law, class Roll>
[[gnu::always_inline]] inline bool wall_contact(const Law& law, const Roll& roll,
                                                const Particles& p, DemState& st, std::uint32_t i,
                                                const Vec3& n, double dist, int slot, double dt,
                                                double overlap_limit) {
  const double r = p.radius[i], overlap = r - dist;
  const auto bit = static_cast<std::uint8_t>(1u << slot);
  if (overlap <= 0.0) {
    if (st.wall_touch[i] & bit) {
      st.wall_history[i][slot] = ContactHistory{};
      st.wall_touch[i] = static_cast<std::uint8_t>(st.wall_touch[i] & ~bit);
    }
    return false;
  }
  if (overlap > overlap_limit * r) overlap_error(p, i, -1, overlap, overlap_limit * r);
  const double m = p.mass[i], me = m + st.load[i].added_mass;
  const ContactGeom g{n,          overlap,      r,         me, r - 0.5 * overlap, 0.0, p.v[i],
                      p.omega[i], Vec3::Zero(), m * r * r, 0.0};
  const ContactForce c = contact<true>(law, roll, g, st.wall_history[i][slot], dt);
  st.wall_touch[i] |= bit;
  st.force[i] += c.force;
  st.torque[i] += c.torque_i;
  st.load_abs[i] += c.force.norm();
  st.touching[i] = 1;
  return true;
}

/// Zeroes the contact sums of every member and adds the bed and side-wall contacts (one pass).
template <class BedLaw, class BedRoll, class WallLaw, class WallRoll>
std::size_t wall_loop(const BedLaw& bl, const BedRoll& br, const WallLaw& wl, const WallRoll& wr,
                      const DemModel& m, const Particles& p, DemState& st, double dt, double t) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double lo[2] = {m.walls.x_min.value_or(-inf), m.walls.y_min.value_or(-inf)};
  const double hi[2] = {m.walls.x_max.value_or(inf), m.walls.y_max.value_or(inf)};
  const bool bed = m.bed.has_value() || m.bed_surface;
  const bool sides = m.walls.x_min || m.walls.x_max || m.walls.y_min || m.walls.y_max;
  const BedPlane plane = m.bed ? *m.bed : BedPlane{};
  const double lim = m.overlap_limit;
  std::size_t n = 0;
  for (const std::uint32_t i : st.members) {
    st.force[i].setZero();
    st.torque[i].setZero();
    st.load_abs[i] = 0.0;
    st.touching[i] = 0;
    st.support_height[i] = std::numeric_limits<double>::quiet_NaN();
    const Vec3& x = p.x[i];
    // A heightmap bed: contact with its tangent plane at the closest point (bed_surface.hpp).
    const BedSurface::Nearest b =
        m.bed_surface ? m.bed_surface->nearest(x)
                      : BedSurface::Nearest{(x - plane.point).dot(plane.normal), plane.normal};
    if (bed && wall_contact(bl, br, p, st, i, b.normal, b.distance, kBed, dt, lim)) {
      ++n;
      if (std::isnan(st.landing_time[i]))
        stamp_landing(st, p, i, p.radius[i] - b.distance, -p.v[i].dot(b.normal), dt, t);
      // On the bed: the centre's height above it (vertical, as the current's profile).
      st.support_height[i] = b.normal.z() > 0.1 ? b.distance / b.normal.z() : b.distance;
    }
    for (int a = 0; sides && a < 2; ++a) {
      n += wall_contact(wl, wr, p, st, i, Vec3::Unit(a), x[a] - lo[a], kXMin + 2 * a, dt, lim);
      n += wall_contact(wl, wr, p, st, i, -Vec3::Unit(a), hi[a] - x[a], kXMax + 2 * a, dt, lim);
    }
  }
  return n;
}

}  // namespace

void contact_forces(const DemModel& m, DemState& st, const Particles& p, double dt, double t) {
  std::size_t n =
      std::visit([&](const auto& bl, const auto& br, const auto& wl,
                     const auto& wr) { return wall_loop(bl, br, wl, wr, m, p, st, dt, t); },
                 m.stone_bed.law, m.stone_bed.rolling, m.stone_wall.law, m.stone_wall.rolling);
  n += std::visit(
      [&](const auto& law, const auto& roll) {
        return m.sleep.enabled
                   ? pair_loop<true>(law, roll, p, st, dt, t, m.overlap_limit,
                                     m.sleep.rest_speed.data(), m.sleep.force_fraction)
                   : pair_loop<false>(law, roll, p, st, dt, t, m.overlap_limit, nullptr, 0.0);
      },
      m.stone_stone.law, m.stone_stone.rolling);
  st.contacts = n;
  for (const std::uint32_t i : st.new_landings) st.landed_now[i] = 0;
  st.new_landings.clear();
  // Crushing (docs/dem.md, "Crushed stones"): the squeeze on a stone is the self-equilibrated
  // part of its contact forces, P = (sum |f_k| - |sum f_k|) / 2 (two opposite forces F1, F2:
  // min(F1, F2); a single contact, or forces that add up to a net push: 0).
  if (m.crush_coeff > 0.0)
    for (const std::uint32_t i : st.members) {
      const double squeeze = 0.5 * (st.load_abs[i] - st.force[i].norm());
      if (squeeze > m.crush_coeff * p.radius[i] * p.radius[i]) st.to_crush.push_back(i);
    }
}

double contact_step(const DemModel& m, const DemState& st, const Particles& p, double v_max) {
  if (m.time.dem_step > 0.0) return m.time.dem_step;
  double dt = std::numeric_limits<double>::infinity();
  std::uint32_t worst = 0;
  const auto& hm = std::get<HertzMindlin>(m.stone_stone.law);
  double r_seen = std::numeric_limits<double>::infinity();
  for (const std::uint32_t i : st.list_set) {  // sleepers too: one may wake during the step
    const double r = p.radius[i];
    if (r >= r_seen) continue;  // the smallest stone sets both estimates
    r_seen = r;
    const double rho = p.mass[i] / (4.0 / 3.0 * kPi * r * r * r);
    const CriticalDt c = critical_dt(hm, m.stone, r, rho, v_max);
    const double d =
        std::min(m.time.rayleigh_fraction * c.rayleigh, m.time.hertz_fraction * c.hertz);
    if (d < dt) {
      dt = d;
      worst = i;
    }
  }
  if (!(dt >= m.time.min_step))
    throw NumericalError("step_too_small", "stone " + std::to_string(p.id[worst]),
                         "contact step " + std::to_string(dt) +
                             " s below dem::StepSpec::min_step " + std::to_string(m.time.min_step) +
                             " s (v_max " + std::to_string(v_max) + " m/s)");
  return dt;
}

}  // namespace riprap::dem::detail

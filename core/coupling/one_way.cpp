#include "coupling/one_way.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/error.hpp"
#include "coupling/events.hpp"
#include "coupling/flow_source.hpp"

namespace riprap::coupling {
namespace {

struct StepEnd {
  Vec3 x, v;
};

// One stone of the point-particle integrator: the run's flow source and the one load equation
// (fluid_load.hpp). Below the surface (track.submerged, an event located on the path) the
// stone takes the water's load wherever an RK4 stage lands; in air its weight only.
struct PointStone {
  const LoadParams& q;
  const FlowSource& flow;
  std::size_t index;
  StoneBody b;

  dem::ParticleLoad load(const Vec3& x, const Vec3& v, double t) const {
    FlowSample f = flow.sample(index, x, t);
    f.water = true;
    return fluid_load(q, b.diameter, b.mass, f, v).load;
  }
  Vec3 acceleration(bool submerged, const Vec3& x, const Vec3& v, double t) const {
    if (!submerged) return q.gravity;
    return load_acceleration(load(x, v, t), b.mass, v);
  }
};

// Classical RK4 for the second-order system x' = v, v' = a(x, v, t); a1 = a(x, v, t).
StepEnd rk4(const PointStone& s, bool sub, const Vec3& x, const Vec3& v, const Vec3& a1, double t,
            double h) {
  const Vec3 x2 = x + 0.5 * h * v, v2 = v + 0.5 * h * a1;
  const Vec3 a2 = s.acceleration(sub, x2, v2, t + 0.5 * h);
  const Vec3 x3 = x + 0.5 * h * v2, v3 = v + 0.5 * h * a2;
  const Vec3 a3 = s.acceleration(sub, x3, v3, t + 0.5 * h);
  const Vec3 x4 = x + h * v3, v4 = v + h * a3;
  const Vec3 a4 = s.acceleration(sub, x4, v4, t + h);
  return {x + h / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4),
          v + h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4)};
}

// Cubic Hermite position on the step, s in [0, 1].
Vec3 hermite(const Vec3& x0, const Vec3& v0, const Vec3& x1, const Vec3& v1, double h, double s) {
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * x0 + (s3 - 2 * s2 + s) * h * v0 + (-2 * s3 + 3 * s2) * x1 +
         (s3 - s2) * h * v1;
}

enum class Event { none, surface, bed, exit };

// Earliest s in (0, 1] where one of the event functions g(x) (positive before the event) drops
// to zero along the Hermite interpolant; bisection to 1e-12 of the step.
template <class G>
double first_root(const G& g, const Vec3& x0, const Vec3& v0, const Vec3& x1, const Vec3& v1,
                  double h) {
  if (g(x0) <= 0.0 || g(x1) > 0.0) return 2.0;
  double lo = 0.0, hi = 1.0;
  for (int it = 0; it < 45; ++it) {
    const double mid = 0.5 * (lo + hi);
    (g(hermite(x0, v0, x1, v1, h, mid)) > 0.0 ? lo : hi) = mid;
  }
  return hi;
}

void check_finite(const StepEnd& e, std::int64_t id, double t) {
  if (!e.x.allFinite() || !e.v.allFinite()) {
    throw NumericalError("nan", "stone " + std::to_string(id),
                         "non-finite position or velocity at t = " + std::to_string(t) + " s");
  }
}

void start_stone(const OneWayModel& m, const Vec3& x, const Vec3& v, StoneTrack& tr) {
  tr.release_velocity = v;
  tr.status = StoneStatus::moving;
  tr.release_point = x;
  tr.submerged = m.water.present && x.z() < m.water.depth;
  // Released under water (or in a dry run): the water-entry point is the release point.
  if (tr.submerged || !m.water.present) record_entry(tr, x, tr.release_velocity, tr.release_time);
}

}  // namespace

namespace {

// Height within the local column mapped onto the profile's column (one_way.hpp).
bool mapped_point(const OneWayModel& m, const Vec3& x, Vec3& mapped) {
  const double zb = m.bed.height(x.x(), x.y());  // exactly 0 over the default flat bed
  const double column = m.water.depth - zb;
  if (!(column > 0.0)) return false;
  mapped = Vec3(x.x(), x.y(), zb == 0.0 ? x.z() : m.water.depth * (x.z() - zb) / column);
  return true;
}

}  // namespace

namespace {

// Ratio of the bed layer's speed to the profile's at the stone's height in its (mapped) column.
double near_bed_factor(const OneWayModel& m, const Vec3& x) {
  if (!m.bed_layer) return 1.0;
  Vec3 mapped;
  if (!mapped_point(m, x, mapped)) return 1.0;
  const double z = std::min(mapped.z(), m.water.depth);
  const double outer = m.current.speed(z);
  if (!(outer > 0.0)) return 1.0;
  return std::clamp(m.bed_layer->speed(z) / outer, 0.0, 1.0);
}

}  // namespace

double bed_layer_depth_mean(const OneWayModel& m) {
  if (!m.bed_layer) return 1.0;
  constexpr int kN = 4000;
  const double h = m.water.depth;
  double mean = 0.0;
  for (int i = 0; i < kN; ++i) {
    const double s0 = static_cast<double>(i) / kN, s1 = static_cast<double>(i + 1) / kN;
    const double z0 = h * s0 * s0, z1 = h * s1 * s1;  // graded toward the bed (log law)
    mean += (z1 - z0) * near_bed_factor(m, Vec3(0.0, 0.0, 0.5 * (z0 + z1))) / h;
  }
  return mean;
}

Vec3 current_velocity(const OneWayModel& m, const Vec3& x, double t) {
  Vec3 p;
  if (!mapped_point(m, x, p)) return Vec3::Zero();
  return (near_bed_factor(m, x) / m.bed_layer_mean) * m.current.velocity(p, t);
}

Vec3 current_acceleration(const OneWayModel& m, const Vec3& x, double t) {
  Vec3 p;
  if (!mapped_point(m, x, p)) return Vec3::Zero();
  return (near_bed_factor(m, x) / m.bed_layer_mean) * m.current.acceleration(p, t);
}

Vec3 stone_acceleration(const OneWayModel& m, const StoneBody& b, bool submerged, const Vec3& x,
                        const Vec3& v, double t) {
  const PrescribedFlow flow(m);
  const LoadParams q = load_params(m);
  return PointStone{q, flow, 0, b}.acceleration(submerged, x, v, t);
}

Vec3 near_bed_velocity(const OneWayModel& m, const Vec3& x, double t) {
  return current_velocity(m, x, t);
}

Vec3 near_bed_acceleration(const OneWayModel& m, const Vec3& x, double t) {
  return current_acceleration(m, x, t);
}

Vec3 fluid_force(const OneWayModel& m, const StoneBody& b, bool moving, const Vec3& x,
                 const Vec3& v, double t, bool near_bed) {
  FlowSample f = PrescribedFlow(m).sample(0, x, t);
  f.water = true;
  return water_force(load_params(m), b.diameter, b.mass, f, v, moving && !near_bed);
}

namespace {

// tau_p = (m + C_a rho V) / beta of a stone under load l.
double drag_relaxation(const dem::ParticleLoad& l, double mass) {
  return (mass + l.added_mass) / l.drag_coeff;
}

}  // namespace

double relaxation_time(const OneWayModel& m, const StoneBody& b, bool submerged, const Vec3& x,
                       const Vec3& v, double t) {
  if (!submerged) return std::numeric_limits<double>::infinity();
  const PrescribedFlow flow(m);
  const LoadParams q = load_params(m);
  return drag_relaxation(PointStone{q, flow, 0, b}.load(x, v, t), b.mass);
}

double terminal_speed(const OneWayModel& m, const StoneBody& b) {
  const double rho = m.water.density;
  const double weight = (b.mass - rho * sphere_volume(b.diameter)) * m.gravity.norm();
  auto excess = [&](double w) {
    return drag_beta(m.drag, {b.diameter, w, rho, m.water.viscosity, 1.0, m.drag_clamps.get()}) *
               w -
           weight;
  };
  double lo = 0.0, hi = 1.0;
  for (int it = 0; excess(hi) < 0.0; ++it) {
    if (it > 200) throw NumericalError("terminal_speed", "drag law", "no terminal speed found");
    lo = hi;
    hi *= 2.0;
  }
  for (int it = 0; it < 200 && hi - lo > 1e-14 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

void advance_stone(const OneWayModel& m, const StoneBody& b, std::int64_t id, double t0, double t1,
                   Vec3& x, Vec3& v, StoneTrack& tr) {
  PrescribedFlow flow(m);
  advance_stone(m, flow, load_params(m), 0, b, id, t0, t1, x, v, tr);
}

void advance_stone(const OneWayModel& m, FlowSource& flow, const LoadParams& q, std::size_t index,
                   const StoneBody& b, std::int64_t id, double t0, double t1, Vec3& x, Vec3& v,
                   StoneTrack& tr) {
  const PointStone stone{q, flow, index, b};
  if (tr.status == StoneStatus::pending) {
    if (tr.release_time >= t1) return;
    start_stone(m, x, v, tr);
  }
  if (tr.status != StoneStatus::moving) return;
  double t = std::max(t0, tr.release_time);
  const double r = 0.5 * b.diameter;
  const double depth = m.water.depth;
  const auto g_surface = [&](const Vec3& p) { return p.z() - depth; };
  const auto g_bed = [&](const Vec3& p) { return m.bed.nearest(p).distance - r; };
  const auto g_exit = [&](const Vec3& p) {
    return std::min(std::min(p.x() - m.domain.x0, m.domain.x1 - p.x()),
                    std::min(p.y() - m.domain.y0, m.domain.y1 - p.y()));
  };
  while (t < t1 && tr.status == StoneStatus::moving) {
    const double remaining = t1 - t;
    if (remaining <= 1e-12 * std::max(1.0, std::abs(t1))) break;  // round-off short of t1
    flow.begin_step(index, x, v, t);
    Vec3 a1 = m.gravity;
    double tau = std::numeric_limits<double>::infinity();  // in air: no drag relaxation
    if (tr.submerged) {
      const dem::ParticleLoad l = stone.load(x, v, t);
      a1 = load_acceleration(l, b.mass, v);
      tau = drag_relaxation(l, b.mass);
    }
    const double h_phys = std::min(m.relaxation_fraction * tau, m.max_step);
    if (!(h_phys > 1e-9)) {
      throw NumericalError("time step", "stone " + std::to_string(id),
                           "the drag relaxation step collapsed to " + std::to_string(h_phys) +
                               " s at t = " + std::to_string(t) + " s");
    }
    double h = std::min(h_phys, remaining);
    StepEnd e = rk4(stone, tr.submerged, x, v, a1, t, h);
    check_finite(e, id, t);
    ++tr.steps;
    double s_best = 2.0;
    Event ev = Event::none;
    const auto consider = [&](double s, Event kind) {
      if (s < s_best) {
        s_best = s;
        ev = kind;
      }
    };
    if (m.water.present && !tr.submerged)
      consider(first_root(g_surface, x, v, e.x, e.v, h), Event::surface);
    consider(first_root(g_bed, x, v, e.x, e.v, h), Event::bed);
    consider(first_root(g_exit, x, v, e.x, e.v, h), Event::exit);
    if (ev != Event::none && s_best < 1.0) {
      h *= s_best;  // redo the step so that it ends on the event
      e = rk4(stone, tr.submerged, x, v, a1, t, h);
      check_finite(e, id, t);
      ++tr.steps;
    }
    t += h;
    x = e.x;
    v = e.v;
    switch (ev) {
      case Event::none:
        break;
      case Event::surface:
        tr.submerged = true;
        record_entry(tr, x, v, t);
        break;
      case Event::bed:
        record_landing(tr, x, v, t);
        tr.at_rest = true;
        v.setZero();  // bed model "stop": no contact mechanics
        break;
      case Event::exit:
        record_exit(tr, x, t);
        break;
    }
  }
}

void save(ArchiveWriter& ar, const StoneTrack& t) {
  ar.put(t.status);
  ar.put(t.release_time);
  ar.put(t.release_point);
  ar.put(t.release_velocity);
  ar.put(t.submerged);
  ar.put(t.entered);
  ar.put(t.entry_time);
  ar.put(t.entry_point);
  ar.put(t.entry_velocity);
  ar.put(t.reached_bed);
  ar.put(t.landing_time);
  ar.put(t.landing_point);
  ar.put(t.landing_velocity);
  ar.put(t.rest_time);
  ar.put(t.at_rest);
  ar.put(t.exit_time);
  ar.put(t.exit_point);
  ar.put(t.steps);
}

void restore(ArchiveReader& ar, StoneTrack& t) {
  ar.get(t.status);
  ar.get(t.release_time);
  ar.get(t.release_point);
  ar.get(t.release_velocity);
  ar.get(t.submerged);
  ar.get(t.entered);
  ar.get(t.entry_time);
  ar.get(t.entry_point);
  ar.get(t.entry_velocity);
  ar.get(t.reached_bed);
  ar.get(t.landing_time);
  ar.get(t.landing_point);
  ar.get(t.landing_velocity);
  ar.get(t.rest_time);
  ar.get(t.at_rest);
  ar.get(t.exit_time);
  ar.get(t.exit_point);
  ar.get(t.steps);
}

}  // namespace riprap::coupling

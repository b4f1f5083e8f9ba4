#include "coupling/events.hpp"

#include <algorithm>
#include <cmath>

namespace riprap::coupling {
namespace {

// Centre position where a stone that ended at x with velocity v crossed out of the domain box.
Vec3 exit_point(const Box2& b, const Vec3& x, const Vec3& v) {
  double s = 0.0;  // how far back along v the boundary lies, in units of v (seconds)
  if (x.x() > b.x1 && v.x() > 0.0) s = std::max(s, (x.x() - b.x1) / v.x());
  if (x.x() < b.x0 && v.x() < 0.0) s = std::max(s, (x.x() - b.x0) / v.x());
  if (x.y() > b.y1 && v.y() > 0.0) s = std::max(s, (x.y() - b.y1) / v.y());
  if (x.y() < b.y0 && v.y() < 0.0) s = std::max(s, (x.y() - b.y0) / v.y());
  return x - s * v;
}

}  // namespace

void record_entry(StoneTrack& tr, const Vec3& x, const Vec3& v, double t) {
  tr.entered = true;
  tr.entry_time = t;
  tr.entry_point = x;
  tr.entry_velocity = v;
}

void record_landing(StoneTrack& tr, const Vec3& x, const Vec3& v, double t) {
  tr.status = StoneStatus::landed;
  tr.reached_bed = true;
  tr.landing_time = tr.rest_time = t;
  tr.landing_point = x;
  tr.landing_velocity = v;
}

void record_exit(StoneTrack& tr, const Vec3& x, double t) {
  tr.status = StoneStatus::exited;
  tr.at_rest = false;
  tr.exit_time = t;
  tr.exit_point = x;
}

void update_events(const Box2& domain, dem::Particles& p, const dem::DemState& st,
                   std::vector<StoneTrack>& tracks, const std::vector<double>& rest_speed,
                   double t) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.active[i] == 0) continue;
    StoneTrack& tr = tracks[i];
    if (tr.status == StoneStatus::moving && std::isfinite(st.landing_time[i]))
      record_landing(tr, st.landing_position[i], st.landing_velocity[i], st.landing_time[i]);
    if (!domain.contains(p.x[i])) {
      const Vec3 xe = exit_point(domain, p.x[i], p.v[i]);
      record_exit(tr, xe, t - (p.x[i] - xe).norm() / std::max(p.v[i].norm(), 1e-300));
      p.active[i] = 0;
      continue;
    }
    if (tr.status == StoneStatus::landed) {
      tr.at_rest = p.v[i].norm() < rest_speed[i];
      if (!tr.at_rest) tr.rest_time = t;
    }
  }
}

}  // namespace riprap::coupling

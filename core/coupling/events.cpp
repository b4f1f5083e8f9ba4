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

void land(StoneTrack& tr, const Vec3& x, const Vec3& v, double t) {
  tr.status = StoneStatus::landed;
  tr.reached_bed = true;
  tr.landing_time = tr.rest_time = t;
  tr.landing_point = x;
  tr.landing_velocity = v;
}

}  // namespace

void update_events(const Box2& domain, dem::Particles& p, const dem::DemState& st,
                   std::vector<StoneTrack>& tracks, const std::vector<double>& rest_speed,
                   double t) {
  const dem::PairList& pl = st.pairs;
  if (pl.offset.size() == p.size() + 1) {
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::uint32_t k = pl.offset[i]; k < pl.offset[i + 1]; ++k) {
        const std::size_t j = pl.partner[k];
        if (p.active[i] == 0 || p.active[j] == 0) continue;
        if ((p.x[i] - p.x[j]).squaredNorm() >= std::pow(p.radius[i] + p.radius[j], 2)) continue;
        const bool li = tracks[i].status == StoneStatus::landed;
        const bool lj = tracks[j].status == StoneStatus::landed;
        if (li && !lj && tracks[j].status == StoneStatus::moving)
          land(tracks[j], p.x[j], p.v[j], t);
        if (lj && !li && tracks[i].status == StoneStatus::moving)
          land(tracks[i], p.x[i], p.v[i], t);
      }
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.active[i] == 0) continue;
    StoneTrack& tr = tracks[i];
    if (tr.status == StoneStatus::moving && std::isfinite(st.landing_time[i]))
      land(tr, st.landing_position[i], p.v[i], st.landing_time[i]);
    if (!domain.contains(p.x[i])) {
      tr.status = StoneStatus::exited;
      tr.at_rest = false;
      tr.exit_point = exit_point(domain, p.x[i], p.v[i]);
      tr.exit_time = t - (p.x[i] - tr.exit_point).norm() / std::max(p.v[i].norm(), 1e-300);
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

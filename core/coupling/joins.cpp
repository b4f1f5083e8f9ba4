// Joins on the outer-step grid (joins.hpp).
#include "coupling/joins.hpp"

#include <algorithm>

#include "dem/forces.hpp"
#include "dem/neighbor.hpp"

namespace riprap::coupling {

double plan_joins(RunState& s, const dem::DemModel& dm, double gravity, double t, double t1,
                  const std::vector<std::uint32_t>& cand, std::vector<std::uint32_t>& early,
                  dem::AdvanceStats& pre, const FlyAlone& fly) {
  early.clear();
  if (cand.empty()) return t1;
  const double eps = 1e-12 * std::max(1.0, t1);
  dem::Particles& p = s.particles;
  std::vector<std::uint32_t> active;
  double v_max = 0.0;
  for (std::uint32_t j = 0; j < p.size(); ++j) {
    if (p.active[j] == 0) continue;
    active.push_back(j);
    if (s.dem.sleeping[j] == 0) v_max = std::max(v_max, p.v[j].norm());
  }
  if (active.empty()) {  // nothing to join into yet: cut at the first entry
    double t_first = t1;
    for (const auto i : cand) t_first = std::min(t_first, s.join_time[i]);
    return t_first;
  }
  // The joiners' state before (inactive: their release state or ballistic frame position),
  // put back for every one that does not join early.
  std::vector<Vec3> x_keep(cand.size()), v_keep(cand.size()), w_keep(cand.size());
  std::vector<dem::Quat> q_keep(cand.size());
  for (std::size_t c = 0; c < cand.size(); ++c) {
    x_keep[c] = p.x[cand[c]];
    v_keep[c] = p.v[cand[c]];
    w_keep[c] = p.omega[cand[c]];
    q_keep[c] = p.q[cand[c]];
  }
  std::vector<double> reach(cand.size());
  dem::CellGrid grid;
  double t_next = t1;
  for (;;) {
    // Fly every joiner before t_next alone from its entry to t_next.
    double reach_max = 0.0;
    dem::AdvanceStats st;
    for (std::size_t c = 0; c < cand.size(); ++c) {
      const std::uint32_t i = cand[c];
      reach[c] = 0.0;
      if (s.join_time[i] >= t_next - eps) continue;
      p.x[i] = s.join_x[i];
      p.v[i] = s.join_v[i];
      p.omega[i] = w_keep[c];
      p.q[i] = q_keep[c];
      reach[c] = fly(i, s.join_time[i], t_next - s.join_time[i], st);
      reach_max = std::max(reach_max, reach[c]);
    }
    const double dt = t_next - t;
    const double e = (2.0 * v_max + 2.0 * gravity * dt) * dt + dm.skin;
    grid.build(p, active, 2.0 * dm.r_max + e + reach_max);
    double t_cut = t_next;
    for (std::size_t c = 0; c < cand.size(); ++c) {
      const std::uint32_t i = cand[c];
      if (s.join_time[i] >= t_next - eps) continue;
      const Vec3& x = s.join_x[i];
      const double ri = p.radius[i];
      bool safe = true;
      {  // the gap to the bed and walls, measured at the entry point
        const Vec3 xs = p.x[i];
        p.x[i] = x;
        safe = dem::wall_gap(dm, p, i) > reach[c];
        p.x[i] = xs;
      }
      if (safe)
        grid.for_each_near(grid.cell_index(x), [&](std::uint32_t j) {
          const double gap = (x - p.x[j]).norm() - ri - p.radius[j];
          safe = safe && gap > reach[c] + e;
        });
      for (std::size_t k = 0; safe && k < cand.size(); ++k) {
        const std::uint32_t j = cand[k];
        if (k == c || s.join_time[j] >= t_next - eps) continue;
        safe = (x - s.join_x[j]).norm() - ri - p.radius[j] > reach[c] + reach[k];
      }
      if (!safe) t_cut = std::min(t_cut, s.join_time[i]);
    }
    if (t_cut >= t_next) {
      pre = st;
      break;
    }
    t_next = t_cut;  // the stone at fault joins exactly there; try the earlier ones again
  }
  for (std::size_t c = 0; c < cand.size(); ++c) {
    const std::uint32_t i = cand[c];
    if (s.join_time[i] < t_next - eps) {
      early.push_back(i);
    } else {
      p.x[i] = x_keep[c];
      p.v[i] = v_keep[c];
      p.omega[i] = w_keep[c];
      p.q[i] = q_keep[c];
    }
  }
  return t_next;
}

}  // namespace riprap::coupling

// Free-flight / contact-mode split of one outer step (see dem/advance.hpp, "Sub-cycling").
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/error.hpp"

#include "dem/forces.hpp"

namespace riprap::dem {

double wall_gap(const DemModel& m, const Particles& p, std::uint32_t i) {
  const Vec3& x = p.x[i];
  const double r = p.radius[i];
  double g = std::numeric_limits<double>::infinity();
  if (m.bed) g = std::min(g, (x - m.bed->point).dot(m.bed->normal) - r);
  if (m.bed_surface) g = std::min(g, m.bed_surface->nearest(x).distance - r);
  if (m.walls.x_min) g = std::min(g, x.x() - *m.walls.x_min - r);
  if (m.walls.x_max) g = std::min(g, *m.walls.x_max - x.x() - r);
  if (m.walls.y_min) g = std::min(g, x.y() - *m.walls.y_min - r);
  if (m.walls.y_max) g = std::min(g, *m.walls.y_max - x.y() - r);
  return g;
}

}  // namespace riprap::dem

namespace riprap::dem::detail {

void classify(const DemModel& m, DemState& st, const Particles& p, const std::vector<double>& dev,
              double dt, bool all_contact) {
  const std::size_t n = p.size();
  st.members.clear();
  st.list_set.clear();
  // `all`: awake and sleeping active stones, ascending. Sleepers do not move (v = 0) and
  // are never in free flight; they stay in the pair list as obstacles (st.list_set).
  std::vector<std::uint32_t> all;
  all.reserve(n);
  double v_max = 0.0, dev_max = 0.0;
  for (std::uint32_t i = 0; i < n; ++i) {
    st.slack[i] = std::numeric_limits<double>::infinity();
    st.contact_mode[i] = 0;
    if (!p.active[i] || st.crushed[i]) continue;  // crushed: out of every contact
    if (p.radius[i] > m.r_max * (1.0 + 1e-12))    // the cell size and skin assume r <= r_max
      throw NumericalError("stone_larger_than_setup", "stone " + std::to_string(p.id[i]),
                           "radius " + std::to_string(p.radius[i]) +
                               " m exceeds the largest radius seen by make_dem_model; add every "
                               "stone (inactive) before building the model");
    all.push_back(i);
    if (st.sleeping[i]) continue;
    v_max = std::max(v_max, p.v[i].norm());
    dev_max = std::max(dev_max, dev[i]);
  }
  const auto asleep = [&](std::uint32_t i) { return st.sleeping[i] != 0; };
  if (all_contact) {
    for (auto i : all)
      if (!asleep(i)) {
        st.contact_mode[i] = 1;
        st.members.push_back(i);
      }
    st.list_set = all;
    return;
  }
  // A sleeper keeps the margin too: it may wake and move during the chunk.
  const auto dev_of = [&](std::uint32_t i) { return asleep(i) ? m.time.margin * m.skin : dev[i]; };
  // Any pair that can meet has a centre distance below 2 r_max + 2 (v_max dt + dev_max): the
  // 27 cells around a stone hold all of them.
  const double reach_max = v_max * dt + dev_max;
  CellGrid grid;
  grid.build(p, all, 2.0 * (m.r_max + reach_max));
  // Pass 1: an awake stone that can meet another stone (a sleeper is a fixed obstacle) or a
  // wall within the chunk takes contact steps.
  for (std::size_t k = 0; k < all.size(); ++k) {
    const std::uint32_t i = all[k];
    const bool si = asleep(i);
    if (!si && wall_gap(m, p, i) < p.v[i].norm() * dt + dev[i]) st.contact_mode[i] = 1;
    grid.for_each_near(static_cast<int>(grid.cell_of[k]), [&](std::uint32_t j) {
      if (j <= i) return;
      const bool sj = asleep(j);
      if (si && sj) return;
      const double gap = (p.x[i] - p.x[j]).norm() - p.radius[i] - p.radius[j];
      if (gap < (p.v[i] - p.v[j]).norm() * dt + dev_of(i) + dev_of(j)) {
        if (!si) st.contact_mode[i] = 1;
        if (!sj) st.contact_mode[j] = 1;
      }
    });
  }
  // Pass 2: how far each contact-mode stone (or sleeper, which may wake) may stray from its
  // straight line before it could meet a free stone. Free stones outside the 27 cells have a
  // centre distance above grid.h.
  const auto is_free = [&](std::uint32_t i) { return !asleep(i) && !st.contact_mode[i]; };
  const bool any_free = std::any_of(all.begin(), all.end(), is_free);
  for (std::size_t k = 0; k < all.size(); ++k) {
    const std::uint32_t i = all[k];
    if (is_free(i)) continue;
    if (!asleep(i)) st.members.push_back(i);
    st.list_set.push_back(i);
    if (!any_free) continue;
    st.slack[i] = grid.h - 2.0 * m.r_max - (p.v[i].norm() + v_max) * dt - dev_max;
    grid.for_each_near(static_cast<int>(grid.cell_of[k]), [&](std::uint32_t j) {
      if (!is_free(j)) return;
      const double gap = (p.x[i] - p.x[j]).norm() - p.radius[i] - p.radius[j];
      st.slack[i] = std::min(st.slack[i], gap - (p.v[i] - p.v[j]).norm() * dt - dev[j]);
    });
  }
}

}  // namespace riprap::dem::detail

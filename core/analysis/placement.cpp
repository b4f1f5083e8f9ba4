#include "analysis/placement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "common/vec3.hpp"

namespace riprap::analysis {

namespace {

constexpr int kMaxCellsPerSide = 400;

struct Extent {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0;
  double x1 = -std::numeric_limits<double>::infinity(), y1 = x1;
  void add(double x, double y, double margin) {
    x0 = std::min(x0, x - margin), x1 = std::max(x1, x + margin);
    y0 = std::min(y0, y - margin), y1 = std::max(y1, y + margin);
  }
};

// Map over the design area and every resting stone's footprint; cells line up with the lower
// left corner of the area's bounding box.
ThicknessMap make_map(const PlacementSpec& spec, const std::vector<DepositStone>& stones) {
  Extent area, all;
  for (const Point2& p : spec.area) area.add(p[0], p[1], 0.0), all.add(p[0], p[1], 0.0);
  for (const DepositStone& s : stones)
    if (s.resting) all.add(s.x, s.y, 0.5 * s.diameter);
  const double extent = std::max(all.x1 - all.x0, all.y1 - all.y0);
  ThicknessMap m;
  m.h = spec.cell_size > 0.0 ? spec.cell_size : auto_cell_size(stones, extent);
  m.h = std::max(m.h, extent / kMaxCellsPerSide);
  const double below_x = std::ceil((area.x0 - all.x0) / m.h);
  const double below_y = std::ceil((area.y0 - all.y0) / m.h);
  m.x0 = area.x0 - below_x * m.h;
  m.y0 = area.y0 - below_y * m.h;
  m.nx = std::max(1, static_cast<int>(std::ceil((all.x1 - m.x0) / m.h)));
  m.ny = std::max(1, static_cast<int>(std::ceil((all.y1 - m.y0) / m.h)));
  m.thickness.assign(std::size_t(m.nx) * std::size_t(m.ny), 0.0);
  m.in_area.assign(m.thickness.size(), 0);
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i)
      m.in_area[m.index(i, j)] =
          inside(spec.area, m.x0 + (i + 0.5) * m.h, m.y0 + (j + 0.5) * m.h) ? 1 : 0;
  return m;
}

int clamp_index(double v, int n) {
  return std::clamp(static_cast<int>(std::floor(v)), 0, n - 1);
}

// Adds `bulk` [m^3] over the disk (cx, cy, r), weighted by the disk's sampled area per cell.
void spread(ThicknessMap& m, double cx, double cy, double r, double bulk) {
  const int i0 = clamp_index((cx - r - m.x0) / m.h, m.nx),
            i1 = clamp_index((cx + r - m.x0) / m.h, m.nx);
  const int j0 = clamp_index((cy - r - m.y0) / m.h, m.ny),
            j1 = clamp_index((cy + r - m.y0) / m.h, m.ny);
  // Sub-samples per cell edge: at least 4, a quarter radius apart, at most 16.
  const int s = std::clamp(static_cast<int>(std::ceil(4.0 * m.h / std::max(r, 1e-300))), 4, 16);
  const double ds = m.h / s, r2 = r * r;
  std::vector<double> w(std::size_t(i1 - i0 + 1) * std::size_t(j1 - j0 + 1), 0.0);
  double total = 0.0;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      int hits = 0;
      for (int b = 0; b < s; ++b)
        for (int a = 0; a < s; ++a) {
          const double dx = m.x0 + i * m.h + (a + 0.5) * ds - cx;
          const double dy = m.y0 + j * m.h + (b + 0.5) * ds - cy;
          hits += dx * dx + dy * dy <= r2;
        }
      w[std::size_t(i - i0) + std::size_t(i1 - i0 + 1) * std::size_t(j - j0)] = hits;
      total += hits;
    }
  if (total == 0.0) {  // a stone smaller than the sub-grid: all of it in the cell of its centre
    m.thickness[m.index(clamp_index((cx - m.x0) / m.h, m.nx),
                        clamp_index((cy - m.y0) / m.h, m.ny))] += bulk / m.cell_area();
    return;
  }
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      m.thickness[m.index(i, j)] +=
          bulk * w[std::size_t(i - i0) + std::size_t(i1 - i0 + 1) * std::size_t(j - j0)] /
          (total * m.cell_area());
}

// Largest 4-connected patch of inside cells thinner than `limit` (the first of equal size).
ThinPatch largest_thin_patch(const ThicknessMap& m, double limit) {
  ThinPatch best;
  for_each_region(
      m, [&](std::size_t c) { return m.in_area[c] != 0 && m.thickness[c] < limit; },
      [](std::size_t) { return 1.0; },
      [&](const MapRegion& r) {
        if (r.cells > best.cells) best = {r.cells, double(r.cells) * m.cell_area(), r.centre};
      });
  return best;
}

}  // namespace

void for_each_region(const ThicknessMap& m, const std::function<bool(std::size_t)>& member,
                     const std::function<double(std::size_t)>& weight,
                     const std::function<void(const MapRegion&)>& visit) {
  std::vector<std::uint8_t> seen(m.thickness.size(), 0);
  std::vector<std::size_t> stack;
  for (std::size_t start = 0; start < m.thickness.size(); ++start) {
    if (seen[start] || !member(start)) continue;
    MapRegion r;
    double sx = 0.0, sy = 0.0;
    stack.assign(1, start);
    seen[start] = 1;
    while (!stack.empty()) {
      const std::size_t c = stack.back();
      stack.pop_back();
      const int i = static_cast<int>(c % std::size_t(m.nx)),
                j = static_cast<int>(c / std::size_t(m.nx));
      const double w = weight(c);
      ++r.cells;
      r.weight += w;
      sx += w * (m.x0 + (i + 0.5) * m.h);
      sy += w * (m.y0 + (j + 0.5) * m.h);
      const int ni[4] = {i - 1, i + 1, i, i}, nj[4] = {j, j, j - 1, j + 1};
      for (int k = 0; k < 4; ++k) {
        if (ni[k] < 0 || nj[k] < 0 || ni[k] >= m.nx || nj[k] >= m.ny) continue;
        const std::size_t q = m.index(ni[k], nj[k]);
        if (!seen[q] && member(q)) {
          seen[q] = 1;
          stack.push_back(q);
        }
      }
    }
    r.centre = {sx / r.weight, sy / r.weight};
    visit(r);
  }
}

double auto_cell_size(const std::vector<DepositStone>& stones, double extent) {
  std::vector<double> d;
  for (const DepositStone& s : stones)
    if (s.resting) d.push_back(s.diameter);
  double h = extent / 100.0;  // no resting stone: a hundred cells across
  if (!d.empty()) {
    std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.end());
    h = 2.0 * d[d.size() / 2];
  }
  return std::max(h, extent / kMaxCellsPerSide);
}

Placement evaluate_placement(const PlacementSpec& spec, const std::vector<DepositStone>& stones) {
  if (spec.area.size() < 3) throw std::invalid_argument("placement: design area of < 3 points");
  if (!(spec.porosity >= 0.0 && spec.porosity < 1.0))
    throw std::invalid_argument("placement: porosity outside [0, 1)");
  if (spec.cell_size < 0.0) throw std::invalid_argument("placement: negative cell size");
  Placement out;
  out.area_centroid = centroid(spec.area);
  out.design_area = area(spec.area);
  out.map = make_map(spec, stones);
  const double dir = spec.current_direction_deg * kPi / 180.0;
  const Point2 along{std::cos(dir), std::sin(dir)}, cross{-along[1], along[0]};
  std::map<int, ClassPlacement> classes;
  std::map<int, Point2> class_moment;
  Point2 moment{0.0, 0.0};
  double m_resting = 0.0;
  for (const DepositStone& s : stones) {
    const double vol = sphere_volume(s.diameter);
    ClassPlacement& c = classes[s.cls];
    c.cls = s.cls;
    ++c.stones, ++out.stones;
    c.mass += s.mass, out.mass += s.mass;
    out.rock_volume += vol;
    if (!s.resting) continue;
    ++c.resting, ++out.resting;
    m_resting += s.mass;
    moment = {moment[0] + s.mass * s.x, moment[1] + s.mass * s.y};
    Point2& cm = class_moment[s.cls];
    cm = {cm[0] + s.mass * s.x, cm[1] + s.mass * s.y};
    spread(out.map, s.x, s.y, 0.5 * s.diameter, vol / (1.0 - spec.porosity));
    if (inside(spec.area, s.x, s.y)) {
      ++c.inside, ++out.inside;
      c.mass_inside += s.mass, out.mass_inside += s.mass;
      out.rock_volume_inside += vol;
    }
  }
  out.rock_volume_wasted = out.rock_volume - out.rock_volume_inside;
  const auto offset = [&](const Point2& mom, double mass, Point2& off, double& a, double& c) {
    if (!(mass > 0.0)) return;
    off = {mom[0] / mass - out.area_centroid[0], mom[1] / mass - out.area_centroid[1]};
    a = off[0] * along[0] + off[1] * along[1];
    c = off[0] * cross[0] + off[1] * cross[1];
  };
  offset(moment, m_resting, out.centroid_offset, out.along_bias, out.cross_bias);
  for (auto& [k, c] : classes) {
    double m_rest = 0.0;
    for (const DepositStone& s : stones)
      if (s.resting && s.cls == k) m_rest += s.mass;
    offset(class_moment[k], m_rest, c.centroid_offset, c.along, c.cross);
    out.classes.push_back(c);
  }
  // Thickness statistics over the cells inside the area.
  double sum = 0.0, sum2 = 0.0;
  std::size_t thick_enough = 0;
  for (std::size_t c = 0; c < out.map.thickness.size(); ++c) {
    if (!out.map.in_area[c]) continue;
    const double t = out.map.thickness[c];
    ++out.cells_inside;
    sum += t;
    if (spec.thickness > 0.0 && t >= spec.thickness) ++thick_enough;
  }
  if (out.cells_inside > 0) {
    const double n = double(out.cells_inside);
    out.mean_thickness_inside = sum / n;
    for (std::size_t c = 0; c < out.map.thickness.size(); ++c)
      if (out.map.in_area[c]) sum2 += std::pow(out.map.thickness[c] - out.mean_thickness_inside, 2);
    out.thickness_cv =
        out.mean_thickness_inside > 0.0 ? std::sqrt(sum2 / n) / out.mean_thickness_inside : 0.0;
    if (spec.thickness > 0.0) {
      out.coverage = double(thick_enough) / n;
      out.thin_patch = largest_thin_patch(out.map, 0.5 * spec.thickness);
    }
  }
  return out;
}

}  // namespace riprap::analysis

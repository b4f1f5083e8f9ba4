#include "analysis/campaign.hpp"

#include <algorithm>

namespace riprap::analysis {

std::optional<Deficit> largest_deficit(const ThicknessMap& m, double design_thickness) {
  if (!(design_thickness > 0.0)) return std::nullopt;
  const auto thin = [&](std::size_t c) {
    return m.in_area[c] != 0 && m.thickness[c] < design_thickness;
  };
  std::vector<std::uint8_t> seen(m.thickness.size(), 0);
  std::vector<std::size_t> stack;
  std::optional<Deficit> best;
  for (std::size_t start = 0; start < m.thickness.size(); ++start) {
    if (seen[start] || !thin(start)) continue;
    Deficit d;
    double sx = 0.0, sy = 0.0;
    stack.assign(1, start);
    seen[start] = 1;
    while (!stack.empty()) {
      const std::size_t c = stack.back();
      stack.pop_back();
      const int i = static_cast<int>(c % std::size_t(m.nx)),
                j = static_cast<int>(c / std::size_t(m.nx));
      const double w = (design_thickness - m.thickness[c]) * m.cell_area();
      ++d.cells;
      d.bulk_volume += w;
      sx += w * (m.x0 + (i + 0.5) * m.h);
      sy += w * (m.y0 + (j + 0.5) * m.h);
      const int ni[4] = {i - 1, i + 1, i, i}, nj[4] = {j, j, j - 1, j + 1};
      for (int k = 0; k < 4; ++k) {
        if (ni[k] < 0 || nj[k] < 0 || ni[k] >= m.nx || nj[k] >= m.ny) continue;
        const std::size_t q = m.index(ni[k], nj[k]);
        if (!seen[q] && thin(q)) {
          seen[q] = 1;
          stack.push_back(q);
        }
      }
    }
    if (!best || d.bulk_volume > best->bulk_volume) {
      d.area = double(d.cells) * m.cell_area();
      d.centre = {sx / d.bulk_volume, sy / d.bulk_volume};
      best = d;
    }
  }
  return best;
}

double excess_volume(const ThicknessMap& m, double design_thickness) {
  double v = 0.0;
  for (std::size_t c = 0; c < m.thickness.size(); ++c)
    if (m.in_area[c]) v += std::max(0.0, m.thickness[c] - design_thickness) * m.cell_area();
  return v;
}

std::optional<NextThrow> suggest_next_throw(const ThicknessMap& map, double design_thickness,
                                            double porosity, const Point2& offset,
                                            double rock_density, double max_load) {
  const std::optional<Deficit> d = largest_deficit(map, design_thickness);
  if (!d) return std::nullopt;
  NextThrow t;
  t.deficit = *d;
  t.offset = offset;
  t.release = {d->centre[0] - offset[0], d->centre[1] - offset[1]};
  t.deficit_mass = d->bulk_volume * (1.0 - porosity) * rock_density;
  t.capped = max_load > 0.0 && t.deficit_mass > max_load;
  t.load_mass = t.capped ? max_load : t.deficit_mass;
  return t;
}

}  // namespace riprap::analysis

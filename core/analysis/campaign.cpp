#include "analysis/campaign.hpp"

#include <algorithm>

namespace riprap::analysis {

std::optional<Deficit> largest_deficit(const ThicknessMap& m, double design_thickness) {
  if (!(design_thickness > 0.0)) return std::nullopt;
  std::optional<Deficit> best;
  for_each_region(
      m, [&](std::size_t c) { return m.in_area[c] != 0 && m.thickness[c] < design_thickness; },
      [&](std::size_t c) { return (design_thickness - m.thickness[c]) * m.cell_area(); },
      [&](const MapRegion& r) {
        if (!best || r.weight > best->bulk_volume)
          best = Deficit{r.cells, double(r.cells) * m.cell_area(), r.weight, r.centre};
      });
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

#pragma once
// A campaign of throws against its design layer (scene "campaign", docs/planning.md): how the
// layer grows throw by throw, where it stays thin, where rock is wasted, and where the next throw
// should go. The thickness maps are those of placement.hpp, one per throw (the deposit of all
// throws so far, taken when the next one opens).
//
// Largest deficit: the 4-connected region of map cells inside the design area thinner than the
// design thickness T whose missing bulk volume sum (T - t) h^2 is the largest; its centre is the
// deficit-weighted mean of its cell centres, the point a throw should fill first.
// Suggested next throw: aimed so that its resting mass centroid falls on that centre, i.e.
// released at centre - offset, where offset is the mean (by mass) of the campaign's own measured
// offsets from each throw's release point to its resting mass centroid (in a current uniform in
// plan over a flat bed every throw is carried the same way; `riprap plan` refines it over
// slopes); its load is the missing rock of the region, bulk volume x (1 - n) x rock density,
// capped at the largest load the vessel takes.
#include <optional>
#include <vector>

#include "analysis/placement.hpp"

namespace riprap::analysis {

struct Deficit {
  std::size_t cells = 0;
  double area = 0.0;         ///< [m^2]
  double bulk_volume = 0.0;  ///< missing layer volume sum (T - t) h^2 [m^3]
  Point2 centre{0.0, 0.0};   ///< deficit-weighted centre [m]
};

/// The largest deficit region (by missing volume); none when every inside cell reaches T or T is 0.
std::optional<Deficit> largest_deficit(const ThicknessMap& m, double design_thickness);

/// Bulk volume above the design thickness inside the area, sum max(0, t - T) h^2 [m^3].
double excess_volume(const ThicknessMap& m, double design_thickness);

struct NextThrow {
  Deficit deficit;
  Point2 release{0.0, 0.0};   ///< suggested release position [m]
  Point2 offset{0.0, 0.0};    ///< release to resting centroid used [m]
  double deficit_mass = 0.0;  ///< rock that fills the region: bulk x (1 - n) x density [kg]
  double load_mass = 0.0;     ///< suggested load: deficit_mass capped at max_load [kg]
  bool capped = false;        ///< the deficit is larger than one load
};

/// The next throw for the deficit of `map` (placement.hpp; thickness T, porosity n). Returns none
/// when nothing inside is thinner than T.
std::optional<NextThrow> suggest_next_throw(const ThicknessMap& map, double design_thickness,
                                            double porosity, const Point2& offset,
                                            double rock_density, double max_load);

}  // namespace riprap::analysis

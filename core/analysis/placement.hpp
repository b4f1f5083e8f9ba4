#pragma once
// Placement quality of a throw against its design (the trade's three goals: accurate, sufficient,
// uniform), computed from where the stones came to rest.
//
// Layer thickness map. The bed is cut into square cells of edge h. Each resting stone's bulk
// volume V / (1 - n) (V its solid volume, n the layer porosity) is spread over its plan footprint,
// the disk of its volume-equivalent radius around its resting centre, in proportion to the
// disk's area in each cell (sampled on a sub-grid, renormalised so that every stone's volume is
// kept exactly). A cell's thickness is its bulk volume over h^2: a uniform layer of thickness T
// and porosity n holds (1 - n) T of rock per unit area (the definition of layer porosity;
// Bosma, Verhagen, d'Angremond & Sint Nicolaas 2002, "Void porosity measurements in coastal
// structures", Proc. 28th ICCE, who measured n = 0.33-0.45 for dumped rock layers).
// Cell size rule ("auto"): h = twice the median diameter of the resting stones, but at least 1/400
// of the map's longer side. Over one stone a thickness is either a stone or a hole; a design
// layer is usually about two median stones thick, and a cell of that edge averages over about
// four stones of one layer, which is what a survey of the layer can resolve.
//
// Metrics:
//  accurate:   share of stones and of mass resting inside the area (even-odd rule on the resting
//              centre), centroid offset of the resting mass from the area's centroid per class and
//              overall, split into along-current and cross-current (left of the current) bias;
//  sufficient: share of the design area (cells whose centre is inside) at or above the design
//              thickness, mean thickness inside, rock volume inside and wasted (every stone that
//              does not rest inside: outside the area, left the domain, or still in flight);
//  uniform:    coefficient of variation of the thickness over the cells inside, and the largest
//              connected patch (4-neighbour) of inside cells thinner than half the design
//              thickness.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "analysis/polygon.hpp"

namespace riprap::analysis {

struct DepositStone {
  double x = 0.0, y = 0.0;  ///< resting centre in plan [m]
  double diameter = 0.0;    ///< volume-equivalent sphere [m]
  double mass = 0.0;        ///< [kg]
  int cls = 0;              ///< size class
  bool resting = true;      ///< landed in the domain; false: exited or still in flight
};

struct PlacementSpec {
  Polygon area;                        ///< design area, >= 3 vertices
  double thickness = 0.0;              ///< design layer thickness [m]; 0: not given
  double porosity = 0.4;               ///< layer porosity n [-]
  double current_direction_deg = 0.0;  ///< along-current axis, 0 = +x
  double cell_size = 0.0;              ///< map cell edge [m]; 0: the auto rule above
};

/// Bulk layer thickness on a plan grid: cell (i, j) spans [x0 + i h, x0 + (i + 1) h] x
/// [y0 + j h, y0 + (j + 1) h]; arrays in i + nx j order.
struct ThicknessMap {
  double x0 = 0.0, y0 = 0.0, h = 1.0;
  int nx = 0, ny = 0;
  std::vector<double> thickness;      ///< [m]
  std::vector<std::uint8_t> in_area;  ///< 1: the cell's centre is inside the design area
  std::size_t index(int i, int j) const {
    return std::size_t(i) + std::size_t(nx) * std::size_t(j);
  }
  double cell_area() const { return h * h; }
};

struct ClassPlacement {
  int cls = 0;
  std::size_t stones = 0, resting = 0, inside = 0;
  double mass = 0.0, mass_inside = 0.0;
  Point2 centroid_offset{0.0, 0.0};  ///< resting mass centroid - area centroid [m]
  double along = 0.0, cross = 0.0;   ///< the offset along and across the current [m]
};

/// A 4-connected region of thickness-map cells: its cell count, the sum of a per-cell weight
/// and the weight-weighted mean of its cell centres.
struct MapRegion {
  std::size_t cells = 0;
  double weight = 0.0;
  Point2 centre{0.0, 0.0};
};
/// Calls visit for each 4-connected region of the cells c with member(c), in the order of their
/// lowest cell index; weight(c) > 0 weights the region's centre.
void for_each_region(const ThicknessMap& m, const std::function<bool(std::size_t)>& member,
                     const std::function<double(std::size_t)>& weight,
                     const std::function<void(const MapRegion&)>& visit);

/// Largest patch of inside cells below half the design thickness.
struct ThinPatch {
  std::size_t cells = 0;
  double area = 0.0;        ///< [m^2]
  Point2 centre{0.0, 0.0};  ///< mean of its cell centres [m]
};

struct Placement {
  // accurate
  std::size_t stones = 0, resting = 0, inside = 0;
  double mass = 0.0, mass_inside = 0.0;
  Point2 area_centroid{0.0, 0.0};
  Point2 centroid_offset{0.0, 0.0};
  double along_bias = 0.0, cross_bias = 0.0;
  std::vector<ClassPlacement> classes;  ///< ascending class index
  // sufficient
  ThicknessMap map;
  double design_area = 0.0;            ///< polygon area [m^2]
  std::size_t cells_inside = 0;        ///< map cells whose centre is inside
  std::optional<double> coverage;      ///< share of inside cells >= design thickness
  double mean_thickness_inside = 0.0;  ///< [m]
  double rock_volume = 0.0;            ///< solid volume of every stone [m^3]
  double rock_volume_inside = 0.0;     ///< resting inside [m^3]
  double rock_volume_wasted = 0.0;     ///< the rest [m^3]
  // uniform
  double thickness_cv = 0.0;            ///< std / mean over inside cells (0 when the mean is 0)
  std::optional<ThinPatch> thin_patch;  ///< only with a design thickness
};

/// The auto cell size for these stones and this map extent [m].
double auto_cell_size(const std::vector<DepositStone>& stones, double extent);

/// Throws std::invalid_argument for a spec the scene validation refuses (an area of fewer than
/// 3 points, a porosity outside [0, 1), a negative cell size).
Placement evaluate_placement(const PlacementSpec& spec, const std::vector<DepositStone>& stones);

}  // namespace riprap::analysis

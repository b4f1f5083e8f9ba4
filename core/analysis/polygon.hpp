#pragma once
// Plan polygons (the design area of a throw): inside test, area, centroid.
#include <array>
#include <vector>

namespace riprap::analysis {

using Point2 = std::array<double, 2>;  ///< (x, y) [m]
using Polygon = std::vector<Point2>;   ///< vertices in order, closed implicitly

/// Even-odd rule (ray casting along +x): inside when a ray from (x, y) crosses the polygon's
/// edges an odd number of times. A point exactly on an edge may fall either way.
bool inside(const Polygon& poly, double x, double y);
/// Enclosed area by the shoelace formula (absolute value; either orientation) [m^2].
double area(const Polygon& poly);
/// Area centroid (Bourke 1988, "Calculating the area and centroid of a polygon") [m].
Point2 centroid(const Polygon& poly);

}  // namespace riprap::analysis

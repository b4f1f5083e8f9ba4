#include "analysis/polygon.hpp"

#include <cmath>

namespace riprap::analysis {

bool inside(const Polygon& poly, double x, double y) {
  bool in = false;
  if (poly.size() < 3) return false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Point2& a = poly[i];
    const Point2& b = poly[j];
    if ((a[1] > y) != (b[1] > y) && x < (b[0] - a[0]) * (y - a[1]) / (b[1] - a[1]) + a[0]) in = !in;
  }
  return in;
}

namespace {

double signed_area(const Polygon& poly) {
  double s = 0.0;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    s += poly[j][0] * poly[i][1] - poly[i][0] * poly[j][1];
  return 0.5 * s;
}

}  // namespace

double area(const Polygon& poly) {
  return poly.size() < 3 ? 0.0 : std::abs(signed_area(poly));
}

Point2 centroid(const Polygon& poly) {
  if (poly.empty()) return {0.0, 0.0};
  const double a = poly.size() < 3 ? 0.0 : signed_area(poly);
  if (a == 0.0) {  // degenerate: mean of the vertices
    Point2 c{0.0, 0.0};
    for (const Point2& p : poly) c = {c[0] + p[0], c[1] + p[1]};
    return {c[0] / double(poly.size()), c[1] / double(poly.size())};
  }
  double cx = 0.0, cy = 0.0;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const double cross = poly[j][0] * poly[i][1] - poly[i][0] * poly[j][1];
    cx += (poly[j][0] + poly[i][0]) * cross;
    cy += (poly[j][1] + poly[i][1]) * cross;
  }
  return {cx / (6.0 * a), cy / (6.0 * a)};
}

}  // namespace riprap::analysis

#pragma once
// Crossing-trajectory effect (Csanady, G. T. 1963, "Turbulent diffusion of heavy particles in
// the atmosphere", J. Atmos. Sci. 20, 201-208, eqs. 11-12): a stone that falls through the eddies
// at a relative speed w_r leaves each eddy before the eddy decays, so the fluid velocity it sees
// decorrelates faster than along a fluid path:
//   T_par  = T_L / sqrt(1 + (beta w_r / sigma)^2)     along the relative velocity
//   T_perp = T_L / sqrt(1 + (2 beta w_r / sigma)^2)   across it (the factor 2: continuity)
// with beta = T_L sigma / L_E, so beta w_r / sigma = T_L w_r / L_E and, for w_r >> sigma,
// T_par -> L_E / w_r and T_perp -> L_E / (2 w_r): the time to cross one eddy.
// A component at angle theta to the relative velocity uses
//   T = T_L / sqrt(1 + (T_L w_r / L_E)^2 (cos^2 theta + 4 sin^2 theta)),
// which is Csanady's along (theta = 0) and across (theta = 90 deg) value; between them it is our
// interpolation (a stone's slip is within a few degrees of vertical once it has spun up, so the
// vertical component takes T_par and the horizontal ones T_perp).
#include <algorithm>
#include <cmath>

#include "common/vec3.hpp"

namespace riprap::coupling::turbulence {

/// Time scales of the three frame components (unit vectors axes[0..2]) seen by a particle with
/// relative velocity `slip` (fluid minus particle) [s].
inline Vec3 crossing_time_scales(double lagrangian_time, double eulerian_length, const Vec3& slip,
                                 const Vec3 (&axes)[3]) {
  const double w = slip.norm();
  const double r = eulerian_length > 0.0 ? lagrangian_time * w / eulerian_length : 0.0;
  Vec3 t;
  for (int j = 0; j < 3; ++j) {
    const double c = w > 0.0 ? std::clamp(slip.dot(axes[j]) / w, -1.0, 1.0) : 1.0;
    const double c2 = c * c;
    t[j] = lagrangian_time / std::sqrt(1.0 + r * r * (c2 + 4.0 * (1.0 - c2)));
  }
  return t;
}

}  // namespace riprap::coupling::turbulence

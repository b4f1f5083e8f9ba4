#include "coupling/turbulence/homogeneous.hpp"

#include <algorithm>
#include <cmath>

namespace riprap::coupling::turbulence {

HomogeneousTurbulence::HomogeneousTurbulence(const Vec3& sigma, double lagrangian_time,
                                             double eulerian_length) {
  stats_.sigma = sigma;
  stats_.lagrangian_time = lagrangian_time;
  stats_.eulerian_length =
      eulerian_length > 0.0 ? eulerian_length : sigma.maxCoeff() * lagrangian_time;
}

LocalTurbulence HomogeneousTurbulence::at(double /*height*/, double /*column*/) const {
  return stats_;
}

double taylor_variance(double sigma, double time_scale, double t) {
  const double s = t / time_scale;
  // t/T - 1 + e^{-t/T} loses all digits for small s; its series is s^2/2 - s^3/6 + s^4/24 ...
  const double f = s < 1e-3 ? s * s * (0.5 - s / 6.0 + s * s / 24.0) : s - 1.0 + std::exp(-s);
  return 2.0 * sigma * sigma * time_scale * time_scale * f;
}

}  // namespace riprap::coupling::turbulence

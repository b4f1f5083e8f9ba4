#include "coupling/turbulence/nezu_nakagawa.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coupling/turbulence/homogeneous.hpp"
#include "fluid/current.hpp"

namespace riprap::coupling::turbulence {

NezuNakagawa::NezuNakagawa(double u_star, const Vec3& coefficients)
    : u_star_(u_star), coefficients_(coefficients) {}

LocalTurbulence NezuNakagawa::at(double height, double column) const {
  LocalTurbulence s;
  if (!(column > 0.0) || !(u_star_ > 0.0)) return s;
  const double xi = std::clamp(height / column, kXiMin, kXiMax);
  s.sigma = coefficients_ * (u_star_ * std::exp(-xi));
  const double nu_t = fluid::kVonKarman * u_star_ * column * xi * (1.0 - xi);
  const double sv = s.sigma.z();
  s.lagrangian_time = sv > 0.0 ? nu_t / (sv * sv) : 0.0;
  s.eulerian_length = column * (xi < 0.6 ? std::sqrt(xi) : 0.77);
  return s;
}

double log_law_friction_velocity(double mean_speed, double depth, double bed_roughness) {
  const double z0 = bed_roughness / 30.0;
  const double a = std::log(depth / z0) - 1.0 + z0 / depth;
  return a > 0.0 ? fluid::kVonKarman * std::abs(mean_speed) / a : 0.0;
}

std::shared_ptr<const TurbulenceStatistics> make_statistics(const TurbulenceSpec& spec,
                                                            double depth, double mean_speed,
                                                            double bed_roughness) {
  switch (spec.model) {
    case TurbulenceModel::none:
      return nullptr;
    case TurbulenceModel::homogeneous:
      return std::make_shared<HomogeneousTurbulence>(spec.sigma, spec.lagrangian_time,
                                                     spec.eulerian_length);
    case TurbulenceModel::nezu_nakagawa: {
      const double u_star = spec.friction_velocity > 0.0
                                ? spec.friction_velocity
                                : log_law_friction_velocity(mean_speed, depth, bed_roughness);
      return std::make_shared<NezuNakagawa>(u_star, spec.coefficients);
    }
  }
  throw std::logic_error("unknown turbulence model");
}

}  // namespace riprap::coupling::turbulence

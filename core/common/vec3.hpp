#pragma once
// Small geometric vocabulary shared by every library: SI units, x downstream, y across, z up.
#include <Eigen/Core>

namespace riprap {

using Vec3 = Eigen::Vector3d;

inline constexpr double kPi = 3.14159265358979323846;

/// Volume of a sphere of diameter d [m^3].
inline double sphere_volume(double d) {
  return kPi * d * d * d / 6.0;
}
/// Diameter of the sphere of volume v [m].
double sphere_diameter(double volume);

}  // namespace riprap

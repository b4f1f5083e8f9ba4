#pragma once
// Prescribed current: the velocity field that stones feel in one-way coupling, and the inlet
// profile of the grid solver. Profiles (z measured from the bed, H = water depth, U = depth mean):
//   uniform  u(z) = U
//   log      u(z) = (u*/kappa) ln(z/z0) for z > z0, 0 below; z0 = k_s/30 (hydraulically rough bed,
//            Nikuradse 1933); u* chosen so that the depth mean over [0, H] equals U exactly:
//            U = (u*/kappa) (ln(H/z0) - 1 + z0/H).
//   power    u(z) = u_s (z/H)^(1/n), u_s = U (n+1)/n  (the 1/7-th power law for n = 7).
//   table    measured [z, u] pairs, linear between points, constant beyond the ends; when a
//            mean speed is also given the table's shape is scaled to that depth mean.
// The current flows along direction_deg (0 = +x) and may ramp up linearly from rest over
// ramp_time (0 = steady); the ramp makes the field unsteady so Du/Dt != 0.
#include <utility>
#include <vector>

#include "common/vec3.hpp"

namespace riprap::fluid {

enum class ProfileKind { uniform, log, power, table };

struct CurrentSpec {
  ProfileKind profile = ProfileKind::uniform;
  double mean_speed = 0.0;                       ///< depth-averaged speed U [m/s]
  bool mean_speed_given = true;                  ///< false: a table is used as measured
  double direction_deg = 0.0;                    ///< 0 = +x, 90 = +y
  double bed_roughness = 0.1;                    ///< Nikuradse k_s [m] (log)
  double exponent = 7.0;                         ///< n of u ~ z^(1/n) (power)
  std::vector<std::pair<double, double>> table;  ///< [z, u] pairs, z ascending [m, m/s]
  double ramp_time = 0.0;                        ///< [s]; 0 = steady
};

class Current {
 public:
  Current() = default;
  /// depth: water depth H [m] (z spans 0..H). Throws InputError-free std::invalid_argument only
  /// on inputs the scene validator already refuses.
  Current(const CurrentSpec& spec, double depth);

  /// Speed along the current direction at height z above the bed, steady part [m/s].
  double speed(double z) const;
  /// Velocity at point x and time t [m/s].
  Vec3 velocity(const Vec3& x, double t) const;
  /// Material derivative Du/Dt = du/dt + (u.grad)u at x, t [m/s^2]. The profiles depend on z
  /// only and have no vertical component, so the convective part vanishes and only the ramp
  /// contributes.
  Vec3 acceleration(const Vec3& x, double t) const;
  /// Depth mean of the steady speed, computed from the profile's closed form [m/s].
  double depth_mean() const;
  double friction_velocity() const { return u_star_; }  ///< log profile only, else 0
  const Vec3& direction() const { return dir_; }
  const CurrentSpec& spec() const { return spec_; }
  double depth() const { return depth_; }

 private:
  double ramp(double t) const;
  double table_speed(double z) const;
  double table_mean() const;

  CurrentSpec spec_;
  double depth_ = 1.0;
  Vec3 dir_ = Vec3::UnitX();
  double u_star_ = 0.0, z0_ = 0.0, u_surface_ = 0.0, table_scale_ = 1.0;
};

inline constexpr double kVonKarman = 0.41;

}  // namespace riprap::fluid

#pragma once
// What a stochastic model of the fluid velocity seen by a stone needs to know about the
// turbulence at a point: the standard deviation of each velocity component, the Lagrangian
// integral time scale of a fluid particle and the Eulerian integral length scale (the size of the
// eddies a falling stone cuts through, for the crossing-trajectory effect of
// crossing_trajectories.hpp). One implementation per model, each in its own file:
//   homogeneous.hpp     fixed intensities and scales (the verification channel; user-given)
//   nezu_nakagawa.hpp   open-channel profiles from the bed shear velocity (Nezu & Nakagawa 1993)
// The stochastic velocity itself (Langevin / continuous random walk) is langevin.hpp.
#include <cstdint>
#include <memory>

#include "common/vec3.hpp"

namespace riprap::coupling::turbulence {

/// Components in the current's frame: x = streamwise (along the current), y = spanwise (left of
/// it, z cross streamwise), z = vertical.
struct LocalTurbulence {
  Vec3 sigma = Vec3::Zero();     ///< r.m.s. of the streamwise, spanwise, vertical component [m/s]
  double lagrangian_time = 0.0;  ///< T_L of a fluid particle [s]
  double eulerian_length = 0.0;  ///< L_E, integral length of the eddies [m]
};

class TurbulenceStatistics {
 public:
  virtual ~TurbulenceStatistics() = default;
  /// At `height` above the local bed in a water column of depth `column` [m].
  virtual LocalTurbulence at(double height, double column) const = 0;
};

enum class TurbulenceModel : std::uint8_t { none, nezu_nakagawa, homogeneous };

/// The scene's /current/turbulence (docs/scene.md).
struct TurbulenceSpec {
  TurbulenceModel model = TurbulenceModel::none;
  /// nezu_nakagawa: D_u, D_w, D_v of sigma_i = D_i u* exp(-z/h) (streamwise, spanwise, vertical).
  Vec3 coefficients{2.30, 1.63, 1.27};
  /// nezu_nakagawa: bed shear velocity u* [m/s]; 0 = from the current (log law of its depth mean
  /// over its bed roughness).
  double friction_velocity = 0.0;
  /// homogeneous: sigma of each component [m/s], T_L [s], L_E [m] (0 = sigma_max T_L).
  Vec3 sigma = Vec3::Zero();
  double lagrangian_time = 0.0;
  double eulerian_length = 0.0;
  /// Spacing of the random walk's time grid [s]: the velocity seen is updated at k x time_step.
  double time_step = 0.01;
  bool enabled() const { return model != TurbulenceModel::none; }
};

/// The statistics of spec's model (null for none). depth: water depth H; mean_speed: depth-mean
/// current U; bed_roughness: Nikuradse k_s (for u* when the spec does not give it).
std::shared_ptr<const TurbulenceStatistics> make_statistics(const TurbulenceSpec& spec,
                                                            double depth, double mean_speed,
                                                            double bed_roughness);

}  // namespace riprap::coupling::turbulence

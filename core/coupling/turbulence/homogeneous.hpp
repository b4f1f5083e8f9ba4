#pragma once
// Homogeneous, stationary turbulence of fixed intensities and scales: the uniform turbulent
// channel in which G. I. Taylor's (1921) dispersion law holds exactly for a stationary
// Ornstein-Uhlenbeck velocity (Taylor, G. I. 1921, "Diffusion by continuous movements",
// Proc. London Math. Soc. 20, 196-212):
//   sigma_X^2(t) = 2 sigma^2 T_L^2 (t/T_L - 1 + exp(-t/T_L))
//   -> sigma^2 t^2 for t << T_L (ballistic),  -> 2 sigma^2 T_L t for t >> T_L (diffusive).
// Used by the verification tests and by scenes that give measured intensities
// ("model": "homogeneous" in /current/turbulence).
#include "coupling/turbulence/statistics.hpp"

namespace riprap::coupling::turbulence {

class HomogeneousTurbulence final : public TurbulenceStatistics {
 public:
  /// sigma: streamwise, spanwise, vertical r.m.s. [m/s]; T_L [s]; L_E [m] (0: max(sigma) T_L,
  /// i.e. Csanady's beta = T_L sigma / L_E = 1).
  HomogeneousTurbulence(const Vec3& sigma, double lagrangian_time, double eulerian_length = 0.0);
  LocalTurbulence at(double height, double column) const override;

 private:
  LocalTurbulence stats_;
};

/// Taylor's (1921) variance of the displacement after time t for a stationary velocity of
/// r.m.s. sigma and exponential autocorrelation of time scale T [m^2].
double taylor_variance(double sigma, double time_scale, double t);

}  // namespace riprap::coupling::turbulence

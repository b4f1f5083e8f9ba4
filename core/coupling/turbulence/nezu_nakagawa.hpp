#pragma once
// Open-channel turbulence from the bed shear velocity u* (Nezu, I. 1977, "Turbulent structure in
// open-channel flows", PhD thesis, Kyoto University; Nezu, I. & Nakagawa, H. 1993, "Turbulence
// in Open-Channel Flows", IAHR Monograph, Balkema, ch. 4: the semi-empirical "universal"
// functions of the intermediate region 0.1 < xi < 0.9, xi = z/h):
//   sigma_u / u* = 2.30 exp(-xi)   streamwise
//   sigma_w / u* = 1.63 exp(-xi)   spanwise
//   sigma_v / u* = 1.27 exp(-xi)   vertical (Nezu-Nakagawa call it v)
//   nu_t = kappa u* h xi (1 - xi)  (log law + linear shear stress: the parabolic eddy viscosity)
//   L_x / h = xi^(1/2) for xi < 0.6, 0.77 above (streamwise integral macroscale)
// The Lagrangian time scale is the one that makes the random walk diffuse vertically with the
// eddy viscosity (Taylor 1921: K = sigma^2 T_L, turbulent Schmidt number 1):
//   T_L = nu_t / sigma_v^2,  about 0.17 h/u* at mid-depth (26 s for h = 15 m, u* = 0.1 m/s),
// used for all three components. Outside the intermediate region the values at its edges
// (xi = 0.1, 0.9) are used: the exponential laws are not meant for the wall and free-surface
// layers, and nu_t -> 0 there would make T_L vanish. u* comes from the current: the rough-bed
// log law of the same depth mean U over its bed roughness k_s (Nikuradse 1933; Keulegan 1938),
//   U = (u*/kappa) (ln(h/z0) - 1 + z0/h),  z0 = k_s/30
// (0.111 m/s for U = 2 m/s, h = 15 m, k_s = 0.1 m), unless the scene gives it.
// Left out: the well-mixed drift correction d(sigma_v^2)/dz T_L of inhomogeneous turbulence
// (Legg & Raupach 1982): for h = 15 m, u* = 0.11 m/s it is below 5 mm/s against the stones'
// settling speeds of 1-3 m/s (0.2-0.5 %), so it cannot move a landing point measurably.
#include "coupling/turbulence/statistics.hpp"

namespace riprap::coupling::turbulence {

class NezuNakagawa final : public TurbulenceStatistics {
 public:
  /// u_star: bed shear velocity [m/s]; coefficients D_u, D_w, D_v (streamwise, spanwise,
  /// vertical).
  NezuNakagawa(double u_star, const Vec3& coefficients = Vec3(2.30, 1.63, 1.27));
  LocalTurbulence at(double height, double column) const override;
  double friction_velocity() const { return u_star_; }

  static constexpr double kXiMin = 0.1, kXiMax = 0.9;  ///< intermediate region

 private:
  double u_star_;
  Vec3 coefficients_;
};

/// u* of the rough-bed log law with depth mean U over depth h and roughness k_s [m/s].
double log_law_friction_velocity(double mean_speed, double depth, double bed_roughness);

}  // namespace riprap::coupling::turbulence

// Verification against closed forms and published data:
//  - Taylor-Green vortex (Taylor & Green 1937): on [0, pi]^2 with free-slip walls,
//    u = sin x cos y e^{-2 nu t}, v = -cos x sin y e^{-2 nu t} is an exact solution (the walls
//    are symmetry lines of the periodic vortex array). Observed order of the velocity error
//    under grid refinement must be >= 1.8.
//  - Lid-driven cavity, Re = 100, against Ghia, Ghia & Shin (1982), J. Comput. Phys. 48:387,
//    Table I (u on the vertical centreline) and Table II (v on the horizontal centreline).
// Both check the discrete divergence after every step.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid_cases.hpp"

namespace riprap::fluid {
namespace {

// RMS error of the x-velocity faces against the exact vortex at the solver's time.
double tgv_error(int n, double nu, double t_end, double* max_cont) {
  FluidSpec s = test::box_spec(kPi, kPi, kPi / n, kPi / n, nu);
  s.time.fixed_dt = 0.004;
  s.model = CouplingModel::B;
  FluidSolver fs(s);
  fs.set_velocity([](const Vec3& x) {
    return Vec3(std::sin(x.x()) * std::cos(x.y()), -std::cos(x.x()) * std::sin(x.y()), 0.0);
  });
  *max_cont = 0.0;
  while (fs.time() < t_end - 1e-9) {
    const StepStats st = fs.step(std::min(0.004, t_end - fs.time()));
    *max_cont = std::max(*max_cont, st.continuity_residual);
  }
  const double decay = std::exp(-2.0 * nu * fs.time());
  double e2 = 0.0;
  int count = 0;
  const Grid& g = fs.grid();
  for (int j = 0; j < g.n[1]; ++j)
    for (int i = 0; i <= g.n[0]; ++i) {
      const Vec3 x = g.node(0, i, j, 0);
      const double ue = std::sin(x.x()) * std::cos(x.y()) * decay;
      e2 += std::pow(fs.face_velocity(0, i, j, 0) - ue, 2);
      ++count;
    }
  return std::sqrt(e2 / count);
}

TEST(FluidVerification, TaylorGreenSpatialOrder) {
  const double nu = 0.01, t_end = 1.0;
  double cont[3];
  const double e16 = tgv_error(16, nu, t_end, &cont[0]);
  const double e32 = tgv_error(32, nu, t_end, &cont[1]);
  const double e64 = tgv_error(64, nu, t_end, &cont[2]);
  const double p1 = std::log2(e16 / e32), p2 = std::log2(e32 / e64);
  RecordProperty("tgv_errors",
                 std::to_string(e16) + " " + std::to_string(e32) + " " + std::to_string(e64));
  std::printf("TGV rms u error: %.3e %.3e %.3e, observed order %.2f %.2f\n", e16, e32, e64, p1, p2);
  EXPECT_GE(p1, 1.8);
  EXPECT_GE(p2, 1.8);
  for (double c : cont) EXPECT_LE(c, 1e-6) << "continuity residual after a step";
}

// Ghia et al. (1982) Table I, Re = 100: (y, u) on x = 0.5.
constexpr double kGhiaY[17] = {1.0000, 0.9766, 0.9688, 0.9609, 0.9531, 0.8516,
                               0.7344, 0.6172, 0.5000, 0.4531, 0.2813, 0.1719,
                               0.1016, 0.0703, 0.0625, 0.0547, 0.0000};
constexpr double kGhiaU[17] = {1.00000,  0.84123,  0.78871,  0.73722,  0.68717,  0.23151,
                               0.00332,  -0.13641, -0.20581, -0.21090, -0.15662, -0.10150,
                               -0.06434, -0.04775, -0.04192, -0.03717, 0.00000};
// Table II, Re = 100: (x, v) on y = 0.5.
constexpr double kGhiaX[17] = {1.0000, 0.9688, 0.9609, 0.9531, 0.9453, 0.9063,
                               0.8594, 0.8047, 0.5000, 0.2344, 0.2266, 0.1563,
                               0.0938, 0.0781, 0.0703, 0.0625, 0.0000};
constexpr double kGhiaV[17] = {0.00000,  -0.05906, -0.07391, -0.08864, -0.10313, -0.16914,
                               -0.22445, -0.24533, 0.05454,  0.17527,  0.17507,  0.16077,
                               0.12317,  0.10890,  0.10091,  0.09233,  0.00000};

TEST(FluidVerification, LidDrivenCavityRe100Ghia) {
  // Cavity in the x-z plane (lid at z = 1 moving along +x), one cell thick in y.
  const int n = 64;
  FluidSpec s = test::box_spec(1.0, 1.0 / n, 1.0, 1.0 / n, 0.01);  // Re = U L / nu = 100
  for (int f : {0, 1, 4, 5}) s.boundary.face[f] = FaceBc{BcType::no_slip};
  s.boundary.face[5].wall_velocity = Vec3(1.0, 0.0, 0.0);
  s.time.cfl_target = 0.9;
  FluidSolver fs(s);
  double max_cont = 0.0, change = 1.0;
  std::vector<double> prev;
  while (fs.time() < 30.0 && change > 1e-6) {
    prev = fs.fields().u[0];
    const StepStats st = fs.step();
    max_cont = std::max(max_cont, st.continuity_residual);
    change = 0.0;
    for (std::size_t q = 0; q < prev.size(); ++q)
      change = std::max(change, std::abs(fs.fields().u[0][q] - prev[q]) / st.dt);
  }
  EXPECT_LE(max_cont, 1e-6);
  const double y = 0.5 / n;
  double worst = 0.0;
  for (int m = 0; m < 17; ++m) {
    const double u = fs.velocity(Vec3(0.5, y, kGhiaY[m])).x();
    const double v = fs.velocity(Vec3(kGhiaX[m], y, 0.5)).z();
    EXPECT_NEAR(u, kGhiaU[m], 0.02) << "u at z = " << kGhiaY[m];
    EXPECT_NEAR(v, kGhiaV[m], 0.02) << "w at x = " << kGhiaX[m];
    worst = std::max({worst, std::abs(u - kGhiaU[m]), std::abs(v - kGhiaV[m])});
  }
  std::printf("cavity Re 100, %d^2: t = %.2f, max |u - Ghia| = %.4f U_lid\n", n, fs.time(), worst);
}

}  // namespace
}  // namespace riprap::fluid

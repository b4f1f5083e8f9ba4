// Deposit height reference (dem_model.hpp, DemState::support_height): a landed stone's height
// above the surface it rests on, the bed or the landed stones under it, not above the original
// bed. A constructed stack: three 0.3 m stones touching in a triangle on the bed, a fourth on
// top in their pocket. Geometry gives the outside numbers: the bottom stones' centres are r
// above the bed; the top one's centre is r + d sqrt(2/3) above the bed but only
// r cos(theta) = r sqrt(2/3) above its three contact points (cos theta = sqrt(2/3) for a sphere
// on three equal touching spheres).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dem_test_util.hpp"

namespace riprap::dem::test {
namespace {

constexpr double kG = 9.81, kD = 0.3, kR = 0.5 * kD;

TEST(DepositReference, StackedStoneIsMeasuredFromTheStonesUnderIt) {
  Particles p;
  const double c = kD / std::sqrt(3.0);  // circumradius of the base triangle (side d)
  for (int k = 0; k < 3; ++k) {
    const double a = 2.0 * kPi * k / 3.0;
    p.add_sphere(k, 0, Vec3(c * std::cos(a), c * std::sin(a), kR), kD, 2650);
  }
  const double z_top = kR + kD * std::sqrt(2.0 / 3.0);
  p.add_sphere(3, 0, Vec3(0, 0, z_top), kD, 2650);
  p.add_sphere(4, 0, Vec3(5, 0, 3.0), kD, 2650);  // in the air, far away: rests on nothing
  DemSpec s;
  // Friction and rolling resistance that hold a pyramid of spheres: the top pushes each base
  // stone out with W/3 tan(35.3 deg) = 0.24 W against its bed load 4/3 W (needs mu, mu_r > 0.18).
  s.stone_stone = {0.3, 0.5, false, false, RollingEpsd{0.5, 0.5, true}};
  s.stone_bed = s.stone_stone;
  const DemModel m = make_dem_model(s, p);
  DemState st;
  for (int k = 0; k < 20; ++k) advance(m, st, p, 0.025, gravity_loads(p, Vec3(0, 0, -kG)));
  p.active[4] = 0;
  for (int k = 0; k < 20; ++k) advance(m, st, p, 0.025, gravity_loads(p, Vec3(0, 0, -kG)));
  for (std::size_t i = 0; i < 4; ++i) {
    std::printf("stone %zu: z %.5f m, landed at %.4f s, support height %.5f m\n", i, p.x[i].z(),
                st.landing_time[i], st.support_height[i]);
    ASSERT_TRUE(std::isfinite(st.landing_time[i])) << i;
  }
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(st.support_height[i], kR, 1e-3 * kR) << i;
  // The top stone stays in its pocket (the stack holds) ...
  EXPECT_NEAR(p.x[3].z(), z_top, 2e-3 * kD);
  EXPECT_LT(std::hypot(p.x[3].x(), p.x[3].y()), 1e-3 * kD);
  // ... and its reference is the pocket, not the original bed 0.395 m below its centre.
  EXPECT_NEAR(st.support_height[3], kR * std::sqrt(2.0 / 3.0), 5e-3 * kR);
  // A stone in free flight has no support.
  EXPECT_TRUE(std::isnan(st.support_height[4]));
  EXPECT_TRUE(std::isnan(st.landing_time[4]));
}

}  // namespace
}  // namespace riprap::dem::test

// Prescribed current profiles: the depth mean of each profile, computed here by independent
// numerical quadrature, equals the input mean speed; the log profile obeys the law of the wall.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid/current.hpp"

namespace riprap::fluid {
namespace {

// Composite Simpson over [0, H] on a graded grid (fine near the bed where log/power are steep).
double quadrature_mean(const Current& c, double H) {
  const int n = 200000;  // even
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    const double z = H * s * s;  // z = H s^2, dz = 2 H s ds
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += w * c.speed(z) * 2.0 * H * s;
  }
  return sum / (3.0 * n) / H;
}

TEST(Current, LogProfileDepthMeanEqualsInput) {
  for (double ks : {0.01, 0.1, 0.5}) {
    for (double H : {2.0, 15.0}) {
      CurrentSpec spec;
      spec.profile = ProfileKind::log;
      spec.mean_speed = 1.7;
      spec.bed_roughness = ks;
      const Current c(spec, H);
      EXPECT_NEAR(quadrature_mean(c, H), 1.7, 1e-6) << "k_s " << ks << " H " << H;
      EXPECT_NEAR(c.depth_mean(), 1.7, 1e-12);
      // Law of the wall for a rough bed: u = u*/kappa ln(30 z / k_s) (Nikuradse).
      const double z = 0.3 * H;
      EXPECT_NEAR(c.speed(z), c.friction_velocity() / 0.41 * std::log(30.0 * z / ks), 1e-12);
    }
  }
}

TEST(Current, PowerAndUniformDepthMeans) {
  CurrentSpec spec;
  spec.profile = ProfileKind::power;
  spec.mean_speed = 2.0;
  spec.exponent = 7.0;
  const Current p(spec, 10.0);
  EXPECT_NEAR(quadrature_mean(p, 10.0), 2.0, 1e-5);
  EXPECT_NEAR(p.speed(10.0), 2.0 * 8.0 / 7.0, 1e-12);  // u_s = U (n+1)/n
  spec.profile = ProfileKind::uniform;
  EXPECT_NEAR(quadrature_mean(Current(spec, 10.0), 10.0), 2.0, 1e-9);
}

TEST(Current, TableAsMeasuredAndScaled) {
  CurrentSpec spec;
  spec.profile = ProfileKind::table;
  spec.table = {{1.0, 1.0}, {5.0, 2.0}, {9.0, 2.4}};
  spec.mean_speed_given = false;
  const Current raw(spec, 10.0);
  EXPECT_NEAR(raw.speed(3.0), 1.5, 1e-12);  // linear between points
  EXPECT_NEAR(raw.speed(0.2), 1.0, 1e-12);  // clamped below
  EXPECT_NEAR(raw.speed(9.9), 2.4, 1e-12);  // clamped above
  EXPECT_NEAR(raw.depth_mean(), quadrature_mean(raw, 10.0), 1e-6);
  spec.mean_speed_given = true;
  spec.mean_speed = 1.2;
  EXPECT_NEAR(quadrature_mean(Current(spec, 10.0), 10.0), 1.2, 1e-6);
}

TEST(Current, DirectionAndRampAcceleration) {
  CurrentSpec spec;
  spec.mean_speed = 1.0;
  spec.direction_deg = 90.0;
  spec.ramp_time = 4.0;
  const Current c(spec, 10.0);
  const Vec3 x(0, 0, 5);
  EXPECT_NEAR(c.velocity(x, 10.0).y(), 1.0, 1e-12);
  EXPECT_NEAR(c.velocity(x, 10.0).x(), 0.0, 1e-12);
  // Du/Dt equals the finite difference of u in time (profiles have no convective part).
  const double h = 1e-5;
  const Vec3 fd = (c.velocity(x, 2.0 + h) - c.velocity(x, 2.0 - h)) / (2 * h);
  EXPECT_NEAR((c.acceleration(x, 2.0) - fd).norm(), 0.0, 1e-8);
  EXPECT_EQ(c.acceleration(x, 5.0).norm(), 0.0);
}

}  // namespace
}  // namespace riprap::fluid

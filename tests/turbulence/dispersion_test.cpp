// Verification of the turbulent dispersion model (core/coupling/turbulence) against closed
// forms from outside the code:
//  - Taylor (1921): tracers in stationary homogeneous turbulence spread as
//    sigma_X^2 = 2 sigma^2 T_L^2 (t/T_L - 1 + e^{-t/T_L}): ballistic sigma^2 t^2 for t << T_L,
//    diffusive 2 sigma^2 T_L t for t >> T_L;
//  - Csanady (1963): a particle falling through the eddies at w_r sees time scales
//    T_L / sqrt(1 + (beta w_r/sigma)^2) along and T_L / sqrt(1 + (2 beta w_r/sigma)^2) across
//    its fall, so its long-time diffusivity shrinks with the settling speed;
//  - Nezu & Nakagawa (1993): k/u*^2 = 4.78 exp(-2 xi), the depth mean of sigma_u,
//    T_L = 0.17 h/u* at mid-depth (from nu_t = kappa u* h xi (1 - xi)).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/archive.hpp"
#include "coupling/turbulence/crossing_trajectories.hpp"
#include "coupling/turbulence/homogeneous.hpp"
#include "coupling/turbulence/langevin.hpp"
#include "coupling/turbulence/nezu_nakagawa.hpp"

namespace riprap::coupling::turbulence {
namespace {

struct Spread {
  std::vector<double> time, var_h, var_v;  // horizontal (x and y pooled) and vertical variance
};

// n walkers that move with u' (plus a fixed fall speed w: slip (0, 0, w) for the crossing
// trajectories), recorded at the given grid steps. Positions integrate the held value exactly:
// X(t_k) = sum u'_j dt.
Spread disperse(const StochasticVelocity& proto, int n, double fall, const std::vector<int>& at) {
  StochasticVelocity walk = proto;
  std::vector<std::int64_t> ids(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) ids[static_cast<std::size_t>(i)] = i;
  walk.resize(ids);
  std::vector<Vec3> x(static_cast<std::size_t>(n), Vec3::Zero());
  Spread s;
  const double dt = walk.time_step();
  const Vec3 slip(0.0, 0.0, fall);
  int step = 0;
  for (const int k_at : at) {
    for (; step < k_at; ++step) {
      for (std::size_t i = 0; i < x.size(); ++i) {
        walk.advance_to(i, step * dt, 5.0, 10.0, slip);
        x[i] += dt * walk.fluctuation(i, 5.0, 10.0);
      }
    }
    double sh = 0.0, sv = 0.0;
    Vec3 mean = Vec3::Zero();
    for (const Vec3& p : x) mean += p / static_cast<double>(n);
    for (const Vec3& p : x) {
      const Vec3 d = p - mean;
      sh += d.x() * d.x() + d.y() * d.y();
      sv += d.z() * d.z();
    }
    s.time.push_back(k_at * dt);
    s.var_h.push_back(sh / (2.0 * (n - 1)));
    s.var_v.push_back(sv / (n - 1));
  }
  return s;
}

constexpr double kSigma = 0.1, kTL = 1.0, kDt = 0.01;  // dt = T_L / 100

TEST(TaylorDispersion, TracersSpreadBallisticallyThenDiffusively) {
  const auto stats = std::make_shared<HomogeneousTurbulence>(Vec3::Constant(kSigma), kTL);
  const StochasticVelocity proto(stats, 7, 0.0, kDt);
  const std::vector<int> at{2, 5, 50, 100, 300, 1000, 2000, 3000};
  const Spread s = disperse(proto, 6000, 0.0, at);
  for (std::size_t j = 0; j < at.size(); ++j) {
    const double t = s.time[j];
    const double exact = taylor_variance(kSigma, kTL, t);
    EXPECT_NEAR(s.var_h[j] / exact, 1.0, 0.05) << "t = " << t;
    EXPECT_NEAR(s.var_v[j] / exact, 1.0, 0.05) << "t = " << t;
    if (t <= 0.05 * kTL) {  // ballistic: sigma^2 t^2
      EXPECT_NEAR(s.var_h[j] / (kSigma * kSigma * t * t), 1.0, 0.05) << "t = " << t;
    }
  }
  // Diffusive: the slope between t = 10 and 30 T_L is 2 sigma^2 T_L.
  const double slope = (s.var_h[7] - s.var_h[5]) / (s.time[7] - s.time[5]);
  EXPECT_NEAR(slope / (2.0 * kSigma * kSigma * kTL), 1.0, 0.05);
  RecordProperty("taylor_slope_ratio", std::to_string(slope / (2.0 * kSigma * kSigma * kTL)));
}

TEST(CrossingTrajectories, SpreadShrinksWithFallSpeedAsCsanadySays) {
  const double le = kSigma * kTL;  // beta = 1
  const auto stats = std::make_shared<HomogeneousTurbulence>(Vec3::Constant(kSigma), kTL, le);
  const StochasticVelocity proto(stats, 11, 0.0, kDt);
  double last = 1e300;
  for (const double w_over_sigma : {0.0, 1.0, 3.0}) {
    const double w = w_over_sigma * kSigma;
    const Spread s = disperse(proto, 4000, w, {1000, 2500});
    const double slope_h = (s.var_h[1] - s.var_h[0]) / (s.time[1] - s.time[0]);
    const double slope_v = (s.var_v[1] - s.var_v[0]) / (s.time[1] - s.time[0]);
    const double b = kTL * w / le;  // beta w_r / sigma
    const double t_perp = kTL / std::sqrt(1.0 + 4.0 * b * b);
    const double t_par = kTL / std::sqrt(1.0 + b * b);
    EXPECT_NEAR(slope_h / (2.0 * kSigma * kSigma * t_perp), 1.0, 0.05)
        << "w/sigma " << w_over_sigma;
    EXPECT_NEAR(slope_v / (2.0 * kSigma * kSigma * t_par), 1.0, 0.05) << "w/sigma " << w_over_sigma;
    EXPECT_LT(slope_h, last);
    last = slope_h;
  }
}

TEST(CrossingTrajectories, LimitsAreTheEddyCrossingTimes) {
  const Vec3 axes[3] = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  const Vec3 t = crossing_time_scales(200.0, 8.0, Vec3(0.0, 0.0, -2.0), axes);
  EXPECT_NEAR(t.z(), 8.0 / 2.0, 0.01);          // L_E / w_r
  EXPECT_NEAR(t.x(), 8.0 / (2.0 * 2.0), 0.01);  // L_E / (2 w_r)
  EXPECT_DOUBLE_EQ(t.y(), t.x());
  const Vec3 still = crossing_time_scales(200.0, 8.0, Vec3::Zero(), axes);
  EXPECT_DOUBLE_EQ(still.x(), 200.0);
}

TEST(NezuNakagawa, ProfilesMatchThePublishedLaws) {
  const double u_star = 0.1, h = 15.0;
  const NezuNakagawa nn(u_star);
  for (const double xi : {0.2, 0.5, 0.8}) {
    const LocalTurbulence s = nn.at(xi * h, h);
    const double k = 0.5 * s.sigma.squaredNorm();
    EXPECT_NEAR(k / (u_star * u_star), 4.78 * std::exp(-2.0 * xi), 0.01);
    EXPECT_NEAR(s.sigma.x() / u_star, 2.30 * std::exp(-xi), 1e-12);
  }
  // Depth mean of sigma_u over the intermediate region's laws: 2.30 (1 - 1/e) u* (0.16 m/s at
  // U = 2 m/s over h = 15 m, k_s = 0.1 m).
  const double us = log_law_friction_velocity(2.0, 15.0, 0.1);
  EXPECT_NEAR(us, 0.111, 0.001);
  EXPECT_NEAR(2.30 * (1.0 - std::exp(-1.0)) * us, 0.16, 0.005);
  // T_L = nu_t / sigma_v^2 = 0.41 * 0.25 / (1.27^2 e^-1) h/u* = 0.173 h/u* at mid-depth.
  EXPECT_NEAR(nn.at(0.5 * h, h).lagrangian_time * u_star / h, 0.173, 0.001);
  EXPECT_NEAR(nn.at(0.9 * h, h).eulerian_length, 0.77 * h, 1e-12);
  // Outside the intermediate region the edge values hold.
  EXPECT_EQ(nn.at(0.0, h).sigma, nn.at(0.1 * h, h).sigma);
}

TEST(StochasticVelocity, ReproducibleAndBitIdenticalOnResume) {
  const auto stats = std::make_shared<NezuNakagawa>(0.1);
  StochasticVelocity a(stats, 3, 30.0, 0.01), b(stats, 3, 30.0, 0.01);
  a.resize({4, 9});
  b.resize({4, 9});
  auto run = [](StochasticVelocity& w, int k0, int k1) {
    for (int k = k0; k < k1; ++k)
      for (std::size_t i = 0; i < 2; ++i) w.advance_to(i, k * 0.01, 7.0, 15.0, {0.1, 0.0, -2.0});
  };
  run(a, 0, 500);
  run(b, 0, 200);
  ArchiveWriter out;
  b.save(out);
  StochasticVelocity c(stats, 3, 30.0, 0.01);
  c.resize({4, 9});
  ArchiveReader in(out.bytes());
  c.restore(in);
  run(c, 200, 500);
  for (std::size_t i = 0; i < 2; ++i) {
    const Vec3 fa = a.fluctuation(i, 7.0, 15.0), fc = c.fluctuation(i, 7.0, 15.0);
    EXPECT_EQ(fa, fc);  // bit-identical
    EXPECT_GT(fa.norm(), 0.0);
  }
  EXPECT_NE(a.fluctuation(0, 7.0, 15.0), a.fluctuation(1, 7.0, 15.0));  // stones independent
  // Another seed, other draws.
  EXPECT_NE(StochasticVelocity::normals(3, 4, 10), StochasticVelocity::normals(4, 4, 10));
  // A walker restored into another scene's stones is refused.
  StochasticVelocity d(stats, 3, 30.0, 0.01);
  d.resize({4, 8});
  ArchiveReader in2(out.bytes());
  EXPECT_THROW(d.restore(in2), CheckpointError);
}

TEST(StochasticVelocity, DrawsAreStandardNormal) {
  double m = 0.0, v = 0.0;
  const int n = 30000;
  for (int k = 0; k < n; ++k) {
    const double x = StochasticVelocity::normals(1, 0, k).x();
    m += x / n;
    v += x * x / n;
  }
  EXPECT_NEAR(m, 0.0, 4.0 / std::sqrt(n));
  EXPECT_NEAR(v, 1.0, 4.0 * std::sqrt(2.0 / n));
}

}  // namespace
}  // namespace riprap::coupling::turbulence

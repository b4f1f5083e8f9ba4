// Crushed stones (docs/dem.md, "Crushed stones"): a stone squeezed between two bodies breaks when
// the elastic energy of its two Hertz contacts reaches the strain energy it holds at its
// compressive strength, V sigma_c^2 / (2 E). Outside numbers: Hertz for a sphere on a plane
// (Johnson 1985, eq. 4.23), P = (4/3) E* sqrt(R) delta^(3/2), stored energy (2/5) P delta per
// contact; the test finds the crushing load from these by bisection, not from the code's formula.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/error.hpp"
#include "dem_test_util.hpp"

namespace riprap::dem::test {
namespace {

constexpr double kRho = 2650.0, kSigma = 150e6, kE = 5e10, kNu = 0.45;

// Load P on a sphere of radius r between two flat rock surfaces at which its contacts store
// V sigma_c^2 / (2 E): bisection on the energy balance.
double crushing_load(double r) {
  const double e_star = kE / (2.0 * (1.0 - kNu * kNu));
  const double want = 4.0 / 3.0 * kPi * r * r * r * kSigma * kSigma / (2.0 * kE);
  const auto energy = [&](double p) {
    const double delta = std::pow(3.0 * p / (4.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
    return 2.0 * 0.4 * p * delta;
  };
  double lo = 0.0, hi = 1e12;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (energy(mid) < want ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

DemSpec rock_spec() {
  DemSpec s;
  s.stone = {kE, kNu};
  s.bed_material = s.stone;
  s.stone_stone = {0.3, 0.5, false, false, RollingEpsd{1.0, 0.5, true}};
  s.stone_bed = s.stone_stone;
  s.crush_strength = kSigma;
  return s;
}

// A 0.1 m stone on the bed under a 1 m stone centred above it, pressed down by a force that
// grows slowly (quasi-static: 0.1 MN/s against a contact period of about 20 ms). The stone breaks
// when the load reaches the crushing load, and the big stone then comes down onto the bed.
TEST(Crushing, SqueezedStoneBreaksAtTheLoadWhereItsContactsHoldItsStrainEnergy) {
  const double r = 0.05, big = 0.5, rate = 1e5;
  Particles p;
  p.add_sphere(0, 0, Vec3(0, 0, r), 2 * r, kRho);
  p.add_sphere(1, 0, Vec3(0, 0, 2 * r + big), 2 * big, kRho);
  const DemModel m = make_dem_model(rock_spec(), p);
  const double pc = crushing_load(r);
  EXPECT_NEAR(m.crush_coeff * r * r, pc, 1e-9 * pc);  // the code's closed form
  DemState st;
  const auto press = [&](std::size_t i, const Vec3&, const Vec3&, double t) {
    ParticleLoad l;
    if (i == 1) l.force = Vec3(0, 0, -rate * t);
    return l;
  };
  double t_crush = -1.0;
  std::size_t crushed = 0;
  for (int k = 0; k < 4000 && t_crush < 0.0; ++k) {
    crushed += advance(m, st, p, 1e-3, press).crushed;
    if (st.crushed[0]) t_crush = st.t;
  }
  ASSERT_GT(t_crush, 0.0) << "not crushed at a load of " << rate * st.t << " N";
  std::printf("crushing load %.1f kN (energy balance %.1f kN), at overlap / r %.4f\n",
              rate * t_crush / 1e3, pc / 1e3, (r - p.x[0].z()) / r);
  // Located within one call (1 ms = 100 N) and the quasi-static lag of the contacts.
  EXPECT_NEAR(rate * t_crush, pc, 0.01 * pc);
  EXPECT_EQ(crushed, 1u);
  EXPECT_EQ(st.crushed[1], 0);
  // Frozen where it broke, landed there, out of the contacts: the big stone falls on the bed.
  const Vec3 x0 = p.x[0];
  for (int k = 0; k < 300; ++k) advance(m, st, p, 1e-3, press);
  EXPECT_EQ(p.x[0], x0);
  EXPECT_EQ(p.v[0].norm(), 0.0);
  EXPECT_TRUE(std::isfinite(st.landing_time[0]));
  EXPECT_NEAR(p.x[1].z(), big, 0.01 * big);
}

// The stress case (tests/stress, mixed sizes): a 2 m stone lands on a 0.1 m stone lying on the
// bed. Without crushing the small stone's Hertz overlap runs far past the guard (0.05 r); with
// it, the stone breaks and the boulder comes to rest on the bed.
TEST(Crushing, BoulderLandingOnAPebbleCrushesItInsteadOfTrippingTheOverlapGuard) {
  const double r = 0.05, big = 1.0;
  const auto setup = [&](Particles& p) {
    p.add_sphere(0, 0, Vec3(0, 0, r), 2 * r, kRho);
    p.add_sphere(1, 0, Vec3(0.0, 0, 2 * r + big + 0.01), 2 * big, kRho);
    p.v[1] = Vec3(0, 0, -0.6);  // the measured landing speed in the stress scene
  };
  const Vec3 g(0, 0, -9.81);
  {
    Particles p;
    setup(p);
    DemSpec s = rock_spec();
    s.crush_strength = 0.0;  // never crush: the guard stops the run, naming what tripped
    const DemModel m = make_dem_model(s, p);
    DemState st;
    try {
      for (int k = 0; k < 200; ++k) advance(m, st, p, 1e-3, gravity_loads(p, g));
      ADD_FAILURE() << "no guard: overlap with the bed " << r - p.x[0].z() << " m";
    } catch (const NumericalError& e) {
      EXPECT_NE(std::string(e.what()).find("overlap"), std::string::npos) << e.what();
    }
  }
  Particles p;
  setup(p);
  const DemModel m = make_dem_model(rock_spec(), p);
  DemState st;
  for (int k = 0; k < 1000; ++k) advance(m, st, p, 1e-3, gravity_loads(p, g));
  EXPECT_EQ(st.crushed[0], 1);
  EXPECT_EQ(st.crushed[1], 0);
  EXPECT_GT(p.x[0].z(), 0.95 * r);  // never pushed through the bed
  EXPECT_NEAR(p.x[1].z(), big, 0.01 * big);
  EXPECT_LT(p.v[1].norm(), 0.05);
}

// A one-sided load never crushes: two 0.1 m stones colliding head-on at 10 m/s, and one hitting
// the bed at 10 m/s (each has a single contact, the squeeze is zero).
TEST(Crushing, SingleImpactsDoNotCrush) {
  Particles p;
  p.add_sphere(0, 0, Vec3(0, 0, 5), 0.1, kRho);
  p.add_sphere(1, 0, Vec3(0.1001, 0, 5), 0.1, kRho);
  p.add_sphere(2, 0, Vec3(3, 0, 0.0501), 0.1, kRho);
  p.v[0] = Vec3(5, 0, 0);
  p.v[1] = Vec3(-5, 0, 0);
  p.v[2] = Vec3(0, 0, -10);
  const DemModel m = make_dem_model(rock_spec(), p);
  DemState st;
  const auto zero = [](std::size_t, const Vec3&, const Vec3&, double) { return ParticleLoad{}; };
  std::size_t crushed = 0;
  for (int k = 0; k < 20; ++k) crushed += advance(m, st, p, 1e-4, zero).crushed;
  EXPECT_EQ(crushed, 0u);
  EXPECT_LT(p.v[0].x(), 0.0);  // they rebounded
  EXPECT_GT(p.v[2].z(), 0.0);
}

}  // namespace
}  // namespace riprap::dem::test

// Sleeping of resting stones (dem/advance.hpp, "Sleeping"): a stone at rest on the bed falls
// asleep and costs no steps, stays put, wakes when hit or when its load changes, and the outcome
// of a collision with a sleeper matches the run in which nobody sleeps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "dem_test_util.hpp"

namespace riprap::dem::test {
namespace {

constexpr double kG = 9.81, kD = 0.2;

/// Two rock spheres on a flat bed, frictionless (a clean one-dimensional collision), dry.
struct Pair {
  Particles p;
  DemModel m;
  DemState st;
  explicit Pair(bool sleep) {
    p.add_sphere(0, 0, Vec3(0, 0, 0.5 * kD), kD, 2650);     // target, at rest on the bed
    p.add_sphere(1, 0, Vec3(-0.6, 0, 0.5 * kD), kD, 2650);  // striker, released later
    p.active[1] = 0;
    DemSpec s;
    s.stone_stone = {0.5, 0.0, false, false, RollingNone{}};
    s.stone_bed = s.stone_stone;
    s.sleep.enabled = sleep;
    s.sleep.rest_speed.assign(2, 0.01 * std::sqrt(kG * kD));  // 1 % of sqrt(g d), as the CLI
    m = make_dem_model(s, p);
  }
  AdvanceStats step(double dt) { return advance(m, st, p, dt, gravity_loads(p, Vec3(0, 0, -kG))); }
};

TEST(Sleep, RestingStoneSleepsStaysAndWakesWhenHit) {
  Pair a(true), b(false);
  // Settle the target (it starts at zero overlap): within T_r = 2 m v_r / (0.05 m g) = 0.06 s
  // of coming to rest it sleeps, and then takes no contact steps.
  std::size_t asleep = 0;
  for (int k = 0; k < 20; ++k) {
    asleep = a.step(0.05).sleeping;
    b.step(0.05);
  }
  ASSERT_EQ(asleep, 1u);
  const Vec3 rest = a.p.x[0];
  const AdvanceStats idle = a.step(0.05);
  EXPECT_EQ(idle.contact_substeps, 0);
  EXPECT_EQ(a.p.x[0], rest);
  EXPECT_NEAR(rest.z(), b.p.x[0].z(), 1e-9);  // same static overlap as the stone kept awake
  // Strike: 1 m/s head-on. Equal masses, e = 0.5: the target leaves at (1 + e)/2 = 0.75 m/s.
  for (Pair* r : {&a, &b}) {
    r->p.active[1] = 1;
    r->p.v[1] = Vec3(1.0, 0, 0);
  }
  std::size_t wakes = 0;
  for (int k = 0; k < 12; ++k) {  // they meet after 0.4 s
    wakes += a.step(0.05).wakes;
    b.step(0.05);
  }
  std::printf("hit: target v %.5f (awake run %.5f), striker v %.5f (%.5f), wakes %zu\n",
              a.p.v[0].x(), b.p.v[0].x(), a.p.v[1].x(), b.p.v[1].x(), wakes);
  EXPECT_GE(wakes, 1u);
  EXPECT_NEAR(a.p.v[0].x(), b.p.v[0].x(), 1e-3);  // within 0.1 % of the impact speed
  EXPECT_NEAR(a.p.v[1].x(), b.p.v[1].x(), 1e-3);
  // The sleeper is a fixed obstacle until the substep after the first touch: the momentum it
  // does not receive then is bounded by one substep's impulse.
  EXPECT_NEAR(a.p.v[0].x() + a.p.v[1].x(), 1.0, 1e-3);
  EXPECT_NEAR(a.p.v[0].x(), 0.75, 0.02);
  EXPECT_NEAR(a.p.x[0].x(), b.p.x[0].x(), 2e-3);
}

TEST(Sleep, LoadChangeWakesASleeper) {
  // Asleep on a frictionless bed, the stone is pushed sideways by a load that switches on at
  // t = 1 s (5 % of its weight is the wake threshold; the push is 20 %): it wakes and slides.
  Pair a(true);
  const double w = a.p.mass[0] * kG;
  const auto load = [&](std::size_t i, const Vec3&, const Vec3&, double t) {
    ParticleLoad l;
    l.force = Vec3(t > 1.0 ? 0.2 * w : 0.0, 0, -a.p.mass[i] * kG);
    return l;
  };
  std::size_t wakes = 0, asleep_before = 0;
  for (int k = 0; k < 30; ++k) {
    const AdvanceStats s = advance(a.m, a.st, a.p, 0.05, load);
    if (k == 18) asleep_before = s.sleeping;
    wakes += s.wakes;
  }
  EXPECT_EQ(asleep_before, 1u);
  EXPECT_GE(wakes, 1u);
  // 0.2 g over the last ~0.5 s: x = 0.1 g t^2 ~ 0.24 m.
  EXPECT_GT(a.p.x[0].x(), 0.15);
}

/// One stone on a bed inclined by slope_deg, friction 0.5 (friction angle atan 0.5 = 26.57 deg),
/// rolling held by a strong EPSD resistance so that it can only slide; dry. Returns whether it
/// was asleep at the end and how far it moved along the slope in `seconds`.
struct SlopeRun {
  bool asleep = false;
  double moved = 0.0;
  std::size_t sleeps = 0;
};
SlopeRun run_on_slope(double slope_deg, double seconds, double min_window) {
  Particles p;
  const BedPlane bed = sloped_bed(slope_deg);
  p.add_sphere(0, 0, bed.point + 0.5 * kD * bed.normal, kD, 2650);
  DemSpec s;
  s.stone_stone = {0.3, 0.5, false, false, RollingEpsd{2.0, 0.5}};
  s.stone_bed = s.stone_stone;
  s.bed = bed;
  s.sleep.enabled = true;
  s.sleep.rest_speed.assign(1, 0.01 * std::sqrt(kG * kD));
  s.sleep.min_window = min_window;
  const DemModel m = make_dem_model(s, p);
  DemState st;
  const Vec3 x0 = p.x[0];
  SlopeRun out;
  for (int k = 0; k < static_cast<int>(seconds / 0.05); ++k) {
    const AdvanceStats a = advance(m, st, p, 0.05, gravity_loads(p, Vec3(0, 0, -kG)));
    out.sleeps += a.sleeps;
    out.asleep = a.sleeping == 1;
  }
  out.moved = (p.x[0] - x0).norm();
  return out;
}

TEST(Sleep, NeverAsleepOnASlopeSteeperThanTheFrictionAngle) {
  // 28 deg: the net force g (sin - 0.5 cos) = 0.028 g is below the 5 % force tolerance, so only
  // the rest window can tell that the stone accelerates: it slides at 0.028 g from rest, and a
  // window 2 (m) v_w / (0.05 m g) over which its speed stays below v_w bounds the mean
  // acceleration by 0.025 g. Over 2 s it slides 0.5 x 0.028 g x 4 = 0.55 m (less the start).
  // Both with the full window (default) and with the speed-scaled one down to 0.1 T_r.
  for (const double min_window : {1.0, 0.1}) {
    const SlopeRun steep = run_on_slope(28.0, 2.0, min_window);
    std::printf("28 deg, min_window %.1f: asleep %d, sleeps %zu, moved %.3f m\n", min_window,
                steep.asleep, steep.sleeps, steep.moved);
    EXPECT_EQ(steep.sleeps, 0u);
    EXPECT_GT(steep.moved, 0.4);
    // 24 deg, below the friction angle: it holds and falls asleep.
    const SlopeRun holds = run_on_slope(24.0, 2.0, min_window);
    EXPECT_TRUE(holds.asleep);
    EXPECT_LT(holds.moved, 1e-3);
  }
}

}  // namespace
}  // namespace riprap::dem::test

// One-way physics against outside numbers: terminal velocities from the C_D correlations (Schiller
// & Naumann 1933; Haider & Levenspiel 1989), the analytic Stokes settling solution, free fall, the
// quasi-steady drift U H / w_s, and the independence of event times from the integrator step.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coupling/one_way.hpp"

namespace riprap::coupling {
namespace {

OneWayModel still_water(double depth, DragLaw law = SchillerNaumann{}) {
  OneWayModel m;
  m.water = {true, 1000.0, 1.0e-6, depth};
  m.current = fluid::Current(fluid::CurrentSpec{}, depth);
  m.drag = law;
  return m;
}

StoneBody stone(double d, double rho = 2650.0) {
  return {d, rho * sphere_volume(d)};
}

struct Landing {
  double time;
  Vec3 point, v;
  StoneTrack track;
};

Landing drop(const OneWayModel& m, const StoneBody& b, const Vec3& x0, double t_end = 600.0) {
  Vec3 x = x0, v = Vec3::Zero();
  StoneTrack tr;
  advance_stone(m, b, 0, 0.0, t_end, x, v, tr);
  return {tr.landing_time, x, v, tr};
}

// Terminal velocities (solved from W^2 = 4 g d (rho_s/rho - 1) / (3 C_D(Re))) [m/s] of spheres,
// rho_s 2650, rho 1000, mu 1e-3.
const double kDiameters[] = {0.075, 0.110, 0.160, 0.260, 0.300};
struct Column {
  DragLaw law;
  double w[5];
};
const Column kColumns[] = {
    {SchillerNaumann{}, {1.918, 2.323, 2.801, 3.571, 3.836}},
    {BrownLawler{}, {1.865, 2.268, 2.751, 3.538, 3.810}},
    {Cheng{}, {1.850, 2.233, 2.692, 3.436, 3.693}},
    {HaiderLevenspiel{1.0}, {1.819, 2.212, 2.683, 3.447, 3.711}},
    {DiFelice{}, {1.980, 2.410, 2.917, 3.731, 4.011}},
    {KochHillCfdem{}, {1.221, 1.478, 1.783, 2.273, 2.442}},
    {BenyahiaHkl{}, {1.918, 2.322, 2.801, 3.571, 3.836}},
    {HaiderLevenspiel{0.8}, {1.069, 1.297, 1.567, 2.001, 2.151}},
    {Ganser{0.8}, {1.082, 1.316, 1.595, 2.044, 2.198}},
};

TEST(OneWay, TerminalVelocityByIntegrationMatchesOracles46) {
  for (const Column& c : kColumns) {
    const OneWayModel m = still_water(2000.0, c.law);
    for (int i = 0; i < 5; ++i) {
      const StoneBody b = stone(kDiameters[i]);
      Vec3 x(0, 0, 1990.0), v = Vec3::Zero();
      StoneTrack tr;
      advance_stone(m, b, 0, 0.0, 60.0, x, v, tr);  // > 40 relaxation times
      ASSERT_EQ(tr.status, StoneStatus::moving);
      EXPECT_NEAR(-v.z() / c.w[i], 1.0, 5e-3)
          << drag_name(c.law) << " d = " << kDiameters[i] << ": w = " << -v.z();
      EXPECT_NEAR(terminal_speed(m, b) / -v.z(), 1.0, 1e-6);  // integration reaches the root
    }
  }
}

TEST(OneWay, FluidForceBalancesWeightAtTerminalSpeed) {
  // At terminal speed the water carries the stone's whole weight; at rest on the bed in still
  // water it carries only the buoyancy rho V g (Archimedes).
  const OneWayModel m = still_water(100.0);
  const StoneBody b = stone(0.3);
  const Vec3 x(0, 0, 50), v(0, 0, -terminal_speed(m, b));
  const Vec3 f = fluid_force(m, b, true, x, v, 0.0);
  EXPECT_NEAR((f + b.mass * m.gravity).norm() / (b.mass * 9.81), 0.0, 1e-9);
  const Vec3 rest = fluid_force(m, b, false, Vec3(0, 0, 0.15), Vec3::Zero(), 0.0);
  EXPECT_NEAR(rest.z(), 1000.0 * sphere_volume(0.3) * 9.81, 1e-9);
}

TEST(OneWay, StokesSettlingMatchesAnalyticSolution) {
  // Linear (Stokes) drag: (m + C_a rho V) dw/dt = (m - rho V) g - 3 pi mu d w, from rest:
  //   z(t) = z0 - w_inf (t - tau (1 - exp(-t/tau))),  tau = (m + C_a rho V) / (3 pi mu d)
  // A 1 cm sphere in a nu = 1e-3 m^2/s oil (tau = 17 ms, fall 5.6 s).
  OneWayModel m = still_water(0.6, Stokes{});
  m.water.viscosity = 1.0e-3;
  const double d = 1e-2;
  const StoneBody b = stone(d);
  const double vol = sphere_volume(d), mu = 1.0;
  const double tau = (b.mass + 0.5 * 1000.0 * vol) / (3 * kPi * mu * d);
  const double w_inf = (b.mass - 1000.0 * vol) * 9.81 / (3 * kPi * mu * d);
  const double z0 = 0.5, fall = z0 - 0.5 * d;
  double t = fall / w_inf;  // Newton on z(t) = r from the steady estimate
  for (int it = 0; it < 50; ++it) {
    const double g = w_inf * (t - tau * (1 - std::exp(-t / tau))) - fall;
    t -= g / (w_inf * (1 - std::exp(-t / tau)));
  }
  const Landing l = drop(m, b, Vec3(0, 0, z0), 1e3);
  ASSERT_EQ(l.track.status, StoneStatus::landed);
  EXPECT_NEAR(l.time / t, 1.0, 1e-8) << "landing " << l.time << " analytic " << t;
  EXPECT_NEAR(l.point.z(), 0.5 * d, 1e-12);
  EXPECT_NEAR(-l.track.landing_velocity.z() / w_inf, 1.0, 1e-8);
}

TEST(OneWay, FreeFallThroughAirEntersAtSqrt2gh) {
  // A grab 2 m above the water: vacuum fall (air drag neglected) enters at sqrt(2 g h).
  const OneWayModel m = still_water(10.0);
  const Landing l = drop(m, stone(0.3), Vec3(0, 0, 12.0));
  ASSERT_TRUE(l.track.entered);
  EXPECT_NEAR(l.track.entry_time, std::sqrt(2 * 2.0 / 9.81), 1e-9);
  EXPECT_NEAR(l.track.entry_point.z(), 10.0, 1e-9);
  EXPECT_EQ(l.track.status, StoneStatus::landed);
}

double drift_ratio(double d, double U, double depth, bool spun_up) {
  OneWayModel m = still_water(depth);
  fluid::CurrentSpec cs;
  cs.mean_speed = U;
  m.current = fluid::Current(cs, depth);
  const StoneBody b = stone(d);
  const double w = terminal_speed(m, b);
  const Vec3 x0(0, 0, depth - 0.5);
  Vec3 x = x0, v = spun_up ? Vec3(U, 0, -w) : Vec3::Zero();
  StoneTrack tr;
  advance_stone(m, b, 0, 0.0, 600.0, x, v, tr);
  EXPECT_EQ(tr.status, StoneStatus::landed);
  EXPECT_NEAR(x.y(), 0.0, 1e-12);
  return x.x() / (U * (x0.z() - 0.5 * d) / w);
}

TEST(OneWay, DriftEqualsQuasiSteadyLimitWithoutSpinUp) {
  // A stone that already moves with the current at its terminal speed drifts exactly U H / w_s.
  for (double d : {0.075, 0.15, 0.33, 0.586}) {
    for (double U : {1.0, 2.0}) EXPECT_NEAR(drift_ratio(d, U, 15.0, true), 1.0, 1e-6) << d;
  }
}

// Independent reference for drift_ratio(d, U, depth, false): equation (1) of one_way.hpp for a
// sphere (rho_s 2650, C_a 0.5) released at rest 0.5 m under the surface of a uniform current,
// written out here without the library: Schiller-Naumann, C_D = 24/Re (1 + 0.15 Re^0.687) below
// Re = 1000 and 0.44 above, integrated by the explicit midpoint rule at 0.1 ms (second order:
// the ratio is converged to 1e-5), landing interpolated linearly inside the last step; the
// quasi-steady limit uses the Newton-regime w_s = (4 g (s - 1) d / (3 x 0.44))^(1/2) (Re > 1e5).
double reference_drift_ratio(double d, double U, double depth) {
  const double rho = 1000.0, nu = 1e-6, g = 9.81, s = 2.65, pi = std::acos(-1.0);
  const double vol = pi * d * d * d / 6.0, m = s * rho * vol, m_eff = m + 0.5 * rho * vol;
  const auto acc = [&](double vx, double vz, double& ax, double& az) {
    const double ux = U - vx, uz = -vz, ur = std::hypot(ux, uz);
    const double re = ur * d / nu;
    const double cd = re <= 1000.0 ? 24.0 / re * (1.0 + 0.15 * std::pow(re, 0.687)) : 0.44;
    const double beta = 0.125 * pi * rho * d * d * cd * ur;  // F = beta (u - v)
    ax = beta * ux / m_eff;
    az = (-(m - rho * vol) * g + beta * uz) / m_eff;
  };
  double x = 0.0, z = depth - 0.5, vx = 0.0, vz = 1e-12;
  const double dt = 1e-4, z_bed = 0.5 * d;
  while (true) {
    double ax, az, bx, bz;
    acc(vx, vz, ax, az);
    acc(vx + 0.5 * dt * ax, vz + 0.5 * dt * az, bx, bz);
    const double xn = x + dt * (vx + 0.5 * dt * ax), zn = z + dt * (vz + 0.5 * dt * az);
    if (zn <= z_bed) {
      x += (xn - x) * (z - z_bed) / (z - zn);
      break;
    }
    x = xn;
    z = zn;
    vx += dt * bx;
    vz += dt * bz;
  }
  const double w = std::sqrt(4.0 * g * (s - 1.0) * d / (3.0 * 0.44));
  return x / (U * (depth - 0.5 - z_bed) / w);
}

TEST(OneWay, DriftFromRestFallsShortByTheSpinUpLag) {
  // Released at rest, a stone needs about one relaxation time to pick up the current, so it
  // drifts less than U H / w_s. Where the relaxation length is short against the fall (fine
  // stones, or deep water) the ratio is 0.95-1.0 (issue 2). For coarse stones in 15 m of water
  // the lag is a sizeable part of the fall (0.71 for d = 0.586 m at 1 m/s; an independent
  // explicit-Euler integration at 1 ms gives 0.708), and the ratio climbs toward 1 with depth.
  for (double U : {1.0, 2.0}) {
    EXPECT_GE(drift_ratio(0.075, U, 15.0, false), 0.95);
    EXPECT_GE(drift_ratio(0.11, U, 15.0, false), 0.95);
    EXPECT_GE(drift_ratio(0.15, U, 30.0, false), 0.95);
    for (double d : {0.075, 0.15, 0.33, 0.586}) {
      const double shallow = drift_ratio(d, U, 15.0, false), deep = drift_ratio(d, U, 60.0, false);
      EXPECT_LT(shallow, 1.0) << d;
      EXPECT_GT(shallow, 0.65) << d;
      EXPECT_GT(deep, shallow) << d;
      EXPECT_LT(deep, 1.0) << d;
    }
  }
  // Against the independent integration above (0.708 and 0.930).
  for (double d : {0.15, 0.586}) {
    const double ref = reference_drift_ratio(d, 1.0, 15.0);
    std::printf("d = %.3f m: drift ratio %.4f, independent reference %.4f\n", d,
                drift_ratio(d, 1.0, 15.0, false), ref);
    EXPECT_NEAR(drift_ratio(d, 1.0, 15.0, false), ref, 1e-3) << d;
  }
}

TEST(OneWay, LandingTimeIndependentOfStep) {
  OneWayModel m = still_water(15.0);
  fluid::CurrentSpec cs;
  cs.profile = fluid::ProfileKind::log;
  cs.mean_speed = 2.0;
  cs.bed_roughness = 0.1;
  m.current = fluid::Current(cs, 15.0);
  for (double d : {0.15, 0.586}) {
    m.relaxation_fraction = 0.05;
    const Landing a = drop(m, stone(d), Vec3(0, 0, 16.0));  // from 1 m above the surface
    m.relaxation_fraction = 0.025;
    const Landing b = drop(m, stone(d), Vec3(0, 0, 16.0));
    EXPECT_LT(std::abs(a.time / b.time - 1.0), 1e-3) << "d " << d;
    EXPECT_LT(std::abs(a.point.x() / b.point.x() - 1.0), 1e-3) << "d " << d;
    EXPECT_LT(b.track.steps, 3 * a.track.steps);  // the step really halved
    EXPECT_GT(b.track.steps, a.track.steps);
  }
}

TEST(OneWay, StoneLeavingDomainIsReportedWhereItLeft) {
  OneWayModel m = still_water(15.0);
  fluid::CurrentSpec cs;
  cs.mean_speed = 3.0;
  m.current = fluid::Current(cs, 15.0);
  m.domain = {-1.0, 5.0, -1.0, 1.0};
  const Landing l = drop(m, stone(0.15), Vec3(0, 0, 14.5));
  EXPECT_EQ(l.track.status, StoneStatus::exited);
  EXPECT_NEAR(l.track.exit_point.x(), 5.0, 1e-9);
  EXPECT_GT(l.track.exit_point.z(), 0.0);
}

TEST(OneWay, FluidAccelerationTermAuton1988) {
  // Zero slip in an accelerating current: (m + C_a rho V) a_p = (1 + C_a) rho V a_f (horizontal).
  // A neutrally buoyant sphere follows the fluid exactly (a_p = a_f); a bubble-like light sphere
  // accelerates at (1 + C_a)/C_a = 3 a_f with C_a = 1/2 (Auton, Hunt & Prud'homme 1988).
  OneWayModel m = still_water(15.0);
  fluid::CurrentSpec cs;
  cs.mean_speed = 2.0;
  cs.ramp_time = 4.0;  // a_f = 0.5 m/s^2
  m.current = fluid::Current(cs, 15.0);
  const Vec3 x(0, 0, 7), u = m.current.velocity(x, 1.0);
  EXPECT_NEAR(stone_acceleration(m, stone(0.2, 1000.0), true, x, u, 1.0).x(), 0.5, 1e-12);
  EXPECT_NEAR(stone_acceleration(m, stone(0.2, 1e-9), true, x, u, 1.0).x(), 1.5, 1e-6);
  const double r = 2650.0 / 1000.0;
  EXPECT_NEAR(stone_acceleration(m, stone(0.2), true, x, u, 1.0).x(), 0.5 * 1.5 / (r + 0.5), 1e-12);
}

}  // namespace
}  // namespace riprap::coupling

// The landing velocity of the DEM paths (dem::DemState::landing_velocity, StoneTrack via
// coupling/events.cpp): a stone released from rest in still water, many drag lengths above the
// bed, lands at its terminal speed. The terminal speed comes from the drag law's C_D(Re) by
// bisection on the force balance (rho_s - rho) g V = C_D(Re) rho (pi d^2 / 4) w^2 / 2,
// Re = w d / nu, independent of the code's own root (coupling::terminal_speed). From rest under
// quadratic drag (m + C_a rho V) v dv/ds = (rho_s - rho) g V - C_D rho A v^2 / 2, so
// v^2 = w^2 (1 - exp(-s / L)), L = (m + C_a rho V) / (C_D rho A) (2.9 m for a 0.3 m stone):
// after a fall s the speed is short of w by about exp(-s / L) / 2, which each test bounds.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "coupling/drag_laws.hpp"
#include "coupling/simulation.hpp"

namespace riprap::coupling {
namespace {

constexpr double kRhoS = 2650.0, kRho = 1000.0, kNu = 1.0e-6, kG = 9.81, kCa = 0.5;

double volume(double d) {
  return std::numbers::pi / 6.0 * d * d * d;
}
double area(double d) {
  return std::numbers::pi / 4.0 * d * d;
}

/// Terminal speed of a sphere of diameter d under the Schiller-Naumann law [m/s].
double terminal_speed_of_law(double d) {
  const auto excess = [&](double w) {  // submerged weight minus drag at speed w
    return (kRhoS - kRho) * kG * volume(d) -
           0.5 * kRho * drag_cd(SchillerNaumann{}, w * d / kNu) * area(d) * w * w;
  };
  double lo = 1e-6, hi = 100.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// Relative shortfall of the speed after a fall s from rest, 1 - sqrt(1 - exp(-s / L)), with C_D
/// at the terminal speed (constant above Re = 1000 for Schiller-Naumann, as here).
double approach_deficit(double d, double s) {
  const double w = terminal_speed_of_law(d);
  const double cd = drag_cd(SchillerNaumann{}, w * d / kNu);
  const double length = (kRhoS + kCa * kRho) * volume(d) / (cd * kRho * area(d));
  return 1.0 - std::sqrt(1.0 - std::exp(-s / length));
}

OneWayModel still_water(double depth, const Box2& domain) {
  OneWayModel m;
  m.water.depth = depth;
  m.water.density = kRho;
  m.water.viscosity = kNu;
  m.current = fluid::Current(fluid::CurrentSpec{}, depth);  // no current
  m.drag = SchillerNaumann{};
  m.added_mass = kCa;
  m.domain = domain;
  return m;
}

StoneInit stone_at(double d, const Vec3& x) {
  StoneInit s;
  s.diameter = d;
  s.density = kRhoS;
  s.position = x;
  return s;
}

/// Runs to the end; the track of stone 0.
StoneTrack run_to_end(Simulation& sim) {
  while (!sim.finished()) sim.advance_frame();
  return sim.tracks()[0];
}

TEST(LandingVelocity, StoneWithContactsLandsAtItsTerminalSpeed) {
  const double d = 0.3, w = terminal_speed_of_law(d), z0 = 29.5;
  ASSERT_LT(approach_deficit(d, z0 - 0.5 * d), 1e-8) << "the fall must be many drag lengths";
  RunControls rc;  // auto end: until the stone has landed and come to rest
  ContactSetup cs;
  cs.enabled = true;
  Simulation sim(still_water(30.0, {-5.0, 5.0, -5.0, 5.0}), {stone_at(d, Vec3(0.0, 0.0, z0))}, rc,
                 cs);
  const StoneTrack tr = run_to_end(sim);
  ASSERT_EQ(tr.status, StoneStatus::landed);
  const Vec3 v = tr.landing_velocity;
  std::printf("contacts: landing velocity (%.3g, %.3g, %.6f) m/s, terminal speed %.6f m/s, %+.1e\n",
              v.x(), v.y(), v.z(), w, -v.z() / w - 1.0);
  // Free flight integrates the drag exactly over each sub-step; what is left is the half-kick
  // of the substep in which the contact begins (g h / 2 at most, h ~ 1e-4 s).
  EXPECT_NEAR(-v.z() / w, 1.0, 1e-3);
  EXPECT_LT(std::hypot(v.x(), v.y()), 1e-9 * w) << "straight down in still water";
  EXPECT_NEAR(tr.landing_point.z(), 0.5 * d, 1e-3 * d) << "centre one radius above the bed";
  // After the landing the contact reverses the stone (it rebounds or stops): the stamp is the
  // approach velocity, not the one the bed leaves it with.
  EXPECT_GT(sim.particles().v[0].z(), v.z() + 0.5 * w);
}

TEST(LandingVelocity, TwoWayStoneLandsAtItsTerminalSpeed) {
  // The grid of the two-way acceptance (dx = d, kernel mapping), a closed box of still water
  // with a no-slip bed; the stone's settling speed is within 3 % of the single-stone value of
  // its law there (tests/twoway, TwoWaySettling), so is its landing velocity.
  const double d = 0.3, w = terminal_speed_of_law(d);
  const Vec3 box(1.5, 1.5, 12.0);
  const Vec3 x0(0.5 * box.x() + 0.07, 0.5 * box.y(), 11.4);  // off the cell centres
  ASSERT_LT(approach_deficit(d, x0.z() - 0.5 * d), 1e-3) << "the fall must be many drag lengths";
  RunControls rc;
  rc.auto_end = false;
  rc.end_time = 4.5;  // lands at about 3.7 s
  ContactSetup cs;
  cs.enabled = true;
  TwoWaySetup tw;
  tw.enabled = true;
  fluid::FluidSpec& fs = tw.fluid;
  fs.grid.origin = Vec3::Zero();
  fs.grid.length = box;
  fs.grid.cell_size = d;
  for (auto& f : fs.boundary.face) f = fluid::FaceBc{fluid::BcType::slip};
  fs.boundary.face[4] = fluid::FaceBc{fluid::BcType::no_slip};  // the bed
  fs.time.dt_max = 0.01;
  Simulation sim(still_water(box.z(), {0.0, box.x(), 0.0, box.y()}), {stone_at(d, x0)}, rc, cs, tw);
  const StoneTrack tr = run_to_end(sim);
  ASSERT_EQ(tr.status, StoneStatus::landed);
  const Vec3 v = tr.landing_velocity;
  std::printf("two-way: landing velocity (%.3g, %.3g, %.6f) m/s, terminal speed %.6f m/s, %+.1e\n",
              v.x(), v.y(), v.z(), w, -v.z() / w - 1.0);
  EXPECT_NEAR(-v.z() / w, 1.0, 0.03);
  EXPECT_LT(std::hypot(v.x(), v.y()), 0.03 * w);
}

}  // namespace
}  // namespace riprap::coupling

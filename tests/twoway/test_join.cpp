// Stones that join the coupled run after its first step (two_way.cpp map_solids): a stone
// released under water was displacing that water already, so its entry into the grid is no
// continuity source d(alpha_f)/dt. Before this was so, the entry's pressure pulse (over one
// step cut at the join, so it grew as 1 / dt) kicked the joining stone and its neighbours: the
// `riprap init --preset barge` scene drove a released stone 0.1 m into a stone still in the hold.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coupled_cases.hpp"

namespace riprap::coupling {
namespace {

using test::BoxCase;
using test::make_box_run;
using test::stone;

// Still water and a layer of six stones just under the surface (a barge's hold, doors at
// 0.3 m depth), released one by one at rest between t = 0.2037 and 0.2222 s (off the outer-step
// grid, so the coupled steps are cut short at each release), 0.01-0.06 m apart. Newton for a
// sphere starting from rest in still water: (m + C_a rho V) dv/dt = (m - rho V) g - drag, so
// over the first tau = t_end - t_r (0.03-0.05 s), with drag below 1 % of the submerged weight
// (|v| < 0.26 m/s, C_D ~ 0.45), each stone falls at v_z = -a tau (1 - O(0.005)),
// a = g (rho_s - rho) / (rho_s + C_a rho), less what the layer's solid fraction phi adds to the
// added mass (Zuber 1964, C_a = 0.5 (1 + 2 phi) / (1 - phi): phi = 0.02-0.05 in the layer's
// cells gives C_a = 0.53-0.58, a 1-2.5 % lower; hence 3 %), the stones are too far apart to
// touch in that time, and nothing moves them sideways by more than what the grid's own wake
// gives (mm/s). The entry pulse of each release kicked the stones beside it (stone 1: 0.2 m/s
// sideways, v_z 56 % off).
BoxCase layer_box() {
  BoxCase c;
  c.size = Vec3(1.5, 1.5, 4.0);
  c.cell = 0.2;
  c.dt_max = 0.01;
  c.frame = 0.01;
  c.end = 0.26;
  return c;
}

std::vector<StoneInit> layer_stones() {
  const double d = 0.2;
  std::vector<StoneInit> s;
  for (int k = 0; k < 6; ++k) {
    StoneInit x = stone(k, d, Vec3(0.33 + 0.21 * (k % 3), 0.56 + 0.25 * (k / 3), 3.7 - 0.01 * k),
                        Vec3::Zero());
    x.release_time = 0.2037 + 0.0037 * k;
    s.push_back(x);
  }
  return s;
}

TEST(TwoWayJoin, StonesReleasedUnderWaterOneByOneStartAsFreeFallInWater) {
  const BoxCase c = layer_box();
  const std::vector<StoneInit> s = layer_stones();
  auto sim = make_box_run(c, s);
  while (!sim->finished()) sim->advance_frame();
  const double rho = 1000.0, rho_s = 2650.0, ca = 0.5, g = 9.81;
  const double acc = g * (rho_s - rho) / (rho_s + ca * rho);
  double worst_z = 0.0, worst_xy = 0.0;
  for (int k = 0; k < 6; ++k) {
    const double tau = c.end - s[k].release_time;
    const Vec3 v = sim->particles().v[k];
    worst_z = std::max(worst_z, std::abs(v.z() / (-acc * tau) - 1.0));
    worst_xy = std::max(worst_xy, std::hypot(v.x(), v.y()) / (acc * tau));
    std::printf("join: stone %d v = (%.4f, %.4f, %.4f) m/s, free fall in water v_z = %.4f\n", k,
                v.x(), v.y(), v.z(), -acc * tau);
  }
  std::printf("join: worst |v_z / (-a tau) - 1| %.4f, worst |v_xy| / (a tau) %.4f\n", worst_z,
              worst_xy);
  EXPECT_LT(worst_z, 0.03);
  EXPECT_LT(worst_xy, 0.02);
  EXPECT_LT(sim->two_way()->totals().audit_max, 1e-9);
}

// A join inside a coupled step happens in the step's DEM part (two_way.cpp dem_with_joins): the
// joiner flies alone to the step's end or the DEM is cut at its entry, never the fluid step. So
// the six releases between grid points leave the fluid on its grid: 0.26 s / dt_max = 26 steps
// (the flow is far below the CFL bound: 0.26 m/s against 0.8 x 0.2 m / 0.01 s). Before, every
// release cut a fluid step, and the growth-limited adaptive step took several more to recover
// (the barge-300t sample: 6 698 fluid steps in its first 8 s instead of 320). Each stone's entry
// is recorded at its release time.
TEST(TwoWayJoin, JoinsBetweenGridPointsLeaveTheFluidStepsOnTheGrid) {
  const BoxCase c = layer_box();
  const std::vector<StoneInit> s = layer_stones();
  auto sim = make_box_run(c, s);
  while (!sim->finished()) sim->advance_frame();
  EXPECT_EQ(sim->two_way()->totals().fluid_steps, 26);
  for (int k = 0; k < 6; ++k) {
    const StoneTrack& tr = sim->tracks()[static_cast<std::size_t>(k)];
    ASSERT_TRUE(tr.entered) << "stone " << k;
    EXPECT_DOUBLE_EQ(tr.entry_time, s[static_cast<std::size_t>(k)].release_time) << "stone " << k;
  }
}

}  // namespace
}  // namespace riprap::coupling

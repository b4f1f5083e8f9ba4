// Two-way coupled runs (coupling/two_way.hpp): momentum audit (what the stones receive is what
// the fluid loses, per step), and an isolated stone settling in still water at its single-stone
// terminal speed for dx / d from 0.33 to 5.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coupled_cases.hpp"

namespace riprap::coupling {
namespace {

using test::BoxCase;
using test::make_box_run;
using test::stone;

// One free stone, one frame per fluid step: the stones' exchange impulse S_n of the audit equals
// the stone's own momentum change less its weight, Archimedes and pressure-gradient force
// (m dv - held dt, independent of the DEM's accumulator), and S_n + I_n + E_{n+1} = 0.
TEST(TwoWayAudit, SingleStoneImpulseIsWhatTheFluidLoses) {
  BoxCase c;
  c.size = Vec3(1.2, 1.2, 3.0);
  c.cell = 0.15;
  c.fixed_dt = 0.005;
  c.frame = 0.005;
  c.end = 0.4;
  const double d = 0.2;
  auto sim = make_box_run(c, {stone(0, d, Vec3(0.63, 0.57, 2.6), Vec3(0.1, 0.0, -1.0))});
  const TwoWayCoupler& tw = *sim->two_way();
  const double m = sim->particles().mass[0];
  double worst_audit = 0.0, worst_independent = 0.0;
  Vec3 prev_v = sim->particles().v[0], s_expect = Vec3::Zero();
  bool have = false;
  int n = 0;
  while (!sim->finished()) {
    sim->advance_frame();
    ++n;
    if (have && n > 2) {
      const Vec3 s = tw.last_stone_impulse(), f = tw.last_fluid_impulse();
      worst_audit = std::max(worst_audit, (s + f).norm() / s.norm());
      worst_independent = std::max(worst_independent, (s - s_expect).norm() / s.norm());
    }
    const Vec3 v = sim->particles().v[0];
    s_expect = m * (v - prev_v) - c.fixed_dt * tw.stone_loads()[0].held;
    prev_v = v;
    have = true;
  }
  std::printf("single stone: audit residual %.3g, impulse vs m dv - held dt %.3g\n", worst_audit,
              worst_independent);
  EXPECT_LT(worst_audit, 1e-9);
  EXPECT_LT(worst_independent, 1e-9);
  EXPECT_EQ(tw.totals().audited_steps, n - 1);
}

// A cluster of stones at the bed, touching, some against the side walls, sleeping on: the audit
// holds for contacts, walls, the bed and fixed (sleeping) solids.
TEST(TwoWayAudit, ClusterOnTheBedWithContactsAndSleeping) {
  BoxCase c;
  c.size = Vec3(1.6, 1.2, 1.5);
  c.cell = 0.2;
  c.dt_max = 0.01;
  c.end = 1.5;
  c.sleep = true;
  std::vector<StoneInit> s;
  int id = 0;
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 2; ++k)
      s.push_back(stone(id++, 0.25, Vec3(0.14 + 0.26 * i, 0.6 + 0.01 * i, 0.3 + 0.26 * k),
                        Vec3(0.0, 0.0, -0.5)));
  auto sim = make_box_run(c, s);
  while (!sim->finished()) sim->advance_frame();
  const TwoWayTotals& t = sim->two_way()->totals();
  std::printf("cluster: %lld steps audited, max residual %.3g, sleeps %zu\n",
              static_cast<long long>(t.audited_steps), t.audit_max, sim->contact_totals().sleeps);
  EXPECT_GT(t.audited_steps, 100);
  EXPECT_LT(t.audit_max, 1e-9);
  EXPECT_GT(sim->contact_totals().max_contacts, 0u);
}

// Mean settling speed between t = 1 and 2 s of a stone released at its terminal speed.
double settling_speed(double d, double ratio, MapMode mode, SlipCorrection corr, double* w_s) {
  BoxCase c;
  c.cell = ratio * d;
  const double width = std::max(1.5, 3.0 * c.cell);
  c.size = Vec3(width, width, 8.0);
  c.map.mode = mode;
  c.correction = corr;
  c.end = 2.0;
  c.frame = 0.05;
  // centre of the box, half a cell off the cell centres in x (a generic position)
  const Vec3 x0(0.5 * width + 0.23 * c.cell, 0.5 * width, 7.2);
  auto probe = make_box_run(c, {stone(0, d, x0, Vec3::Zero())});
  *w_s = probe->terminal_speeds()[0];
  auto sim = make_box_run(c, {stone(0, d, x0, Vec3(0.0, 0.0, -*w_s))});
  double sum = 0.0, time = 0.0;
  double z_prev = x0.z(), t_prev = 0.0;
  while (!sim->finished()) {
    sim->advance_frame();
    const double t = sim->time(), z = sim->particles().x[0].z();
    if (t > 1.0 + 1e-9) {
      sum += z_prev - z;
      time += t - t_prev;
    }
    z_prev = z;
    t_prev = t;
  }
  return sum / time;
}

TEST(TwoWaySettling, IsolatedStoneAtItsTerminalSpeed) {
  const double d = 0.2;
  std::printf("dx/d   w_s [m/s]   kernel     kernel+oseen\n");
  for (double ratio : {0.33, 0.5, 1.0, 2.0, 3.0, 5.0}) {
    double ws = 0.0;
    const double w = settling_speed(d, ratio, MapMode::kernel, SlipCorrection::none, &ws);
    const double wc = settling_speed(d, ratio, MapMode::kernel, SlipCorrection::oseen, &ws);
    std::printf("%4.2f   %.4f     %+.2f %%    %+.2f %%\n", ratio, ws, 100 * (w / ws - 1),
                100 * (wc / ws - 1));
    EXPECT_NEAR(w / ws, 1.0, 0.03) << "dx/d = " << ratio;
    EXPECT_NEAR(wc / ws, 1.0, 0.03) << "dx/d = " << ratio << " (corrected)";
  }
}

// The study's mapping (centre cell): at its cells of 2-3 diameters the self-induced error is
// that of the research note's estimate 0.196 C_D (d/dx)^2 (+2.2 % and +1.0 % for C_D = 0.44),
// the Oseen correction takes it out; at dx = d the error is large (+8.6 % in the linear
// estimate, more in fact: the linearisation breaks down) and the correction only reduces it.
TEST(TwoWaySettling, CentreCellModeAndItsCorrection) {
  const double d = 0.2;
  std::printf("centre cell: dx/d   plain     oseen\n");
  double err_small_cells = 0.0;
  for (double ratio : {1.0, 2.0, 3.0}) {
    double ws = 0.0;
    const double w = settling_speed(d, ratio, MapMode::centre, SlipCorrection::none, &ws);
    const double wc = settling_speed(d, ratio, MapMode::centre, SlipCorrection::oseen, &ws);
    std::printf("             %4.2f   %+.2f %%   %+.2f %%\n", ratio, 100 * (w / ws - 1),
                100 * (wc / ws - 1));
    if (ratio == 1.0) {
      err_small_cells = w / ws - 1.0;
      EXPECT_LT(std::abs(wc / ws - 1.0), 0.8 * err_small_cells) << "the correction helps";
    } else {
      EXPECT_NEAR(w / ws, 1.0, 0.03) << "dx/d = " << ratio;
      EXPECT_GT(w / ws, 1.0) << "the self-disturbance speeds the stone up";
      EXPECT_LT(w / ws - 1.0, err_small_cells) << "and grows with d / dx";
      EXPECT_NEAR(wc / ws, 1.0, 0.01) << "dx/d = " << ratio << " (corrected)";
    }
  }
}

}  // namespace
}  // namespace riprap::coupling

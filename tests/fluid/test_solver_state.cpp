// Checkpoint of the grid solver: N steps, save_state, restore_state into a fresh solver built
// from the same spec, M more steps must give exactly (memcmp) the fields of N + M steps without
// the stop. The case exercises every piece of state a step carries over: adaptive dt (last step,
// CFL rate, growth limit), inlet ramp (boundary refill), rough-bed wall function, mixing-length
// eddy viscosity, moving solids with an implicit exchange, a fluid fraction that changes in time
// with d(eps)/dt on (alpha_old), and a body force.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "fluid/solver_state.hpp"
#include "fluid_cases.hpp"

namespace riprap::fluid {
namespace {

FluidSpec busy_spec() {
  FluidSpec s = test::box_spec(3.0, 1.0, 1.0, 0.125, 1e-4);
  s.boundary.face[0] = FaceBc{BcType::inlet};
  s.boundary.face[1] = FaceBc{BcType::outlet};
  s.boundary.face[4] = FaceBc{BcType::wall_function};
  s.boundary.face[4].roughness = 0.02;
  s.current.mean_speed = 0.8;
  s.current.ramp_time = 0.5;
  s.eddy_viscosity = EddyViscosity::mixing_length;
  s.ddt_fluid_fraction = true;
  s.time.dt_max = 0.2;  // then the CFL target sets the step as the flow speeds up
  s.time.cfl_target = 0.5;
  return s;
}

// A blob of solids (fluid fraction 0.7 at its centre) moving down and downstream with time:
// the sources the coupling would set before each step.
void set_sources(FluidSolver& fs) {
  const Grid& g = fs.grid();
  const double t = fs.time();
  const Vec3 centre(1.0 + 0.5 * t, 0.5, 0.7 - 0.3 * t);
  CellSources& src = fs.sources();
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const std::size_t c = g.cell_index(i, j, k);
        const double r2 = (g.cell_centre(i, j, k) - centre).squaredNorm();
        const double solid = 0.3 * std::exp(-r2 / (2 * 0.15 * 0.15));
        src.alpha[c] = 1.0 - solid;
        src.k_exchange[c] = 40.0 * solid;
        src.u_solid[c] = Vec3(0.5, 0.0, -0.3);
        src.body_force[c] = Vec3(0.0, 0.01 * solid, 0.0);
      }
}

void run(FluidSolver& fs, int steps, std::vector<double>* dts = nullptr) {
  for (int n = 0; n < steps; ++n) {
    set_sources(fs);
    const StepStats st = fs.step();
    if (dts) dts->push_back(st.dt);
  }
}

// Same bits, real nodes and ghosts.
::testing::AssertionResult same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << "sizes differ";
  if (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0)
    return ::testing::AssertionSuccess();
  for (std::size_t q = 0; q < a.size(); ++q)
    if (std::memcmp(&a[q], &b[q], sizeof(double)) != 0)
      return ::testing::AssertionFailure()
             << "first difference at padded index " << q << ": " << a[q] << " vs " << b[q];
  return ::testing::AssertionFailure();
}

void expect_same_fields(const FluidSolver& a, const FluidSolver& b) {
  const FlowFields& x = a.fields();
  const FlowFields& y = b.fields();
  for (int c = 0; c < 3; ++c) {
    EXPECT_TRUE(same_bits(x.u[c], y.u[c])) << "u component " << c;
    EXPECT_TRUE(same_bits(x.flux[c], y.flux[c])) << "flux component " << c;
  }
  EXPECT_TRUE(same_bits(x.p, y.p)) << "p";
  EXPECT_TRUE(same_bits(x.alpha, y.alpha)) << "alpha";
  EXPECT_TRUE(same_bits(x.alpha_old, y.alpha_old)) << "alpha_old";
  EXPECT_TRUE(same_bits(x.nu_eff, y.nu_eff)) << "nu_eff";
  const double ta = a.time(), tb = b.time();
  EXPECT_EQ(std::memcmp(&ta, &tb, sizeof ta), 0) << ta << " vs " << tb;
  const double da = a.next_dt(), db = b.next_dt();
  EXPECT_EQ(std::memcmp(&da, &db, sizeof da), 0) << "next_dt " << da << " vs " << db;
}

TEST(FluidSolverState, ResumedRunIsBitIdenticalToStraightRun) {
  const FluidSpec spec = busy_spec();
  const int n_before = 3, n_after = 11;  // the stop falls where dt grows by dt_growth
  FluidSolver straight(spec);
  straight.set_velocity([](const Vec3&) { return Vec3(1.5, 0.0, 0.0); });
  std::vector<double> dt_straight;
  run(straight, n_before + n_after, &dt_straight);

  FluidSolver first(spec);
  first.set_velocity([](const Vec3&) { return Vec3(1.5, 0.0, 0.0); });
  std::vector<double> dt_resumed;
  run(first, n_before, &dt_resumed);
  ArchiveWriter w;
  first.save_state(w);

  FluidSolver resumed(spec);  // fresh: zero flow, default sources, first-step flag set
  ArchiveReader r(w.bytes());
  resumed.restore_state(r);
  EXPECT_TRUE(r.at_end());
  run(resumed, n_after, &dt_resumed);

  // The case must actually move: adaptive steps that differ, a flow that developed.
  ASSERT_EQ(dt_resumed.size(), dt_straight.size());
  EXPECT_NE(dt_straight.front(), dt_straight.back());
  EXPECT_GT(straight.cell_velocity(12, 4, 4).norm(), 0.3);
  for (std::size_t n = 0; n < dt_straight.size(); ++n)
    EXPECT_EQ(dt_resumed[n], dt_straight[n]) << "step " << n;
  expect_same_fields(straight, resumed);
}

TEST(FluidSolverState, RefusesAnotherGrid) {
  FluidSolver a(busy_spec());
  ArchiveWriter w;
  a.save_state(w);
  FluidSpec other = busy_spec();
  other.grid.cell_size = 0.25;
  FluidSolver b(other);
  ArchiveReader r(w.bytes());
  try {
    b.restore_state(r);
    FAIL() << "restored a 24 x 8 x 8 state into a 12 x 4 x 4 solver";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("does not match"), std::string::npos) << e.what();
  }
}

TEST(FluidSolverState, SnapshotRoundTripsBitForBit) {
  FluidSolver fs(busy_spec());
  fs.set_velocity([](const Vec3& x) { return Vec3(0.2 + x.z(), 0.1 * x.y(), 0.0); });
  run(fs, 3);
  const FlowSnapshot s = snapshot(fs);
  ArchiveWriter w;
  save(w, s);
  FlowSnapshot back;
  ArchiveReader r(w.bytes());
  restore(r, back);
  EXPECT_TRUE(r.at_end());
  EXPECT_EQ(back.time, s.time);
  EXPECT_TRUE(same_grid(back.grid, s.grid));
  ASSERT_EQ(back.velocity.size(), s.grid.cell_count());
  EXPECT_EQ(std::memcmp(back.velocity.data(), s.velocity.data(), s.velocity.size() * 24), 0);
  EXPECT_TRUE(same_bits(back.pressure, s.pressure));
  EXPECT_TRUE(same_bits(back.fluid_fraction, s.fluid_fraction));
  EXPECT_EQ(
      std::memcmp(back.solid_velocity.data(), s.solid_velocity.data(), s.velocity.size() * 24), 0);
  // A snapshot whose arrays do not fit its grid is refused on save.
  FlowSnapshot bad = s;
  bad.pressure.pop_back();
  ArchiveWriter w2;
  EXPECT_THROW(save(w2, bad), CheckpointError);
}

}  // namespace
}  // namespace riprap::fluid

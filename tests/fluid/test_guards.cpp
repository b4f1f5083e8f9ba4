// Guards and input checks: every failure names its place (STYLE.md section 3).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "common/error.hpp"
#include "fluid/parallel.hpp"
#include "fluid_cases.hpp"

namespace riprap::fluid {
namespace {

FluidSpec small_channel() {
  FluidSpec s = test::box_spec(2.0, 1.0, 1.0, 0.25, 1e-3);
  s.boundary.face[0] = FaceBc{BcType::inlet};
  s.boundary.face[1] = FaceBc{BcType::outlet};
  s.current.mean_speed = 1.0;
  return s;
}

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(FluidGuards, CflNamesTheCell) {
  FluidSpec s = small_channel();
  s.time.fixed_dt = 2.0;  // CFL = 1 m/s * 2 s / 0.25 m = 8 > cfl_max 4
  FluidSolver fs(s);
  fs.set_velocity([](const Vec3&) { return Vec3(1.0, 0.0, 0.0); });
  const std::string msg = error_of([&] { fs.step(); });
  EXPECT_NE(msg.find("CFL"), std::string::npos) << msg;
  EXPECT_NE(msg.find("cell ("), std::string::npos) << msg;
}

TEST(FluidGuards, NanVelocityNamesTheFace) {
  FluidSolver fs(small_channel());
  fs.set_velocity([](const Vec3& x) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return Vec3(x.x() > 0.9 && x.x() < 1.1 && x.y() < 0.25 && x.z() < 0.25 ? nan : 1.0, 0, 0);
  });
  const std::string msg = error_of([&] { fs.step(); });
  EXPECT_NE(msg.find("NaN velocity"), std::string::npos) << msg;
  EXPECT_NE(msg.find("x-face ("), std::string::npos) << msg;
  // the poisoned face x = 1 m is the low face of cell 4; the Gauss-Seidel sweep carries the
  // NaN one node upstream at most before the guard runs
  EXPECT_TRUE(msg.find("cell (4, 0, 0)") != std::string::npos ||
              msg.find("cell (3, 0, 0)") != std::string::npos)
      << msg;
}

TEST(FluidGuards, CflNamesTheCellOfAJet) {
  // A strong body force in one cell makes a jet there: the guard must name the cell whose
  // Courant number is the largest (computed here from the face velocities the failed step
  // left), and that cell must be at the jet.
  FluidSpec s = small_channel();
  s.time.fixed_dt = 0.05;  // CFL of the 1 m/s background 0.2
  FluidSolver fs(s);
  fs.set_velocity([](const Vec3&) { return Vec3(1.0, 0.0, 0.0); });
  fs.sources().body_force[fs.grid().cell_index(5, 2, 1)] = Vec3(800.0, 0.0, 0.0);
  const std::string msg = error_of([&] { fs.step(); });
  EXPECT_NE(msg.find("CFL"), std::string::npos) << msg;
  const Grid& g = fs.grid();
  double best = 0.0;
  std::array<int, 3> at{};
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const std::array<int, 3> n{i, j, k};
        double co = 0.0;
        for (int c = 0; c < 3; ++c) {
          std::array<int, 3> up = n;
          ++up[std::size_t(c)];
          co += std::max(std::abs(fs.face_velocity(c, i, j, k)),
                         std::abs(fs.face_velocity(c, up[0], up[1], up[2]))) *
                0.05 / g.h[c];
        }
        if (co > best) best = co, at = n;
      }
  EXPECT_GT(best, s.time.cfl_max);
  EXPECT_LE(std::abs(at[0] - 5) + std::abs(at[1] - 2) + std::abs(at[2] - 1), 1);
  const std::string name = "cell (" + std::to_string(at[0]) + ", " + std::to_string(at[1]) + ", " +
                           std::to_string(at[2]) + ")";
  EXPECT_NE(msg.find(name), std::string::npos) << msg << " vs " << name;
}

TEST(FluidGuards, NanSourceNamesTheCell) {
  for (int which = 0; which < 2; ++which) {
    FluidSolver fs(small_channel());
    const std::size_t c = fs.grid().cell_index(6, 1, 2);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (which == 0) fs.sources().body_force[c] = Vec3(0.0, nan, 0.0);
    if (which == 1) fs.sources().u_solid[c] = Vec3(nan, 0.0, 0.0);
    const std::string msg = error_of([&] { fs.step(0.01); });
    EXPECT_NE(msg.find(which == 0 ? "body force" : "particle velocity"), std::string::npos) << msg;
    EXPECT_NE(msg.find("cell (6, 1, 2)"), std::string::npos) << msg;
  }
}

TEST(FluidGuards, DivergenceGuardNamesTheCell) {
  FluidSpec s = small_channel();
  s.divergence_max = 0.0;  // any round-off trips it
  s.pressure.tolerance = 1e-3;
  FluidSolver fs(s);
  for (auto& f : fs.sources().body_force) f = Vec3(0.0, 0.0, -1.0);
  const std::string msg = error_of([&] { fs.step(0.01); });
  EXPECT_NE(msg.find("divergence"), std::string::npos) << msg;
  // the named cell is the one with the largest |div u| of the face velocities (alpha = 1)
  const Grid& g = fs.grid();
  double best = -1.0;
  std::array<int, 3> at{};
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const double div =
            (fs.face_velocity(0, i + 1, j, k) - fs.face_velocity(0, i, j, k)) / g.h[0] +
            (fs.face_velocity(1, i, j + 1, k) - fs.face_velocity(1, i, j, k)) / g.h[1] +
            (fs.face_velocity(2, i, j, k + 1) - fs.face_velocity(2, i, j, k)) / g.h[2];
        if (std::abs(div) > best) best = std::abs(div), at = {i, j, k};
      }
  const std::string name = "cell (" + std::to_string(at[0]) + ", " + std::to_string(at[1]) + ", " +
                           std::to_string(at[2]) + ")";
  EXPECT_NE(msg.find(name), std::string::npos) << msg << " vs " << name;
}

TEST(FluidGuards, BadFluidFractionNamesTheCell) {
  FluidSolver fs(small_channel());
  fs.sources().alpha[fs.grid().cell_index(3, 2, 1)] = 0.0;
  const std::string msg = error_of([&] { fs.step(0.01); });
  EXPECT_NE(msg.find("cell (3, 2, 1)"), std::string::npos) << msg;
}

TEST(FluidGuards, InputErrorsGivePointers) {
  FluidSpec s = small_channel();
  s.boundary.face[5] = FaceBc{BcType::inlet};  // the surface: inflow only through side faces
  EXPECT_THROW(FluidSolver{s}, InputError);
  s = small_channel();
  s.boundary.face[4] = FaceBc{BcType::outlet};  // the bed
  EXPECT_THROW(FluidSolver{s}, InputError);
  s = small_channel();
  s.boundary.face[4] = FaceBc{BcType::wall_function};
  s.boundary.face[4].roughness = 2.0;  // larger than 30 z_P / e
  EXPECT_THROW(FluidSolver{s}, InputError);
  s = small_channel();
  s.grid.cell_size = -1.0;
  EXPECT_THROW(FluidSolver{s}, InputError);
}

TEST(FluidSampling, TrilinearVelocityAndPressureGradient) {
  // A linear field is reproduced exactly inside the box; a no-slip wall gives zero on it.
  FluidSpec s = test::box_spec(2.0, 1.0, 1.0, 0.125, 1e-3);
  s.boundary.face[4] = FaceBc{BcType::no_slip};
  FluidSolver fs(s);
  fs.set_velocity([](const Vec3& x) { return Vec3(0.5 + x.z(), 0.0, 0.0); });
  const Vec3 u = fs.velocity(Vec3(0.73, 0.41, 0.52));
  EXPECT_NEAR(u.x(), 1.02, 1e-12);
  EXPECT_NEAR(fs.velocity(Vec3(0.73, 0.41, 0.0)).x(), 0.0, 1e-12);  // on the no-slip bed
  EXPECT_NEAR(fs.kinematic_pressure_gradient(Vec3(0.7, 0.5, 0.5)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace riprap::fluid

namespace riprap::fluid {
namespace {

TEST(FluidKernels, FastInteriorKernelMatchesReferenceKernel) {
  // A 3-D channel thick enough to have interior nodes: the fast momentum kernel and the
  // boundary-aware reference kernel must give the same flow, for every convection scheme.
  for (Convection scheme : {Convection::linear_upwind, Convection::central, Convection::upwind}) {
    std::array<std::vector<double>, 2> ux;
    for (int ref = 0; ref < 2; ++ref) {
      FluidSpec s = test::box_spec(3.0, 2.0, 2.0, 0.25, 1e-3);
      s.boundary.face[0] = FaceBc{BcType::inlet};
      s.boundary.face[1] = FaceBc{BcType::outlet};
      s.boundary.face[4] = FaceBc{BcType::no_slip};
      s.current.mean_speed = 1.0;
      s.convection = scheme;
      s.reference_assembly = ref == 1;
      FluidSolver fs(s);
      // mixed signs, so that both inflow sides of every direction meet the boundary rows
      fs.set_velocity(
          [](const Vec3& x) { return Vec3(1.0, 0.1 * (x.z() - 1.0), 0.05 * (1.5 - x.x())); });
      const Grid& g = fs.grid();
      for (int k = 0; k < g.n[2]; ++k)
        for (int j = 0; j < g.n[1]; ++j)
          for (int i = 0; i < g.n[0]; ++i)
            if (i > 4 && i < 8 && j > 2 && j < 6)
              fs.sources().body_force[g.cell_index(i, j, k)] = Vec3(0.0, 0.0, -0.8);
      for (int n = 0; n < 5; ++n) fs.step(0.05);
      ux[std::size_t(ref)] = fs.fields().u[2];
    }
    double diff = 0.0;
    for (std::size_t q = 0; q < ux[0].size(); ++q)
      diff = std::max(diff, std::abs(ux[0][q] - ux[1][q]));
    EXPECT_LT(diff, 1e-12) << "scheme " << int(scheme);
  }
}

}  // namespace
}  // namespace riprap::fluid

#include <omp.h>

namespace riprap::fluid {
namespace {

TEST(FluidKernels, TwoThreadsGiveTheSameBitsAsOneThread) {
  // Above kParallelMinNodes the loops run under OpenMP. The result must not depend on the thread
  // count (docs/outputs.md, Determinism): red-black Gauss-Seidel and plane-wise sums on one thread
  // and on two alike (parallel.hpp). Every velocity and pressure value is compared bit for bit.
  std::array<std::vector<double>, 2> w, p;
  for (int t = 0; t < 2; ++t) {
    FluidSpec s = test::box_spec(4.0, 3.0, 3.0, 0.1, 1e-3);  // 40 x 30 x 30 = 36,000 cells
    s.boundary.face[0] = FaceBc{BcType::inlet};
    s.boundary.face[1] = FaceBc{BcType::outlet};
    s.current.mean_speed = 1.0;
    s.pressure.tolerance = 1e-9;
    s.momentum_tolerance = 1e-10;
    s.momentum_max_sweeps = 50;
    FluidSolver fs(s);
    ASSERT_GT(fs.grid().cell_count(), kParallelMinNodes);
    fs.threads().fix(t + 1);
    const ScopedTeam outside(t + 1);  // the same for calls outside step()
    fs.set_velocity([](const Vec3&) { return Vec3(1.0, 0.0, 0.0); });
    const Grid& g = fs.grid();
    for (int k = 0; k < g.n[2]; ++k)
      for (int j = 10; j < 20; ++j)
        for (int i = 15; i < 25; ++i)
          fs.sources().body_force[g.cell_index(i, j, k)] = Vec3(0.0, 0.0, -0.8);
    for (int n = 0; n < 3; ++n) fs.step(0.02);
    for (int c = 0; c < 3; ++c)
      w[std::size_t(t)].insert(w[std::size_t(t)].end(), fs.fields().u[c].begin(),
                               fs.fields().u[c].end());
    p[std::size_t(t)] = fs.fields().p;
  }
  if (omp_get_max_threads() < 2) GTEST_SKIP() << "one thread available";
  double scale = 0.0;
  std::size_t differ = 0;
  for (std::size_t q = 0; q < w[0].size(); ++q) {
    scale = std::max(scale, std::abs(w[0][q]));
    if (std::memcmp(&w[0][q], &w[1][q], sizeof(double)) != 0) ++differ;
  }
  for (std::size_t q = 0; q < p[0].size(); ++q)
    if (std::memcmp(&p[0][q], &p[1][q], sizeof(double)) != 0) ++differ;
  EXPECT_GT(scale, 0.5);  // the flow is not trivially zero
  EXPECT_EQ(differ, 0u) << "values that differ between one and two threads";
}

TEST(ThreadTeam, LeavesTheTeamWhenItIsSlowerAndBacksOff) {
  // A loaded machine: the team's steps take 40 times one thread's. After the first probe (one
  // untimed warm-up step, one timed step) the solver is back on one thread, and the next probes
  // come after 8, 16, 32 ... steps, at most kMaxInterval.
  ThreadTeam t(2);
  std::vector<int> probe_at;
  int step = 0;
  for (; step < 2000; ++step) {
    const int n = t.next();
    if (n == 2 && (probe_at.empty() || probe_at.back() < step - 2)) probe_at.push_back(step);
    t.record(n == 2 ? 0.8 : 0.02);
  }
  ASSERT_GE(probe_at.size(), 4u);
  EXPECT_EQ(probe_at[0], ThreadTeam::kFirstProbe);
  EXPECT_EQ(probe_at[1] - probe_at[0], 2 + 2 * ThreadTeam::kFirstProbe);
  EXPECT_EQ(probe_at[2] - probe_at[1], 1 + 4 * ThreadTeam::kFirstProbe);
  EXPECT_EQ(probe_at.back() - probe_at[probe_at.size() - 2], 1 + ThreadTeam::kMaxInterval);
  // steps on the slow team: at most 2 for the first probe, 1 for each later one
  EXPECT_EQ(t.team_steps(), t.probes() + 1);
}

TEST(ThreadTeam, StaysOnTheTeamWhileItIsFaster) {
  ThreadTeam t(2);
  int on_team = 0;
  for (int step = 0; step < 200; ++step) {
    const int n = t.next();
    on_team += n == 2;
    t.record(n == 2 ? 0.012 : 0.02);  // the team takes 60 % of one thread's time
  }
  EXPECT_EQ(t.probes(), 1);
  EXPECT_EQ(on_team, 200 - ThreadTeam::kFirstProbe);
  // the machine gets loaded: the next slow step sends the solver back to one thread
  t.record(0.5);
  EXPECT_EQ(t.next(), 1);
}

TEST(ThreadTeam, ATeamStepPastItsDeadlineGoesOnOnOneThread) {
  // The deadline: a large loop after it runs serially and marks the step cut.
  const std::size_t large = kParallelMinNodes + 1;
  {
    const ScopedTeam team(2, wall_seconds() + 3600.0);
    EXPECT_TRUE(run_parallel(large));
    EXPECT_FALSE(team.cut());
  }
  {
    const ScopedTeam team(2, wall_seconds() - 1.0);
    EXPECT_FALSE(run_parallel(large));
    EXPECT_TRUE(team.cut());
    EXPECT_EQ(team_size(), 1);
  }
  EXPECT_FALSE(detail::cut);  // restored
  // The governor: a team step gets kCut one-thread steps; a cut step is a failed probe.
  ThreadTeam t(2);
  for (int s = 0; s < ThreadTeam::kFirstProbe; ++s) {
    EXPECT_EQ(t.allowance(), std::numeric_limits<double>::infinity());
    t.record(0.02);
  }
  ASSERT_EQ(t.next(), 2);
  EXPECT_DOUBLE_EQ(t.allowance(), ThreadTeam::kCut * 0.02);
  t.record(0.041, true);  // the warm-up step, cut: back to one thread at once
  EXPECT_EQ(t.next(), 1);
  EXPECT_EQ(t.team_steps(), 1);
}

TEST(ThreadTeam, FixedCountAndOneThreadMachine) {
  ThreadTeam t(2);
  t.fix(2);
  for (int s = 0; s < 10; ++s) {
    EXPECT_EQ(t.next(), 2);
    t.record(1.0);
  }
  t.fix(8);
  EXPECT_EQ(t.next(), 2);  // capped at the full team
  ThreadTeam one(1);
  for (int s = 0; s < 10; ++s) {
    EXPECT_EQ(one.next(), 1);
    one.record(0.01);
  }
  EXPECT_EQ(one.probes(), 0);
}

}  // namespace
}  // namespace riprap::fluid

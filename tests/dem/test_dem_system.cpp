// System-level DEM checks: neighbour search, sub-cycled free flight, guards, the dry pour.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/rng.hpp"
#include "dem_test_util.hpp"

namespace riprap::dem::test {
namespace {

const auto kNoLoad = [](std::size_t, const Vec3&, const Vec3&, double) { return ParticleLoad{}; };

TEST(Neighbor, VerletListMatchesBruteForceAt4To1SizesAndKeepsHistory) {
  Particles p;
  Rng rng(7, "neighbor");
  for (int i = 0; i < 400; ++i)
    p.add_sphere(i, 0, Vec3(rng.uniform(0, 3), rng.uniform(0, 3), rng.uniform(0, 1.5)),
                 rng.uniform() < 0.5 ? 0.1 : 0.4, 2650);  // radii 0.05 and 0.2: ratio 4
  std::vector<std::uint32_t> all(p.size());
  for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
  PairList pl;
  CellGrid grid;
  pl.skin = 0.01;
  pl.rebuild(p, all, 0.2, grid);
  std::size_t brute = 0;
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (std::uint32_t j = i + 1; j < p.size(); ++j) {
      const double cut = p.radius[i] + p.radius[j] + pl.skin;
      if ((p.x[i] - p.x[j]).squaredNorm() < cut * cut) {
        ++brute;
        EXPECT_NE(pl.find(i, j), nullptr) << i << " " << j;
      }
    }
  EXPECT_EQ(pl.pairs(), brute);
  ASSERT_GT(brute, 50u);
  for (std::size_t k = 0; k < pl.pairs(); ++k)
    pl.history[k].shear = Vec3(static_cast<double>(k) + 1.0, 0, 0);
  std::uint32_t i0 = 0, j0 = 0;
  while (pl.offset[i0] == pl.offset[i0 + 1]) ++i0;
  j0 = pl.partner[pl.offset[i0]];
  const double tag = pl.find(i0, j0)->shear.x();
  for (auto& x : p.x) x += Vec3(1e-3, -2e-3, 0);  // rebuild after a rigid shift
  EXPECT_FALSE(pl.needs_rebuild(p, all));
  for (auto& x : p.x) x += Vec3(5e-3, 0, 0);
  EXPECT_TRUE(pl.needs_rebuild(p, all));
  pl.rebuild(p, all, 0.2, grid);
  ASSERT_NE(pl.find(i0, j0), nullptr);
  EXPECT_EQ(pl.find(i0, j0)->shear.x(), tag) << "history survives a rebuild";
}

/// Submerged stone: gravity + buoyancy, linear drag beta (u_f - v), added mass 0.5 rho V.
struct WaterLoad {
  const Particles* p;
  double beta, rho_w = 1000;
  Vec3 u_f{1.0, 0, 0};
  ParticleLoad operator()(std::size_t i, const Vec3&, const Vec3&, double) const {
    const double vol = p->mass[i] / 2650.0;
    ParticleLoad l;
    l.force = Vec3(0, 0, -9.81 * (p->mass[i] - rho_w * vol));
    l.drag_coeff = beta;
    l.fluid_velocity = u_f;
    l.added_mass = 0.5 * rho_w * vol;
    return l;
  }
};

TEST(SubCycling, FreeFlightLandsWhereTheAnalyticTrajectorySays) {
  // Linear drag: v(t) = v_T (1 - exp(-t/tau)), v_T = u_f + F/beta, tau = (m + m_a)/beta, so
  // x(t) = x0 + v_T (t - tau (1 - exp(-t/tau))). Landing = first bed contact (z = r).
  Particles p;
  const double r = 0.15, z0 = 10.0;
  p.add_sphere(3, 0, Vec3(0, 0, z0), 2 * r, 2650);
  DemSpec s;
  const DemModel m = make_dem_model(s, p);
  DemState st;
  const WaterLoad load{&p, 50.0};
  const ParticleLoad l = load(0, p.x[0], p.v[0], 0);
  const double tau = (p.mass[0] + l.added_mass) / l.drag_coeff;
  const Vec3 vt = l.fluid_velocity + l.force / l.drag_coeff;
  const auto pos = [&](double t) -> Vec3 {
    return Vec3(0, 0, z0) + vt * (t - tau * (1 - std::exp(-t / tau)));
  };
  double lo = 0, hi = 100;
  for (int k = 0; k < 200; ++k) ((pos(0.5 * (lo + hi)).z() > r) ? lo : hi) = 0.5 * (lo + hi);
  st.resize(p);
  AdvanceStats total;
  int free_calls = 0;
  for (int k = 0; k < 200 && std::isnan(st.landing_time[0]); ++k) {
    const AdvanceStats a = advance(m, st, p, 0.05, load);
    if (k == 0) {
      EXPECT_NE(describe(a).find("1 free"), std::string::npos) << describe(a);
    }
    total.contact_substeps += a.contact_substeps;
    total.free_substeps += a.free_substeps;
    free_calls += static_cast<int>(a.free_mode);
  }
  const double t_land = st.landing_time[0];
  std::printf(
      "free flight: landing t %.5f s (analytic %.5f), x %.5f (%.5f); free substeps %lld, "
      "contact substeps %lld, free calls %d\n",
      t_land, lo, st.landing_position[0].x(), pos(lo).x(),
      static_cast<long long>(total.free_substeps), static_cast<long long>(total.contact_substeps),
      free_calls);
  EXPECT_NEAR(t_land, lo, 1e-3 * lo);
  EXPECT_NEAR(st.landing_position[0].x(), pos(lo).x(), 1e-3 * pos(lo).x());
  EXPECT_NEAR(st.landing_position[0].z(), r, 1e-3 * r);
  EXPECT_GT(free_calls, 0);
  // A global contact step everywhere would need t_land / dt_c substeps; we take far fewer.
  const double dtc = 0.2 * m.rayleigh_min;
  EXPECT_LT(static_cast<double>(total.contact_substeps), 0.2 * t_land / dtc);
}

TEST(SubCycling, StoneFlownAloneMatchesFreeFlightInsideAdvanceAndTheAnalyticVelocity) {
  // dem::fly_alone (a stone joining between two outer-step times, contact_run.cpp) must give
  // the state that advance() gives the same stone flying free, and the exact velocity of linear
  // drag with a constant load: v(t) = v_T + (v0 - v_T) exp(-t/tau) (the half-kicks integrate it
  // exactly for a frozen load).
  const double r = 0.15, z0 = 6.0;
  const Vec3 v0(0.3, 0.0, -0.2);
  Particles a, b;
  a.add_sphere(3, 0, Vec3(0, 0, z0), 2 * r, 2650);
  b.add_sphere(3, 0, Vec3(0, 0, z0), 2 * r, 2650);
  a.v[0] = b.v[0] = v0;
  const DemModel m = make_dem_model(DemSpec{}, a);
  DemState sa, sb;
  const WaterLoad la{&a, 50.0}, lb{&b, 50.0};
  const double dt = 0.01;
  advance(m, sa, a, dt, la);  // active, alone: one chunk of free flight
  b.active[0] = 0;            // not yet in the DEM: flown alone
  AdvanceStats s;
  const double reach = fly_alone(m, sb, b, 0, 0.0, dt, lb, s);
  EXPECT_EQ(b.x[0], a.x[0]);
  EXPECT_EQ(b.v[0], a.v[0]);
  EXPECT_EQ(s.free_substeps, 1);
  EXPECT_DOUBLE_EQ(reach, (b.x[0] - Vec3(0, 0, z0)).norm());
  const ParticleLoad l = la(0, a.x[0], a.v[0], 0);
  const double tau = (a.mass[0] + l.added_mass) / l.drag_coeff;
  const Vec3 vt = l.fluid_velocity + l.force / l.drag_coeff;
  const Vec3 v_exact = vt + (v0 - vt) * std::exp(-dt / tau);
  EXPECT_LT((b.v[0] - v_exact).norm(), 1e-12 * vt.norm());
}

TEST(SubCycling, ReachOfAStoneFlownAloneCoversItsWholePath) {
  // Thrown up at 3 m/s in still water, the stone rises 0.62 m (linear drag, tau = 0.89 s),
  // turns and is back near its start after 1 s: its reach must be the largest distance over
  // the sub-step ends (the discrete path's apex), not where it ends.
  const double r = 0.15, z0 = 6.0, dt = 1.0;
  const auto thrown = [&](Particles& p) {
    p.add_sphere(3, 0, Vec3(0, 0, z0), 2 * r, 2650);
    p.v[0] = Vec3(0, 0, 3.0);
    p.active[0] = 0;
  };
  Particles p, q;
  thrown(p);
  thrown(q);
  const DemModel m = make_dem_model(DemSpec{}, p);
  DemState st, sq;
  const WaterLoad load{&p, 50.0, 1000, Vec3::Zero()}, lq{&q, 50.0, 1000, Vec3::Zero()};
  AdvanceStats s;
  const double reach = fly_alone(m, st, p, 0, 0.0, dt, load, s);
  ASSERT_GT(s.free_substeps, 3);
  // The same sub-steps one at a time: the distance from the start after each.
  const double h = dt / static_cast<double>(s.free_substeps);
  double apex = 0.0;
  for (std::int64_t k = 0; k < s.free_substeps; ++k) {
    AdvanceStats sk;
    fly_alone(m, sq, q, 0, static_cast<double>(k) * h, h, lq, sk);
    apex = std::max(apex, (q.x[0] - Vec3(0, 0, z0)).norm());
  }
  const double end = (p.x[0] - Vec3(0, 0, z0)).norm();
  std::printf("flown alone: reach %.6f m, discrete apex %.6f m, end %.6f m from the start\n", reach,
              apex, end);
  EXPECT_NEAR(apex, 0.62, 0.03);  // the analytic apex: v_T t + (v0 - v_T) tau (1 - e^(-t/tau))
  EXPECT_NEAR(reach, apex, 1e-12);
  EXPECT_GT(reach, 5.0 * end);
}

TEST(SubCycling, LargeStepWithStiffDragStaysStable) {
  // Semi-implicit drag: one step of 1 s with tau = 0.01 s relaxes to the terminal velocity
  // u_f + F/beta instead of blowing up (dt/tau = 100).
  Particles p;
  p.add_sphere(0, 0, Vec3(0, 0, 1e4), 0.2, 2650);
  DemSpec s;
  s.time.drag_fraction = 1e6;  // force one free-flight step per outer step
  const DemModel m = make_dem_model(s, p);
  DemState st;
  const WaterLoad load{&p, (p.mass[0] * 1.25) / 0.01};
  for (int k = 0; k < 5; ++k) advance(m, st, p, 1.0, load);
  const ParticleLoad l = load(0, p.x[0], p.v[0], 0);
  const Vec3 vt = l.fluid_velocity + l.force / l.drag_coeff;
  EXPECT_LT((p.v[0] - vt).norm(), 1e-9 * vt.norm());
}

TEST(SubCycling, BrokenFreeFlightAssumptionIsRolledBack) {
  // The load jumps to 10 g mid-step: the stone outruns the reach predicted at the start, the
  // outer step is redone in contact mode, and the landing is still resolved.
  Particles p;
  const double r = 0.15;
  p.add_sphere(0, 0, Vec3(0, 0, r + 0.3), 2 * r, 2650);
  const DemModel m = make_dem_model(DemSpec{}, p);
  DemState st;
  const auto load = [&](std::size_t i, const Vec3&, const Vec3&, double t) {
    ParticleLoad l;  // tau = m / beta = 0.05 s: ten free-flight substeps per outer step
    l.force = Vec3(0, 0, -9.81 * p.mass[i] * (t > 0.02 ? 10.0 : 1.0));
    l.drag_coeff = p.mass[i] / 0.05;
    return l;
  };
  int fallbacks = 0;
  for (int k = 0; k < 10; ++k) fallbacks += advance(m, st, p, 0.1, load).fallbacks;
  EXPECT_GE(fallbacks, 1);
  EXPECT_FALSE(std::isnan(st.landing_time[0]));
  EXPECT_NEAR(p.x[0].z(), r, 1e-3 * r);
}

TEST(Guards, StepAboveStabilityIsRefusedWithTheLimit) {
  Particles p;
  p.add_sphere(0, 0, Vec3(0, 0, 1), 0.075, 2650);
  DemSpec s;
  s.time.dem_step = 1e-4;  // Rayleigh time of d = 0.075 m is 4.862e-5 s (LIGGGHTS Rayleigh formula)
  try {
    make_dem_model(s, p);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.pointer(), "/time/dem_step");
    EXPECT_NE(e.allowed().find("4.86"), std::string::npos) << e.allowed();
  }
}

TEST(Guards, OverlapNanAndInactiveStones) {
  Particles p;
  p.add_sphere(10, 0, Vec3(0, 0, 1), 0.2, 2650);
  p.add_sphere(11, 0, Vec3(0.18, 0, 1), 0.2, 2650);  // 20 % overlap
  const DemModel m = make_dem_model(DemSpec{}, p);
  DemState st;
  try {
    advance(m, st, p, 1e-3, kNoLoad);
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("stone 1"), std::string::npos) << e.what();
  }
  p.active[1] = 0;  // not released yet: skipped entirely
  DemState st2;
  const Vec3 x1 = p.x[1];
  EXPECT_NO_THROW(advance(m, st2, p, 1e-3, kNoLoad));
  EXPECT_EQ(p.x[1], x1);
  const auto nan_load = [](std::size_t, const Vec3&, const Vec3&, double) {
    ParticleLoad l;
    l.force = Vec3(std::nan(""), 0, 0);
    return l;
  };
  try {
    advance(m, st2, p, 1e-3, nan_load);
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("stone 10"), std::string::npos) << e.what();
  }
}

/// The study's gradation (the source study's table 1: printed sizes are radii, here the
/// diameters of the issue): 277 stones placed without overlap from a seed.
Particles paper_pour(std::uint64_t seed) {
  const double d[5] = {0.150, 0.226, 0.330, 0.520, 0.586};
  const int n[5] = {39, 100, 100, 23, 15};
  const double rho[5] = {2831, 2656, 2659, 2650, 2645};
  Particles p;
  Rng rng(seed, "pour");
  std::int64_t id = 0;
  for (int c = 4; c >= 0; --c)
    for (int k = 0; k < n[c]; ++k) {
      const double r = 0.5 * d[c];
      for (int attempt = 0;; ++attempt) {
        if (attempt > 100000) throw std::runtime_error("placement failed");
        const Vec3 x(rng.uniform(-1.5 + r, 1.5 - r), rng.uniform(-1.5 + r, 1.5 - r),
                     rng.uniform(0.4 + r, 4.4 - r));
        bool ok = true;
        for (std::size_t j = 0; j < p.size() && ok; ++j)
          ok = (x - p.x[j]).norm() > r + p.radius[j] + 1e-3;
        if (!ok) continue;
        p.add_sphere(id++, c, x, d[c], rho[c]);
        break;
      }
    }
  return p;
}

struct PourResult {
  Particles p;
  double t_rest = 0, worst_pair = 0, worst_bed = 0;
};

PourResult run_pour(std::uint64_t seed) {
  PourResult out;
  Particles& p = out.p;
  p = paper_pour(seed);
  DemSpec s;  // defaults: E 50 GPa, nu 0.45, e 0.3, mu 0.5
  // EPSD rolling mu_r 0.1, eta_r 0.5, with torsion: without it a stone left spinning about the
  // bed normal keeps spinning (no law resists it) and the pile never comes to rest.
  s.stone_stone.rolling = RollingEpsd{0.1, 0.5, true};
  s.stone_bed = s.stone_stone;
  const DemModel m = make_dem_model(s, p);
  DemState st;
  const auto gravity = gravity_loads(p, Vec3(0, 0, -9.81));
  for (int k = 0; k < 1000; ++k) {
    advance(m, st, p, 0.01, gravity);
    double vmax = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      vmax = std::max({vmax, p.v[i].norm(), p.omega[i].norm() * p.radius[i]});
    if (st.t > 1.0 && vmax < 0.01) break;
  }
  out.t_rest = st.t;
  for (std::size_t i = 0; i < p.size(); ++i) {
    out.worst_bed = std::max(out.worst_bed, (p.radius[i] - p.x[i].z()) / p.radius[i]);
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double ov = p.radius[i] + p.radius[j] - (p.x[i] - p.x[j]).norm();
      out.worst_pair = std::max(out.worst_pair, ov / std::min(p.radius[i], p.radius[j]));
    }
  }
  return out;
}

TEST(DryPour, PaperGradationComesToRestOnTheBedRepeatably) {
  // Acceptance (issue 3): rest, nobody below the bed, overlaps <= 1 % of the smaller radius,
  // same seed -> identical pile.
  const PourResult a = run_pour(1), b = run_pour(1);
  double zmax = 0;
  for (std::size_t i = 0; i < a.p.size(); ++i) zmax = std::max(zmax, a.p.x[i].z());
  std::printf(
      "pour: rest at t = %.2f s, max pair overlap %.4f %% of r_min, max bed overlap "
      "%.4f %% of r, highest centre %.3f m\n",
      a.t_rest, 100 * a.worst_pair, 100 * a.worst_bed, zmax);
  EXPECT_LT(a.t_rest, 9.99) << "did not come to rest";
  EXPECT_LT(a.worst_pair, 0.01);
  EXPECT_LT(a.worst_bed, 0.01);
  for (std::size_t i = 0; i < a.p.size(); ++i) {
    EXPECT_GT(a.p.x[i].z(), 0.0) << "stone " << i << " below the bed";
    ASSERT_EQ(a.p.x[i], b.p.x[i]) << "not repeatable, stone " << i;
  }
}

}  // namespace
}  // namespace riprap::dem::test

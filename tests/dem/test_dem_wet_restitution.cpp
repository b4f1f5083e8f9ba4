// Restitution under water (issue 11, defect 4). The integrator moves m + m_a against contact
// forces (added mass, CFDEM `nve/sphere/addedMass`), so the Tsuji damping g_n ~ sqrt(m*) must
// use the same effective masses, or a wet collision rebounds with e(m*_dry / m*_wet) != e
// (0.3335 for the scene default 0.3 at C_a = 0.5, rock in water). The scene's restitution is
// the coefficient of a head-on collision in still water (docs/dem.md, "Restitution").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dem/advance.hpp"

namespace riprap::dem {
namespace {

constexpr double kRhoW = 1000.0, kD = 0.2, kRho = 2650.0;

struct Outcome {
  double e = 0.0;         ///< -(v1' - v2') / (v1 - v2) from the velocities just outside contact
  double duration = 0.0;  ///< contact duration [s]
  double tau_min = 0.0;   ///< shortest drag relaxation time (m + m_a) / beta seen [s]
};

/// Two rock spheres closing head-on at 2 m/s in still water (no gravity: a horizontal
/// collision), quadratic drag C_D = 0.44 (Newton regime) and added mass C_a rho V; dry when
/// `wet` is false.
Outcome collide(double e, bool wet) {
  Particles p;
  p.add_sphere(0, 0, Vec3(-0.1005, 0, 0), kD, kRho);
  p.add_sphere(1, 0, Vec3(0.1005, 0, 0), kD, kRho);
  p.v[0] = Vec3(1, 0, 0);
  p.v[1] = Vec3(-1, 0, 0);
  DemSpec s;
  s.stone_stone = {e, 0.5, false, false, RollingNone{}};
  s.bed.reset();
  const DemModel m = make_dem_model(s, p);
  DemState st;
  const double vol = kPi * kD * kD * kD / 6.0, area = 0.25 * kPi * kD * kD;
  double tau_min = 1e300;
  const auto loads = [&](std::size_t i, const Vec3&, const Vec3& v, double) {
    ParticleLoad l;
    if (!wet) return l;
    l.drag_coeff = 0.5 * kRhoW * 0.44 * area * v.norm();  // F_D = beta (0 - v)
    l.added_mass = 0.5 * kRhoW * vol;
    if (l.drag_coeff > 0.0) tau_min = std::min(tau_min, (p.mass[i] + l.added_mass) / l.drag_coeff);
    return l;
  };
  const auto gap = [&] { return (p.x[1] - p.x[0]).norm() - kD; };
  double v_rel_in = 0.0, t_in = 0.0;
  const double dt = 2e-6;  // sampling interval, well below the ~0.2 ms contact
  for (int k = 0; k < 100000; ++k) {
    const double before = p.v[1].x() - p.v[0].x();
    const double g0 = gap();
    advance(m, st, p, dt, loads);
    if (g0 > 0.0 && gap() <= 0.0) {
      v_rel_in = before;
      t_in = st.t;
    }
    if (t_in > 0.0 && gap() > 0.0) {
      const double v_rel_out = p.v[1].x() - p.v[0].x();
      return {-v_rel_out / v_rel_in, st.t - t_in, tau_min};
    }
  }
  ADD_FAILURE() << "no separation";
  return {};
}

TEST(WetRestitution, HeadOnCollisionInStillWaterGivesTheSceneRestitution) {
  for (double e : {0.3, 0.6, 0.9}) {
    const Outcome wet = collide(e, true), dry = collide(e, false);
    // Drag acts on both stones for the contact duration plus one sampling interval on each side:
    // it changes the relative speed by at most (duration + 2 dt) / tau_min of it (Newton drag,
    // both stones slowing), here below 3e-4, a tenth of the 1 % tolerance.
    const double drag_share = (wet.duration + 4e-6) / wet.tau_min;
    std::printf("e = %.2f: wet %.5f (contact %.3g ms, drag share < %.2g), dry %.5f\n", e, wet.e,
                1e3 * wet.duration, drag_share, dry.e);
    EXPECT_LT(drag_share, 1e-3);
    EXPECT_NEAR(wet.e, e, 0.01 * e) << "wet, e = " << e;
    EXPECT_NEAR(dry.e, e, 3e-4) << "dry, e = " << e;  // as the Chung & Ooi tests
  }
}

}  // namespace
}  // namespace riprap::dem

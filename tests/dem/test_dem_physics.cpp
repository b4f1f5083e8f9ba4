// Contact-law properties and conservation checks of the DEM core.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "dem_test_util.hpp"

namespace riprap::dem::test {
namespace {

const auto kNoLoad = [](std::size_t, const Vec3&, const Vec3&, double) { return ParticleLoad{}; };

TEST(ContactLaw, EffectivePropertiesAndStepEstimatesMatchOracles) {
  // Johnson (1985) effective moduli: Y = 50 GPa, nu = 0.45 both sides: Y* = 3.1348e10, G*
  // = 5.5617e9 Pa, beta(0.3) = -0.35786. d = 0.075 m, rho 2650: Rayleigh 4.862e-5 s, LIGGGHTS Hertz
  // estimate 2.83e-4 s at v = 2 m/s; elastic pair contact time 2.14e-4 s at 2 m/s.
  const ElasticMaterial rock{5e10, 0.45};
  const HertzMindlin hm = make_hertz_mindlin(rock, rock, ContactSpec{});
  EXPECT_NEAR(hm.youngs_eff, 3.1348e10, 1e-4 * 3.1348e10);
  EXPECT_NEAR(hm.shear_eff, 5.5617e9, 1e-4 * 5.5617e9);
  EXPECT_NEAR(hm.beta, -0.35786, 1e-5);
  const CriticalDt c = critical_dt(hm, rock, 0.0375, 2650, 2.0);
  EXPECT_NEAR(c.rayleigh, 4.862e-5, 0.001 * 4.862e-5);
  EXPECT_NEAR(c.hertz, 2.83e-4, 0.005 * 2.83e-4);
  const double m = 2650 * sphere_volume(0.075);
  EXPECT_NEAR(hertz_contact_time(hm.youngs_eff, 0.01875, 0.5 * m, 2.0), 2.14e-4, 0.005 * 2.14e-4);
  // Rigid plane: Y* = Y / (1 - nu^2) = 6.27e10 Pa (Johnson 1985).
  const ElasticMaterial rigid{std::numeric_limits<double>::infinity(), 0.45};
  EXPECT_NEAR(make_hertz_mindlin(rock, rigid, ContactSpec{}).youngs_eff, 6.27e10, 0.001 * 6.27e10);
}

TEST(ContactLaw, HertzForceVanishesAtZeroOverlapAndBadInputIsRefused) {
  const ElasticMaterial rock{5e10, 0.45};
  const HertzMindlin hm = make_hertz_mindlin(rock, rock, ContactSpec{});
  ContactHistory h;
  const ContactGeom g{Vec3::UnitZ(), 0.0,          0.05,         1.0,  0.1, 0.1,
                      Vec3::Zero(),  Vec3::Zero(), Vec3::Zero(), 0.01, 0.01};
  EXPECT_EQ(contact_force(hm, g, h, 1e-5).force.norm(), 0.0);
  ContactSpec bad;
  bad.restitution = 0.0;
  EXPECT_THROW(make_hertz_mindlin(rock, rock, bad), InputError);
  bad.restitution = 0.5;
  bad.friction = -1;
  EXPECT_THROW(make_hertz_mindlin(rock, rock, bad), InputError);
}

TEST(ContactLaw, TangentialSpringLoadingUnloadingHistory) {
  // Mindlin (1949) no-slip tangential stiffness k_t = 8 G* a, a = sqrt(R* d_n), truncated at
  // mu F_n (Coulomb); on reversal the spring unloads with the same k_t from the slip value
  // (Mindlin & Deresiewicz 1953, in the no-slip form of LIGGGHTS `tangential_model_history.h`). e =
  // 1: no damping. Al alloy sphere R = 0.1 m on a rigid plane, d_n = 1e-5 m: G* = E / (2 (2 - nu)(1
  // + nu)) = 1.5837e10 Pa, k_t = 1.2670e8 N/m, F_n = 4/3 Y* sqrt(R) d^1.5 = 1025.6 N, mu F_n =
  // 307.7 N.
  const ElasticMaterial al{70e9, 0.30}, rigid{std::numeric_limits<double>::infinity(), 0.30};
  ContactSpec spec;
  spec.restitution = 1.0;
  spec.friction = 0.3;
  const HertzMindlin hm = make_hertz_mindlin(al, rigid, spec);
  const double kt = 1.2670e8, fmax = 307.7, dt = 1e-6;
  ContactHistory h;
  ContactGeom g{Vec3::UnitZ(), 1e-5,         0.1,          11.3,  0.1, 0.0,
                Vec3::Zero(),  Vec3::Zero(), Vec3::Zero(), 0.113, 0.0};
  const auto push = [&](double du) {  // tangential displacement du [m] in one step
    g.v_rel = Vec3(du / dt, 0, 0);
    return contact_force(hm, g, h, dt);
  };
  ContactForce c = push(0.0);
  EXPECT_NEAR(c.normal, 1025.6, 0.5);
  c = push(1e-6);  // loading: F_t = -k_t u
  EXPECT_NEAR(c.force.x(), -kt * 1e-6, 1e-3 * kt * 1e-6);
  EXPECT_FALSE(c.sliding);
  c = push(4e-6);  // beyond mu F_n / k_t = 2.43 um: slip at the Coulomb limit
  EXPECT_NEAR(c.force.x(), -fmax, 0.5);
  EXPECT_TRUE(c.sliding);
  c = push(-1e-6);  // unloading: F_t = -mu F_n + k_t * 1 um, elastic again
  EXPECT_NEAR(c.force.x(), -fmax + kt * 1e-6, 0.5);
  EXPECT_FALSE(c.sliding);
  c = push(-6e-6);  // reversed slip
  EXPECT_NEAR(c.force.x(), fmax, 0.5);
  // Rotating the normal keeps the history in the new tangent plane.
  g.n = Vec3(std::sin(0.1), 0, std::cos(0.1));
  push(0.0);
  EXPECT_NEAR(h.shear.dot(g.n), 0.0, 1e-18);
}

/// Spheres in a closed box without gravity: walls on x, y, bed below, all at rest initially
/// apart from the given velocities (z = const, so nothing reaches the open top).
struct Box {
  Particles p;
  DemModel m;
  DemState st;
  double energy() const {
    double e = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      e += 0.5 * p.mass[i] * p.v[i].squaredNorm() + 0.5 * p.inertia[i] * p.omega[i].squaredNorm();
    return e;
  }
};

Box make_box(double e, double mu, double dt) {
  Box b;
  const double R = 0.05;
  const Vec3 x[6] = {{-0.2, -0.2, 0.2}, {0.0, -0.2, 0.2}, {0.2, -0.2, 0.2},
                     {-0.2, 0.15, 0.2}, {0.0, 0.15, 0.2}, {0.2, 0.15, 0.2}};
  const Vec3 v[6] = {{1.3, 0.4, 0},   {-0.7, 1.1, 0}, {0.5, -1.2, 0},
                     {-1.0, -0.3, 0}, {0.9, 0.8, 0},  {-0.4, -1.0, 0}};
  for (int k = 0; k < 6; ++k) {
    b.p.add_sphere(k, 0, x[k], 2 * R, 2650);
    b.p.v[k] = v[k];
  }
  DemSpec s = collision_spec({5e10, 0.45, 2650}, e, mu, dt, true);
  s.bed_material = s.stone;
  s.walls = {-0.35, 0.35, -0.35, 0.35};
  s.stone_wall = s.stone_stone;
  b.m = make_dem_model(s, b.p);
  return b;
}

TEST(Conservation, ElasticFrictionlessEnergyOver1000Collisions) {
  // e = 1, mu = 0: the law is conservative, so total kinetic energy between collisions must
  // return to its start value; velocity Verlet keeps the error bounded (Hairer, Lubich &
  // Wanner 2006, ch. IX). Acceptance: drift < 1e-6 relative over >= 1000 collisions.
  Box b = make_box(1.0, 0.0, 5e-7);
  const double e0 = b.energy();
  int collisions = 0;
  double worst = 0;
  std::vector<Vec3> v_prev = b.p.v;
  std::int64_t contact_steps = 0, free_steps = 0;
  for (int k = 0; collisions < 1000 && k < 200000; ++k) {
    const AdvanceStats s = advance(b.m, b.st, b.p, 2e-3, kNoLoad);
    contact_steps += s.contact_substeps;
    free_steps += s.free_substeps;
    for (std::size_t i = 0; i < b.p.size(); ++i)
      collisions += (b.p.v[i] - v_prev[i]).norm() > 1e-9 && !b.st.touching[i];
    v_prev = b.p.v;
    if (b.st.contacts == 0) worst = std::max(worst, std::abs(b.energy() / e0 - 1));
  }
  std::printf(
      "elastic box: %d collision events, t = %.1f s, max |E/E0 - 1| = %.3e, "
      "contact substeps %lld, free substeps %lld\n",
      collisions, b.st.t, worst, static_cast<long long>(contact_steps),
      static_cast<long long>(free_steps));
  EXPECT_GE(collisions, 1000);
  EXPECT_LT(worst, 1e-6);
}

TEST(Conservation, DampedFrictionalEnergyNeverGrows) {
  Box b = make_box(0.3, 0.5, 0.0);
  const double e0 = b.energy();
  double last = e0;
  for (int k = 0; k < 2000; ++k) {
    advance(b.m, b.st, b.p, 2e-3, kNoLoad);
    if (b.st.contacts != 0) continue;
    const double e = b.energy();
    EXPECT_LE(e, last * (1 + 1e-12)) << "energy grew at t = " << b.st.t;
    last = e;
  }
  // Restitution 0.3 keeps 9 % of the normal energy per impact and friction takes more: after
  // 4 s of collisions at least half the initial energy is gone.
  EXPECT_LT(last, 0.5 * e0);
}

TEST(Conservation, PairCollisionConservesMomentumToRoundOff) {
  // Oblique, spinning collision with friction and EPSD rolling: forces are equal and opposite
  // and torques satisfy tau_i + tau_j = -(c_i + c_j) n x F_t = -(x_i - x_j) x F_t, so linear
  // and angular momentum (about the origin) are conserved exactly (Newton's third law).
  Particles p;
  p.add_sphere(0, 0, Vec3(0, 0, 0), 0.2, 2650);
  p.add_sphere(1, 0, Vec3(0.19, 0.03, 0.01), 0.12, 2700);
  p.v[0] = Vec3(1.0, 0.2, -0.1);
  p.v[1] = Vec3(-2.0, 0.5, 0.3);
  p.omega[0] = Vec3(3, -1, 2);
  p.omega[1] = Vec3(-5, 4, 1);
  DemSpec s = collision_spec({5e10, 0.45, 2650}, 0.3, 0.5, 0.0, false);
  s.stone_stone.rolling = RollingEpsd{0.1, 0.5};
  const DemModel m = make_dem_model(s, p);
  DemState st;
  const auto momenta = [&] {
    Vec3 P = Vec3::Zero(), L = Vec3::Zero();
    for (std::size_t i = 0; i < 2; ++i) {
      P += p.mass[i] * p.v[i];
      L += p.mass[i] * p.x[i].cross(p.v[i]) + p.inertia[i] * p.omega[i];
    }
    return std::pair{P, L};
  };
  const auto [P0, L0] = momenta();
  bool touched = false;
  for (int k = 0; k < 2000; ++k) {
    advance(m, st, p, 1e-5, kNoLoad);
    touched |= st.contacts > 0;
  }
  const auto [P1, L1] = momenta();
  EXPECT_TRUE(touched);
  EXPECT_GT((p.v[1] - Vec3(-2.0, 0.5, 0.3)).norm(), 0.1) << "the collision changed velocities";
  EXPECT_LT((P1 - P0).norm(), 1e-13 * P0.norm());
  EXPECT_LT((L1 - L0).norm(), 1e-12 * (L0.norm() + P0.norm()));
}

TEST(Walls, SphereRollsDownSlopedBedAtFiveSevenths) {
  // Rolling without slip down a slope theta (mu >= 2/7 tan theta): a = 5/7 g sin(theta)
  // (rigid-body dynamics of a solid sphere, e.g. Goldstein). theta = 20 deg, mu = 0.5.
  const double th = 20 * kPi / 180, R = 0.1, g = 9.81;
  Particles p;
  const BedPlane bed = sloped_bed(20);
  p.add_sphere(0, 0, R * bed.normal, 2 * R, 2650);
  DemSpec s = collision_spec({5e10, 0.45, 2650}, 0.3, 0.5, 0.0, true);
  s.bed = bed;
  s.bed_material = s.stone;
  const DemModel m = make_dem_model(s, p);
  DemState st;
  const auto gravity = gravity_loads(p, Vec3(0, 0, -g));
  for (int k = 0; k < 500; ++k) advance(m, st, p, 1e-3, gravity);
  const Vec3 down(std::cos(th), 0, -std::sin(th));
  const double s_ref = 0.5 * 5.0 / 7.0 * g * std::sin(th) * 0.25;
  const double travelled = (p.x[0] - R * bed.normal).dot(down);
  std::printf("slope: travelled %.5f m (5/7 rule %.5f m), omega_y %.3f (v/R %.3f)\n", travelled,
              s_ref, p.omega[0].y(), p.v[0].norm() / R);
  EXPECT_NEAR(travelled, s_ref, 0.01 * s_ref);
  EXPECT_NEAR(p.omega[0].y(), p.v[0].norm() / R, 0.01 * p.v[0].norm() / R);
  EXPECT_TRUE(st.touching[0]);
}

TEST(Walls, RollingResistanceStopsARollingSphere) {
  // Ai et al. (2011): with EPSD the rolling torque is capped at mu_r R* F_n, so a sphere rolling
  // at v0 on a flat bed decelerates by 5/7 mu_r g and stops after v0^2 / (2 * 5/7 mu_r g)
  // (torque mu_r R m g against the rolling inertia 7/5 m R^2); without resistance it rolls on.
  const double R = 0.1, g = 9.81, v0 = 0.5, mu_r = 0.1;
  // CDT applies the same torque mu_r (k_n d_n) R* = mu_r R m g while rolling (LIGGGHTS
  // `rolling_model_cdt.h`), so the same stopping distance; near rest it chatters (torque flips with
  // w), so the final speed is only small, not zero.
  for (int model = 0; model < 3; ++model) {  // none, epsd, cdt
    Particles p;
    p.add_sphere(0, 0, Vec3(0, 0, R - 2e-6), 2 * R, 2650);
    p.v[0] = Vec3(v0, 0, 0);
    p.omega[0] = Vec3(0, v0 / R, 0);
    DemSpec s = collision_spec({5e10, 0.45, 2650}, 0.3, 0.5, 0.0, true);
    if (model == 1) s.stone_bed.rolling = RollingEpsd{mu_r, 0.5};
    if (model == 2) s.stone_bed.rolling = RollingCdt{mu_r};
    const DemModel m = make_dem_model(s, p);
    DemState st;
    const auto gravity = gravity_loads(p, Vec3(0, 0, -g));
    for (int k = 0; k < 1000; ++k) advance(m, st, p, 1e-3, gravity);
    const double d_stop = v0 * v0 / (2 * 5.0 / 7.0 * mu_r * g);
    std::printf("rolling model %d: x %.4f m (stopping distance %.4f m), v %.2e\n", model,
                p.x[0].x(), d_stop, p.v[0].norm());
    if (model == 0) {
      EXPECT_NEAR(p.v[0].x(), v0, 0.01 * v0);
    } else {
      EXPECT_LT(p.v[0].norm(), model == 1 ? 1e-3 : 2e-2);
      EXPECT_NEAR(p.x[0].x(), d_stop, 0.02 * d_stop);
    }
  }
}

}  // namespace
}  // namespace riprap::dem::test

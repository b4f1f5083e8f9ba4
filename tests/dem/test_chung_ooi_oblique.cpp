// Chung & Ooi (2011), Granular Matter 13:643-656, tests 4-8 (oblique impacts, spin), as laid
// out in the LIGGGHTS-PFM and yade re-implementations of the tests. Rigid-body sliding limits (Maw,
// Barber & Fawcett 1976; Wu, Thornton & Li 2003): when the contact slides throughout, the
// tangential impulse is mu (1 + e) m v_n, so the contact-point tangential velocity changes by 3.5
// mu (1 + e) v_n.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "dem_test_util.hpp"

namespace riprap::dem::test {
namespace {

struct Rebound {
  Vec3 v, omega;
};

/// Sphere of radius R touching the rigid bed at t = 0 with velocity (vt, 0, -vn), spin wy.
Rebound plane_impact(const CoMaterial& mat, double R, double vt, double vn, double wy, double e,
                     double mu, double dt, bool limit_force = false, bool limit_total = false) {
  Particles p;
  p.add_sphere(0, 0, Vec3(0, 0, R), 2 * R, mat.rho);
  p.v[0] = Vec3(vt, 0, -vn);
  p.omega[0] = Vec3(0, wy, 0);
  const DemModel m =
      make_dem_model(collision_spec(mat, e, mu, dt, true, limit_force, limit_total), p);
  DemState st;
  const Impact imp = run_impact(
      m, st, p, dt, 10000000, [&] { return R - p.x[0].z(); }, [] { return 0.0; });
  EXPECT_GT(imp.duration, 0.0);
  return {p.v[0], p.omega[0]};
}

/// Contact-point tangential velocity of a sphere of radius R touching a plane below it.
double contact_point_vx(const Rebound& r, double R) {
  return r.v.x() - R * r.omega.y();
}

TEST(ChungOoi, Test4ObliqueImpactConstantSpeed) {
  // |v| = 3.9 m/s at theta from the normal, R = 2.5 mm, e = 0.98, mu = 0.092, dt 2e-8 s.
  // Sliding (tan theta > 3.5 mu (1 + e), theta > 32.5 deg): e_t = 1 - mu (1 + e) cot theta,
  // omega' = 2.5 mu (1 + e) v cos theta / R (Chung & Ooi 2011, test 4).
  const double R = 2.5e-3, v = 3.9, e = 0.98, mu = 0.092;
  const double theta_t = std::atan(3.5 * mu * (1 + e)) * 180 / kPi;
  EXPECT_NEAR(theta_t, 32.5, 0.05);
  for (const CoMaterial mat : {CoMaterial{380e9, 0.23, 4000}, CoMaterial{70e9, 0.33, 2700}}) {
    for (int deg = 5; deg <= 85; deg += 5) {
      const double th = deg * kPi / 180;
      const Rebound r = plane_impact(mat, R, v * std::sin(th), v * std::cos(th), 0, e, mu, 2e-8);
      const double et = r.v.x() / (v * std::sin(th));
      const double et_slide = 1 - mu * (1 + e) / std::tan(th);
      const double w_slide = 2.5 * mu * (1 + e) * v * std::cos(th) / R;
      const bool match = std::abs(et - et_slide) < 0.01 * std::abs(et_slide) &&
                         std::abs(r.omega.y() - w_slide) < 0.01 * w_slide;
      std::printf("test4 E %.3g theta %2d: e_t %.4f (sliding %.4f) omega %.2f (sliding %.2f)\n",
                  mat.E, deg, et, et_slide, r.omega.y(), w_slide);
      if (deg > theta_t) {
        EXPECT_TRUE(match) << "sliding regime, theta = " << deg;
        EXPECT_NEAR(r.v.z() / (v * std::cos(th)), e, 0.002) << "normal restitution";
      }
    }
    // Transition: the contact-point velocity at separation changes sign at the angle where
    // sliding just lasts the whole contact; bisect for it.
    double lo = 20, hi = 45;
    for (int it = 0; it < 20; ++it) {
      const double mid = 0.5 * (lo + hi), th = mid * kPi / 180;
      const Rebound r = plane_impact(mat, R, v * std::sin(th), v * std::cos(th), 0, e, mu, 2e-8);
      (contact_point_vx(r, R) > 0 ? hi : lo) = mid;
    }
    std::printf("test4 E %.3g transition %.3f deg (rigid-body 32.5)\n", mat.E, lo);
    EXPECT_NEAR(lo, theta_t, 0.01 * theta_t) << "transition angle";
  }
}

TEST(ChungOoi, Test5ObliqueImpactConstantNormalSpeed) {
  // v_n = 5 m/s, e = 1, mu = 0.3, R = 1e-5 m, dt 1e-10 s. Theta = v_t / (mu v_n). Sliding
  // (Theta > 7): contact-point rebound (v_t' - R w') / (mu v_n') = Theta - 7, spin
  // R w' / (mu v_n) = 5 (PFM `nravlimit` -5 in its sign convention). The LIGGGHTS lever arm
  // R - d_n/2 (LIGGGHTS `tangential_model_history.h`) lowers the spin by the force-weighted mean
  // overlap: for a half-sine Hertz pulse <d>_F = c d_max, c = [G(7/4)/G(9/4)] / [G(5/4)/G(7/4)] =
  // 0.822, so the rigid-body limits become spin = 5 (1 - eps), rebound = Theta - 7 + 5 eps, eps = c
  // d_max/2R.
  const double R = 1e-5, vn = 5.0, mu = 0.3;
  for (const CoMaterial mat : {CoMaterial{208e9, 0.30, 7850}, CoMaterial{1e9, 0.40, 1400}}) {
    const double mass = mat.rho * 4.0 / 3.0 * kPi * R * R * R;
    const double ystar = mat.E / (1 - mat.nu * mat.nu);
    const double d_max = std::pow(15 * mass * vn * vn / (16 * ystar * std::sqrt(R)), 0.4);
    const double eps = 0.822 * d_max / (2 * R);
    for (double vt : {12.0, 15.0, 18.0, 21.0}) {
      const Rebound r = plane_impact(mat, R, vt, vn, 0, 1.0, mu, 1e-10);
      const double theta = vt / (mu * vn);
      const double angle = contact_point_vx(r, R) / (mu * r.v.z());
      const double spin = R * r.omega.y() / (mu * vn);
      std::printf(
          "test5 E %.3g Theta %.2f: rebound %.4f (rigid %.4f, arm-corrected %.4f) "
          "spin %.4f (rigid 5, corrected %.4f)\n",
          mat.E, theta, angle, theta - 7, theta - 7 + 5 * eps, spin, 5 * (1 - eps));
      EXPECT_NEAR(angle, theta - 7 + 5 * eps, 0.01 * (theta - 7)) << "v_t = " << vt;
      EXPECT_NEAR(spin, 5 * (1 - eps), 0.01 * 5) << "v_t = " << vt;
      EXPECT_NEAR(spin, 5.0, 0.015 * 5) << "rigid-body limit, v_t = " << vt;
    }
  }
}

/// beta = -v_cp' / v_cp of the contact point; sliding limit -1 + 3.5 mu (1 + e) v_n / (R w0).
double beta_slide(double mu, double e, double vn, double R, double w0) {
  return -1 + 3.5 * mu * (1 + e) * vn / (R * w0);
}

TEST(ChungOoi, Test6SpinningImpactOnPlane) {
  // v_n = 0.2 m/s, v_t = 0, spin w0, R = 0.1 m, e = 0.5, mu = 0.4, dt 5e-7 s; sliding
  // throughout for w0 > 3.5 mu (1 + e) v_n / R = 4.2 rad/s (Chung & Ooi 2011, test 6).
  // Tests 6-8 run with limit_force on: with viscous attraction (off) the LIGGGHTS Coulomb limit
  // mu |F_n| also acts during the tensile end of the contact, so the friction impulse exceeds
  // mu (1 + e) m v_n (by 18 % at e = 0.5), which the rigid-body limit does not allow. With the
  // limit on, e in the formula is the restitution actually produced (0.5503, from integrating the
  // damped Hertz law with F_n >= 0). They also cap spring + damping together (limit_total, the
  // LAMMPS mindlin form): in the LIGGGHTS form the tangential damping of a fast-slipping contact is
  // not capped while the spring is still short, and the friction impulse exceeds the limit (printed
  // below).
  const double R = 0.1, vn = 0.2, e = 0.5, mu = 0.4;
  for (const CoMaterial mat : {CoMaterial{70e9, 0.33, 2700}, CoMaterial{2.5e9, 0.40, 1000}}) {
    for (double w0 : {6.0, 8.0, 10.0, 12.0, 14.0, 21.0}) {
      const Rebound r = plane_impact(mat, R, 0, vn, w0, e, mu, 5e-7, true, true);
      const double beta = -contact_point_vx(r, R) / (-R * w0), e_out = r.v.z() / vn;
      const double ref = beta_slide(mu, e_out, vn, R, w0);
      const Rebound rl = plane_impact(mat, R, 0, vn, w0, e, mu, 5e-7, true, false);
      std::printf("test6 E %.3g w0 %.1f: e_out %.4f beta %.4f (sliding %.4f; LIGGGHTS form %.4f)\n",
                  mat.E, w0, e_out, beta, ref, -contact_point_vx(rl, R) / (-R * w0));
      EXPECT_NEAR(e_out, 0.5503, 0.002) << "limit_force restitution of the damped Hertz law";
      EXPECT_NEAR(beta, ref, 0.01 * std::abs(ref)) << "w0 = " << w0;
    }
  }
}

/// Sphere 0 (radius R1) above sphere 1 (radius R2, density x heavy), touching at t = 0; sphere 0
/// moves down at vn with spin w0 about y, sphere 1 moves up at vn2 with spin w2.
Rebound pair_spin_impact(const CoMaterial& mat, double R1, double R2, double heavy, double vn,
                         double vn2, double w0, double w2, double e, double mu, double dt) {
  Particles p;
  p.add_sphere(0, 0, Vec3(0, 0, R1), 2 * R1, mat.rho);
  p.add_sphere(1, 0, Vec3(0, 0, -R2), 2 * R2, mat.rho * heavy);
  p.v[0] = Vec3(0, 0, -vn);
  p.v[1] = Vec3(0, 0, vn2);
  p.omega[0] = Vec3(0, w0, 0);
  p.omega[1] = Vec3(0, w2, 0);
  const DemModel m = make_dem_model(collision_spec(mat, e, mu, dt, false, true, true), p);
  DemState st;
  run_impact(
      m, st, p, dt, 10000000, [&] { return R1 + R2 - (p.x[0] - p.x[1]).norm(); },
      [] { return 0.0; });
  return {p.v[0] - p.v[1], p.omega[0]};
}

TEST(ChungOoi, Test7TwoSpinningSpheres) {
  // Identical spheres R = 0.1 m at +-0.2 m/s, equal spin vectors w0 (contact points move in
  // opposite directions), e = 0.5, mu = 0.4, dt 5e-7 s. By symmetry the contact plane is at
  // rest, so each sphere obeys the test-6 limits: beta = -1 + 3.5 mu (1 + e) v_n / (R w0) for
  // w0 > 4.2 rad/s (Chung & Ooi 2011, test 7). beta from sphere 0's contact point (below its
  // centre).
  const double R = 0.1, vn = 0.2, e = 0.5, mu = 0.4;
  for (const CoMaterial mat : {CoMaterial{70e9, 0.33, 2700}, CoMaterial{120e9, 0.35, 8900}}) {
    for (double w0 : {6.0, 10.0, 14.0, 21.0}) {
      const Rebound r = pair_spin_impact(mat, R, R, 1.0, vn, vn, w0, w0, e, mu, 5e-7);
      const double vcp = 0.5 * r.v.x() - R * r.omega.y();  // relative to the contact plane
      const double beta = -vcp / (-R * w0), e_out = r.v.z() / (2 * vn);
      const double ref = beta_slide(mu, e_out, vn, R, w0);
      std::printf("test7 E %.3g w0 %.1f: e_out %.4f beta %.4f (sliding %.4f)\n", mat.E, w0, e_out,
                  beta, ref);
      EXPECT_NEAR(beta, ref, 0.01 * std::abs(ref)) << "w0 = " << w0;
    }
  }
}

TEST(ChungOoi, Test8SpheresOfDifferentSize) {
  // R1 = 0.1 m at 0.2 m/s with spin w0 onto R2 = 0.5 m at rest with density x 1000 (PFM case
  // B, same material), e = 0.5, mu = 0.4: test-6 limits with R = R1 (Chung & Ooi 2011, test 8).
  const double R1 = 0.1, R2 = 0.5, vn = 0.2, e = 0.5, mu = 0.4;
  for (const CoMaterial mat : {CoMaterial{70e9, 0.33, 2700}, CoMaterial{2.5e9, 0.40, 1000}}) {
    for (double w0 : {6.0, 10.0, 14.0, 21.0}) {
      const Rebound r = pair_spin_impact(mat, R1, R2, 1000.0, vn, 0.0, w0, 0.0, e, mu, 5e-7);
      const double beta = -(r.v.x() - R1 * r.omega.y()) / (-R1 * w0), e_out = r.v.z() / vn;
      const double ref = beta_slide(mu, e_out, vn, R1, w0);
      std::printf("test8 E %.3g w0 %.1f: e_out %.4f beta %.4f (sliding %.4f)\n", mat.E, w0, e_out,
                  beta, ref);
      EXPECT_NEAR(beta, ref, 0.01 * std::abs(ref)) << "w0 = " << w0;
    }
  }
}

}  // namespace
}  // namespace riprap::dem::test

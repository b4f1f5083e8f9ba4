// Chung & Ooi (2011), Granular Matter 13:643-656, tests 1-3 (normal impacts), as laid out in
// the LIGGGHTS-PFM re-implementation of the tests; analytic Hertz values from Johnson (1985):
//   d_max = [15 m* v0^2 / (16 E* sqrt(R*))]^(2/5),  F_max = 4/3 E* sqrt(R*) d_max^(3/2),
//   t_c = 2.9432 d_max / v0.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "dem_test_util.hpp"

namespace riprap::dem::test {
namespace {

struct Hertz {
  double d_max, f_max, t_c;
};
Hertz hertz_analytic(double e_eff, double r_eff, double m_eff, double v0) {
  const double d = std::pow(15.0 * m_eff * v0 * v0 / (16.0 * e_eff * std::sqrt(r_eff)), 0.4);
  return {d, 4.0 / 3.0 * e_eff * std::sqrt(r_eff) * std::pow(d, 1.5), 2.9432 * d / v0};
}

/// Two identical spheres approaching at +-v (test 1), starting just touching.
Impact pair_impact(const CoMaterial& mat, double radius, double v, double e, double dt,
                   DemModel* model_out = nullptr) {
  Particles p;
  p.add_sphere(0, 0, Vec3(-radius, 0, 0), 2 * radius, mat.rho);
  p.add_sphere(1, 0, Vec3(radius, 0, 0), 2 * radius, mat.rho);
  p.v[0] = Vec3(v, 0, 0);
  p.v[1] = Vec3(-v, 0, 0);
  const DemModel m = make_dem_model(collision_spec(mat, e, 0.35, dt, false), p);
  if (model_out) *model_out = m;
  DemState st;
  return run_impact(
      m, st, p, dt, 100000, [&] { return 2 * radius - (p.x[1] - p.x[0]).norm(); },
      [&] { return st.force[0].norm(); });
}

/// A sphere falling onto the rigid bed at speed v (tests 2 and 3); returns the impact and the
/// rebound speed through `v_out`.
Impact wall_impact(const CoMaterial& mat, double radius, double v, double e, double dt,
                   bool limit_force, double* v_out) {
  Particles p;
  p.add_sphere(0, 0, Vec3(0, 0, radius), 2 * radius, mat.rho);
  p.v[0] = Vec3(0, 0, -v);
  const DemModel m = make_dem_model(collision_spec(mat, e, 0.0, dt, true, limit_force), p);
  DemState st;
  Impact imp = run_impact(
      m, st, p, dt, 1000000, [&] { return radius - p.x[0].z(); },
      [&] { return st.force[0].norm(); });
  if (v_out) *v_out = p.v[0].z();
  return imp;
}

// The analytic Hertz values against the printed oracle (0.5 %), then the simulated impact
// against the analytic values (1 %, the acceptance of tests 1-2).
void expect_hertz_impact(const Impact& imp, const Hertz& h, double d_ref, double f_ref,
                         double t_ref, double E) {
  EXPECT_NEAR(h.d_max, d_ref, 0.005 * d_ref);  // our formula vs the printed oracle
  EXPECT_NEAR(h.f_max, f_ref, 0.005 * f_ref);
  EXPECT_NEAR(h.t_c, t_ref, 0.005 * t_ref);
  std::printf("E %.3g: d_max %.5g (%.5g) F_max %.5g (%.5g) t_c %.5g (%.5g)\n", E, imp.max_overlap,
              h.d_max, imp.max_force, h.f_max, imp.duration, h.t_c);
  EXPECT_NEAR(imp.max_overlap, h.d_max, 0.01 * h.d_max) << "max overlap, E = " << E;
  EXPECT_NEAR(imp.max_force, h.f_max, 0.01 * h.f_max) << "max force, E = " << E;
  EXPECT_NEAR(imp.duration, h.t_c, 0.01 * h.t_c) << "contact duration, E = " << E;
}

TEST(ChungOoi, Test1PairNormalImpactGlassAndLimestone) {
  // Chung & Ooi 2011, test 1: R = 0.010 m, v = +-10 m/s, dt 1e-7 s; e = 1.
  struct Case {
    CoMaterial mat;
    double d_ref, f_ref, t_ref;  // analytic Hertz values [m, N, s]
  };
  const std::vector<Case> cases = {{{48e9, 0.20, 2800}, 274.1e-6, 10.70e3, 40.3e-6},
                                   {{20e9, 0.25, 2500}, 368.3e-6, 7.11e3, 54.2e-6}};
  for (const auto& c : cases) {
    DemModel m;
    const Impact imp = pair_impact(c.mat, 0.010, 10.0, 1.0, 1e-7, &m);
    const double mass = c.mat.rho * 4.0 / 3.0 * kPi * 1e-6;
    const auto& law = std::get<HertzMindlin>(m.stone_stone.law);
    const Hertz h = hertz_analytic(law.youngs_eff, 0.005, 0.5 * mass, 20.0);
    expect_hertz_impact(imp, h, c.d_ref, c.f_ref, c.t_ref, c.mat.E);
  }
}

TEST(ChungOoi, Test2SphereOnRigidPlane) {
  // Chung & Ooi 2011, test 2: R = 0.10 m, v = 0.2 m/s, dt 1e-7 s; rigid plane: E* = E/(1 - nu^2).
  struct Case {
    CoMaterial mat;
    double d_ref, f_ref, t_ref;
  };
  const std::vector<Case> cases = {{{70e9, 0.30, 2699}, 49.72e-6, 11.37e3, 731.6e-6},
                                   {{40e9, 0.35, 1800}, 52.12e-6, 7.23e3, 767e-6}};
  for (const auto& c : cases) {
    const Impact imp = wall_impact(c.mat, 0.10, 0.2, 1.0, 1e-7, false, nullptr);
    const double mass = c.mat.rho * 4.0 / 3.0 * kPi * 1e-3;
    const Hertz h = hertz_analytic(c.mat.E / (1 - c.mat.nu * c.mat.nu), 0.10, mass, 0.2);
    expect_hertz_impact(imp, h, c.d_ref, c.f_ref, c.t_ref, c.mat.E);
  }
}

TEST(ChungOoi, Test3RestitutionMatchesInputWithoutForceLimit) {
  // Chung & Ooi 2011, test 3: R = 2.5 mm, v = 3.9 m/s on a plane, dt 1e-8 s, limitForce off; the
  // beta(e) damping then returns e_out = e_in (the beta(e) relation is exact without the F_n >= 0
  // limit). Elastic references: Al oxide 8.09 um, 615 N, 6.10 us; cast iron 17.19 um, 507 N, 12.97
  // us.
  struct Case {
    CoMaterial mat;
    double d_ref, f_ref, t_ref;
  };
  const std::vector<Case> cases = {{{380e9, 0.23, 4000}, 8.09e-6, 615.0, 6.10e-6},
                                   {{100e9, 0.25, 7000}, 17.19e-6, 507.0, 12.97e-6}};
  for (const auto& c : cases) {
    for (double e : {0.2, 0.4, 0.6, 0.8, 1.0}) {
      double v_out = 0.0;
      const Impact imp = wall_impact(c.mat, 2.5e-3, 3.9, e, 1e-8, false, &v_out);
      std::printf("E %.3g e %.2f: e_out %.5f d %.4g F %.4g t %.4g\n", c.mat.E, e, v_out / 3.9,
                  imp.max_overlap, imp.max_force, imp.duration);
      EXPECT_NEAR(v_out / 3.9, e, 0.002) << "restitution, E = " << c.mat.E << " e = " << e;
      if (e == 1.0) {
        EXPECT_NEAR(imp.max_overlap, c.d_ref, 0.01 * c.d_ref) << "elastic max overlap";
        EXPECT_NEAR(imp.max_force, c.f_ref, 0.01 * c.f_ref) << "elastic max force";
        EXPECT_NEAR(imp.duration, c.t_ref, 0.01 * c.t_ref) << "elastic duration";
      }
    }
  }
}

TEST(ChungOoi, Test3RestitutionWithForceLimitMatchesTable) {
  // Restitution with limitForce on (integrated damped Hertz law; cf. Thornton et al. 2013): e_in ->
  // e_out (independent of v0, Y*, R*, m*), and the contact-time ratio to the elastic duration (on
  // column).
  struct Row {
    double e_in, e_out, t_ratio;
  };
  const std::vector<Row> rows = {
      {0.2, 0.3249, 1.215}, {0.3, 0.3971, 1.159}, {0.5, 0.5503, 1.086}, {0.9, 0.9020, 1.011}};
  const CoMaterial alox{380e9, 0.23, 4000};
  const double t_el = wall_impact(alox, 2.5e-3, 3.9, 1.0, 1e-8, true, nullptr).duration;
  for (const auto& r : rows) {
    double v_out = 0.0;
    const Impact imp = wall_impact(alox, 2.5e-3, 3.9, r.e_in, 1e-8, true, &v_out);
    std::printf("limit_force e_in %.2f: e_out %.5f t/t_el %.4f\n", r.e_in, v_out / 3.9,
                imp.duration / t_el);
    EXPECT_NEAR(v_out / 3.9, r.e_out, 0.002) << "limit_force restitution, e_in = " << r.e_in;
    EXPECT_NEAR(imp.duration / t_el, r.t_ratio, 0.01 * r.t_ratio) << "duration ratio";
  }
}

}  // namespace
}  // namespace riprap::dem::test

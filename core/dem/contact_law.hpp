#pragma once
// Hertz-Mindlin "no slip" contact law in the LIGGGHTS / EDEM form (`model hertz tangential
// history`), and the rolling-resistance slot (`none`, `cdt`, `epsd`). Formulas as coded in
// LIGGGHTS (`normal_model_hertz.h`, `tangential_model_history.h`); references:
//   Hertz normal force, Johnson (1985) Contact Mechanics; viscoelastic damping after Tsuji,
//   Tanaka & Ishida (1992) Powder Technol. 71:239, in the LIGGGHTS beta(e) form;
//   Mindlin tangential spring with history, Mindlin & Deresiewicz (1953), truncated at Coulomb;
//   EPSD rolling, Ai, Chen, Rotter & Ooi (2011) Powder Technol. 206:269-282.
//
// Common form, with n the unit normal from partner j (or the wall) to particle i:
//   F_n = k_n d_n - g_n v_n,  k_n = 4/3 Y* sqrt(R* d_n),  g_n = -2 sqrt(5/6) beta sqrt(S_n m*)
//   F_t = -k_t xi - g_t v_t (or mu |F_n| xi_hat when sliding),  k_t = S_t = 8 G* sqrt(R* d_n)
//   beta = ln e / sqrt(ln^2 e + pi^2)
// Kernels are free inline functions over plain parameter structs (STYLE.md section 2.6); the
// pair loop is templated on the law and visited once.
#include <cmath>
#include <variant>

#include "common/archive.hpp"
#include "common/vec3.hpp"

namespace riprap::dem {

/// Elastic constants of one body. youngs_modulus = +infinity makes a rigid body (a rigid bed).
struct ElasticMaterial {
  double youngs_modulus = 5.0e10;  ///< Y [Pa] (the study: 50 GPa)
  double poisson_ratio = 0.45;     ///< nu [-]
};

/// Rolling slot, null model: no rolling resistance.
struct RollingNone {};
/// Constant directional torque: tau_r = -mu_r (k_n d_n) R* w_hat (LIGGGHTS `rolling_model_cdt.h`).
struct RollingCdt {
  double coefficient = 0.1;  ///< mu_r [-]
  bool torsion = false;      ///< also resist spin about the normal (LIGGGHTS `torsionTorque`)
};
/// Elastic-plastic spring-dashpot (Ai et al. 2011): k_r = 2.25 k_n mu_r^2 R*^2, |M| <= mu_r R* F_n.
struct RollingEpsd {
  double coefficient = 0.1;      ///< mu_r [-]
  double viscous_damping = 0.5;  ///< eta_r [-] (the study's "rotational damping" 0.5)
  /// Also resist spin about the normal (LIGGGHTS `torsionTorque on`); off, a stone spinning
  /// about the bed normal never stops.
  bool torsion = false;
};
using RollingLaw = std::variant<RollingNone, RollingCdt, RollingEpsd>;

/// Rolling resistance of a blocky stone's shape, as the mu_r of its volume-equivalent sphere.
/// A convex block resting on a face does not roll: it must tip over an edge of that face. With
/// the load F acting through its centroid, at height h_c (the solid's inradius for a regular
/// solid) above the face, it tips once F h_c exceeds W' e, e the distance from the centroid's
/// foot to the edge (the face's inradius): F / W' > tan(phi), phi the pivot angle (the pivoting
/// criterion of Wiberg & Smith 1987, Water Resour. Res. 23:1471-1480; measured on gravel
/// by Li & Komar 1986, Sedimentology 33:413-423). The sphere of the EPSD / CDT law resists until
/// F r > mu_r r W', so mu_r = tan(phi) gives the block's threshold (Wensrich & Katterfeld 2012,
/// Powder Technol. 217:409-417, use rolling resistance as this stand-in for shape). tan(phi) of
/// the regular solids against their Wadell sphericity psi (computed from their geometry):
/// tetrahedron 0.671 -> 1.414 (54.7 deg), cube 0.806 -> 1, octahedron 0.846 -> 0.707,
/// dodecahedron 0.910 -> 0.618, icosahedron 0.939 -> 0.382, sphere 1 -> 0; linear in psi in
/// between (clamped to the tetrahedron below 0.671). Quarry rock at psi 0.8 gets 1.02.
double shape_rolling_resistance(double sphericity);

/// What a scene says about one pair type (stone-stone, stone-bed, stone-wall).
struct ContactSpec {
  double restitution = 0.3;  ///< e in (0, 1] [-]
  double friction = 0.5;     ///< Coulomb mu >= 0 [-]
  /// true: F_n = max(F_n, 0) (no viscous attraction; e rises, Thornton et al. 2013)
  bool limit_force = false;
  /// false (LIGGGHTS `tangential_model_history.h`): Coulomb test on the elastic part k_t |xi| only,
  /// damping added when sticking, so |F_t| may exceed mu |F_n| early in a fast-slipping contact
  /// (+19 % friction impulse in Chung & Ooi test 6 at w0 = 6 rad/s). true: the test and the cap
  /// apply to spring + damping together and the spring then holds the capped force, so |F_t| <= mu
  /// |F_n| always (reproduces the rigid-body sliding limits of tests 6-8 to 1e-3).
  bool limit_total = false;
  RollingLaw rolling = RollingNone{};
};

/// Hertz-Mindlin parameters of one pair type, effective properties precomputed (Johnson 1985).
struct HertzMindlin {
  double youngs_eff = 0.0;  ///< Y* [Pa]
  double shear_eff = 0.0;   ///< G* [Pa]
  double beta = 0.0;        ///< ln e / sqrt(ln^2 e + pi^2) (<= 0)
  double friction = 0.0;    ///< mu [-]
  bool limit_force = false;
  bool limit_total = false;
  double damp_n = 0.0;  ///< -2 sqrt(5/6) beta sqrt(2 Y*): g_n = damp_n (m* sqrt(R* d_n))^(1/2)
  double damp_t = 0.0;  ///< -2 sqrt(5/6) beta sqrt(8 G*)
};
using ContactLaw = std::variant<HertzMindlin>;

/// The law of one pair type: normal/tangential law plus rolling slot.
struct ContactModel {
  ContactLaw law;
  RollingLaw rolling;
};

/// Builds the pair law of materials a and b (LIGGGHTS createYeff/createGeff/createBetaEff).
/// Throws InputError naming the scene key the value comes from (`/material/...`, the friction's
/// `friction_key`: `/material/friction`, or `/bed/friction` for the bed) for e outside (0, 1],
/// mu < 0, nu outside (-1, 0.5].
HertzMindlin make_hertz_mindlin(const ElasticMaterial& a, const ElasticMaterial& b,
                                const ContactSpec& spec,
                                const char* friction_key = "/material/friction");
ContactModel make_contact_model(const ElasticMaterial& a, const ElasticMaterial& b,
                                const ContactSpec& spec,
                                const char* friction_key = "/material/friction");

/// Time-step estimates (Rayleigh and Hertz times of LIGGGHTS `fix check/timestep/gran`) for a stone
/// of the given radius, density and material.
struct CriticalDt {
  double rayleigh = 0.0;  ///< pi r sqrt(rho/G) / (0.1631 nu + 0.8766) [s]
  double hertz = 0.0;     ///< 2.87 (m^2 / (r/2 Y*^2 v_max))^(1/5), LIGGGHTS convention [s]
};
CriticalDt critical_dt(const HertzMindlin& law, const ElasticMaterial& stone, double radius,
                       double density, double v_max);
/// Analytic elastic Hertz collision (Johnson 1985): duration 2.868 (m*^2/(R* Y*^2 v0))^(1/5).
double hertz_contact_time(double youngs_eff, double r_eff, double m_eff, double v0);

/// Geometry and kinematics of one touching contact.
struct ContactGeom {
  Vec3 n;          ///< unit normal from j (or the wall) to i
  double overlap;  ///< d_n > 0 [m]
  double r_eff;    ///< R* [m]
  /// m* [kg] of the translational inertias, added mass included (m + m_a: the mass the
  /// integrator moves, so the damping gives the requested restitution under water too)
  double m_eff;
  double arm_i, arm_j;    ///< contact radii r - d_n/2 [m] (arm_j = 0 for a wall)
  Vec3 v_rel;             ///< v_i - v_j of the centres [m/s]
  Vec3 omega_i, omega_j;  ///< angular velocities [rad/s] (omega_j = 0 for a wall)
  double mr2_i, mr2_j;    ///< m r^2 of each body (dry mass), EPSD rolling inertia (mr2_j = 0: wall)
};

/// Per-contact memory: Mindlin shear displacement and EPSD rolling spring torque, and (pairs
/// with sleeping) the contact force a sleeper is held by (dem/advance.hpp, "Sleeping").
struct ContactHistory {
  Vec3 shear = Vec3::Zero();    ///< xi [m], kept in the tangent plane
  Vec3 rolling = Vec3::Zero();  ///< M_k [N m], torque on i
  /// Force on i at the last pass in which both stones were awake (zero when not touching):
  /// frozen while one sleeps, the reference its contact force is compared with [N]
  Vec3 force = Vec3::Zero();
};
/// Checkpoint (common/archive.hpp); vectors of histories are tagged with this layout version.
/// Layout 2 (session 3): + force.
inline constexpr std::uint32_t kContactHistoryLayout = 2;
inline void save(ArchiveWriter& ar, const ContactHistory& h) {
  ar.put(h.shear);
  ar.put(h.rolling);
  ar.put(h.force);
}
inline void restore(ArchiveReader& ar, ContactHistory& h) {
  ar.get(h.shear);
  ar.get(h.rolling);
  ar.get(h.force);
}

/// Result of one contact: force on i (j gets -force), torques on i and j.
struct ContactForce {
  Vec3 force;
  Vec3 torque_i;
  Vec3 torque_j;
  double normal;  ///< signed F_n [N]
  double kn;      ///< 4/3 Y* sqrt(R* d_n) [N/m]
  bool sliding;   ///< Coulomb limit active
};

inline constexpr double kSqrt5over6 = 0.912870929175276855;

/// Hertz normal + Mindlin tangential force (Johnson 1985; Tsuji, Tanaka & Ishida 1992 damping);
/// updates the shear history. Wall = true drops the partner's rotation terms (a wall has arm_j = 0,
/// omega_j = 0).
template <bool Wall = false>
[[gnu::always_inline]] inline ContactForce contact_force(const HertzMindlin& law,
                                                         const ContactGeom& g, ContactHistory& h,
                                                         double dt) {
  const double sqrt_rd = std::sqrt(g.r_eff * g.overlap);
  const double kn = (4.0 / 3.0) * law.youngs_eff * sqrt_rd;
  // g_n = -2 sqrt(5/6) beta sqrt(S_n m*), S_n = 2 Y* sqrt(R* d_n); g_t likewise with S_t.
  const double root = std::sqrt(sqrt_rd * g.m_eff);
  const double gamma_n = law.damp_n * root;
  const double vn = g.v_rel.dot(g.n);
  double fn = kn * g.overlap - gamma_n * vn;
  if (law.limit_force && fn < 0.0) fn = 0.0;
  // Relative velocity of the contact points: v_i - c_i w_i x n - (v_j + c_j w_j x n).
  const Vec3 vc = Wall ? Vec3(g.v_rel - g.arm_i * g.omega_i.cross(g.n))
                       : Vec3(g.v_rel - (g.arm_i * g.omega_i + g.arm_j * g.omega_j).cross(g.n));
  const Vec3 vt = vc - vc.dot(g.n) * g.n;
  h.shear += vt * dt;
  h.shear -= h.shear.dot(g.n) * g.n;  // rotate the history into the current tangent plane
  const double kt = 8.0 * law.shear_eff * sqrt_rd;
  const double gamma_t = law.damp_t * root;
  Vec3 ft = -kt * h.shear;
  const double ft_max = law.friction * std::abs(fn);
  bool sliding = false;
  if (!law.limit_total) {
    const double ft2 = ft.squaredNorm();
    if (ft2 > ft_max * ft_max) {
      ft *= ft_max / std::sqrt(ft2);
      h.shear = ft / -kt;
      sliding = true;
    } else {
      ft -= gamma_t * vt;
    }
  } else {
    ft -= gamma_t * vt;
    const double ft2 = ft.squaredNorm();
    if (ft2 > ft_max * ft_max) {
      ft *= ft_max / std::sqrt(ft2);
      h.shear = ft / -kt;  // the spring carries the capped force; damping restarts from it
      sliding = true;
    }
  }
  const Vec3 nxft = g.n.cross(ft);
  return {fn * g.n + ft, -g.arm_i * nxft, Wall ? Vec3::Zero() : Vec3(-g.arm_j * nxft), fn, kn,
          sliding};
}

inline void rolling_torque(const RollingNone&, const ContactGeom&, ContactHistory&, double,
                           ContactForce&) {}

/// CDT: torque of magnitude mu_r k_n d_n R* against the tangential relative rotation.
inline void rolling_torque(const RollingCdt& r, const ContactGeom& g, ContactHistory&, double,
                           ContactForce& c) {
  Vec3 w = g.omega_i - g.omega_j;
  if (!r.torsion) w -= w.dot(g.n) * g.n;
  const double wn = w.norm();
  if (wn <= 1e-300) return;
  const Vec3 tau = (-r.coefficient * c.kn * g.overlap * g.r_eff / wn) * w;
  c.torque_i += tau;
  c.torque_j -= tau;
}

/// EPSD (Ai et al. 2011, their eqs. 13-17 as in LIGGGHTS rolling_model_epsd).
inline void rolling_torque(const RollingEpsd& r, const ContactGeom& g, ContactHistory& h, double dt,
                           ContactForce& c) {
  Vec3 w = g.omega_i - g.omega_j;
  if (!r.torsion) w -= w.dot(g.n) * g.n;
  const double kr = 2.25 * c.kn * r.coefficient * r.coefficient * g.r_eff * g.r_eff;
  h.rolling -= kr * dt * w;
  if (!r.torsion) h.rolling -= h.rolling.dot(g.n) * g.n;
  const double m_max = r.coefficient * g.r_eff * std::abs(c.normal);
  const double m2 = h.rolling.squaredNorm();
  Vec3 tau;
  if (m2 > m_max * m_max) {
    h.rolling *= m_max / std::sqrt(m2);
    tau = h.rolling;
  } else {
    const double ir = g.mr2_j > 0.0 ? 1.4 * g.mr2_i * g.mr2_j / (g.mr2_i + g.mr2_j)
                                    : 1.4 * g.mr2_i;  // wall: R* = r; rotation has no added mass
    tau = h.rolling - r.viscous_damping * 2.0 * std::sqrt(ir * kr) * w;
  }
  c.torque_i += tau;
  c.torque_j -= tau;
}

/// Full contact: law then rolling slot.
template <bool Wall = false, class Law, class Roll>
[[gnu::always_inline]] inline ContactForce contact(const Law& law, const Roll& roll,
                                                   const ContactGeom& g, ContactHistory& h,
                                                   double dt) {
  ContactForce c = contact_force<Wall>(law, g, h, dt);
  rolling_torque(roll, g, h, dt, c);
  return c;
}

}  // namespace riprap::dem

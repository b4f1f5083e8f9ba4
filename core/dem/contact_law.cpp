#include "dem/contact_law.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "common/error.hpp"

namespace riprap::dem {

double shape_rolling_resistance(double sphericity) {
  // {psi, tan(pivot angle)} of the regular solids resting on a face (contact_law.hpp): psi =
  // pi^(1/3) (6 V)^(2/3) / A, tan = face inradius / solid inradius.
  static constexpr std::array<std::array<double, 2>, 6> kSolids{{{0.67113, 1.41421},
                                                                 {0.80600, 1.00000},
                                                                 {0.84558, 0.70711},
                                                                 {0.91048, 0.61803},
                                                                 {0.93925, 0.38197},
                                                                 {1.00000, 0.00000}}};
  if (!(sphericity > kSolids[0][0])) return kSolids[0][1];
  for (std::size_t k = 1; k < kSolids.size(); ++k) {
    if (sphericity <= kSolids[k][0]) {
      const double s = (sphericity - kSolids[k - 1][0]) / (kSolids[k][0] - kSolids[k - 1][0]);
      return kSolids[k - 1][1] + s * (kSolids[k][1] - kSolids[k - 1][1]);
    }
  }
  return 0.0;
}

namespace {

// The scene keys the DEM's inputs come from (scene/sections.cpp): every stone, the bed and the
// walls are of the scene's one rock; only the bed's friction has a key of its own.
void check_material(const ElasticMaterial& m) {
  if (!(m.youngs_modulus > 0.0))
    throw InputError("/material/youngs_modulus", std::to_string(m.youngs_modulus),
                     "> 0 Pa (+inf for a rigid body)");
  if (!(m.poisson_ratio > -1.0 && m.poisson_ratio <= 0.5))
    throw InputError("/material/poisson_ratio", std::to_string(m.poisson_ratio), "(-1, 0.5]");
}

void check_rolling(const RollingLaw& r) {
  std::visit(
      [&](const auto& law) {
        using T = std::decay_t<decltype(law)>;
        if constexpr (!std::is_same_v<T, RollingNone>) {
          if (!(law.coefficient >= 0.0))
            throw InputError("/material/rolling_friction", std::to_string(law.coefficient), ">= 0");
        }
        if constexpr (std::is_same_v<T, RollingEpsd>) {
          if (!(law.viscous_damping >= 0.0))
            throw InputError("/contact/rolling_damping", std::to_string(law.viscous_damping),
                             ">= 0");
        }
      },
      r);
}

}  // namespace

HertzMindlin make_hertz_mindlin(const ElasticMaterial& a, const ElasticMaterial& b,
                                const ContactSpec& spec, const char* friction_key) {
  check_material(a);
  check_material(b);
  if (!(spec.restitution > 0.0 && spec.restitution <= 1.0))
    throw InputError("/material/restitution", std::to_string(spec.restitution), "(0, 1]");
  if (!(spec.friction >= 0.0))
    throw InputError(friction_key, std::to_string(spec.friction), ">= 0");
  // LIGGGHTS createYeff/createGeff (Johnson 1985, eq. 4.22): 1/Y* = sum (1-nu^2)/Y ; 1/G* = sum
  // 2(2-nu)(1+nu)/Y (an infinite Y adds 0).
  const auto inv_y = [](const ElasticMaterial& m) {
    return (1.0 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus;
  };
  const auto inv_g = [](const ElasticMaterial& m) {
    return 2.0 * (2.0 - m.poisson_ratio) * (1.0 + m.poisson_ratio) / m.youngs_modulus;
  };
  HertzMindlin law;
  law.youngs_eff = 1.0 / (inv_y(a) + inv_y(b));
  law.shear_eff = 1.0 / (inv_g(a) + inv_g(b));
  if (!std::isfinite(law.youngs_eff) || !std::isfinite(law.shear_eff))
    throw InputError("/material/youngs_modulus", "inf for both bodies", "at least one finite body");
  const double le = std::log(spec.restitution);
  law.beta = le / std::sqrt(le * le + kPi * kPi);
  law.friction = spec.friction;
  law.limit_force = spec.limit_force;
  law.limit_total = spec.limit_total;
  law.damp_n = -2.0 * kSqrt5over6 * law.beta * std::sqrt(2.0 * law.youngs_eff);
  law.damp_t = -2.0 * kSqrt5over6 * law.beta * std::sqrt(8.0 * law.shear_eff);
  return law;
}

ContactModel make_contact_model(const ElasticMaterial& a, const ElasticMaterial& b,
                                const ContactSpec& spec, const char* friction_key) {
  check_rolling(spec.rolling);
  return {make_hertz_mindlin(a, b, spec, friction_key), spec.rolling};
}

CriticalDt critical_dt(const HertzMindlin& law, const ElasticMaterial& stone, double radius,
                       double density, double v_max) {
  CriticalDt out;
  const double g = stone.youngs_modulus / (2.0 * (1.0 + stone.poisson_ratio));
  out.rayleigh = kPi * radius * std::sqrt(density / g) / (0.1631 * stone.poisson_ratio + 0.8766);
  const double m = density * 4.0 / 3.0 * kPi * radius * radius * radius;
  const double v = std::max(v_max, 1e-300);
  out.hertz = 2.87 * std::pow(m * m / (0.5 * radius * law.youngs_eff * law.youngs_eff * v), 0.2);
  if (!(v_max > 0.0)) out.hertz = std::numeric_limits<double>::infinity();
  return out;
}

double hertz_contact_time(double youngs_eff, double r_eff, double m_eff, double v0) {
  return 2.868 * std::pow(m_eff * m_eff / (r_eff * youngs_eff * youngs_eff * v0), 0.2);
}

}  // namespace riprap::dem

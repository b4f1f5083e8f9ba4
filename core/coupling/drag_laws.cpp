#include "coupling/drag_laws.hpp"

#include <algorithm>
#include <cmath>

#include "common/vec3.hpp"

namespace riprap::coupling {
namespace {

// Below this Re every standard law is Stokes to better than 1e-4; guards 1/Re at zero slip.
constexpr double kReMin = 1e-12;

// C_D Re / 24 for the single-sphere correlations, finite at Re -> 0.
double cd_re24(const SchillerNaumann&, double re) {
  return re <= 1000.0 ? 1.0 + 0.15 * std::pow(re, 0.687) : 0.44 * re / 24.0;
}
double cd_re24(const Stokes&, double) {
  return 1.0;
}
double cd_re24(const BrownLawler&, double re) {
  return 1.0 + 0.15 * std::pow(re, 0.681) + re / 24.0 * 0.407 / (1.0 + 8710.0 / re);
}
double cd_re24(const Cheng&, double re) {
  return std::pow(1.0 + 0.27 * re, 0.43) +
         re / 24.0 * 0.47 * (1.0 - std::exp(-0.04 * std::pow(re, 0.38)));
}
double cd_re24(const HaiderLevenspiel& m, double re) {
  const double p = m.sphericity;
  const double a = std::exp(2.3288 - 6.4581 * p + 2.4486 * p * p);
  const double b = 0.0964 + 0.5565 * p;
  const double c = std::exp(4.905 - 13.8944 * p + 18.4222 * p * p - 10.2599 * p * p * p);
  const double d = std::exp(1.4681 + 12.2584 * p - 20.7322 * p * p + 15.8855 * p * p * p);
  return 1.0 + a * std::pow(re, b) + re / 24.0 * c / (1.0 + d / re);
}
double cd_re24(const Ganser& m, double re) {
  const double p = m.sphericity;
  const double k1 = 3.0 / (1.0 + 2.0 / std::sqrt(p));
  const double k2 = std::pow(10.0, 1.8148 * std::pow(-std::log10(p), 0.5743));
  const double rk = re * k1 * k2;
  // C_D = K2 [24/rk (1 + 0.1118 rk^0.6567) + 0.4305/(1 + 3305/rk)]
  return k2 * (re / rk * (1.0 + 0.1118 * std::pow(rk, 0.6567)) +
               re / 24.0 * 0.4305 / (1.0 + 3305.0 / rk));
}

// CFDEM KochHillDrag: F = eps (F0 + 0.5 F3 Re_p), C_drag = 3 pi mu d eps F (CFDEMcoupling
// `KochHillDrag.C`). Returns beta / (3 pi mu d).
double koch_hill_cfdem(double re, double eps_in) {
  const double eps = std::clamp(eps_in, 0.4, 1.0);
  const double phi = std::clamp(1.0 - eps, 1e-15, 1.0 - 1e-15);  // OpenFOAM SMALL
  const double re_p = re * eps;
  double f0;
  if (phi < 0.4) {
    f0 = (1.0 + 3.0 * std::sqrt(phi / 2.0) + 135.0 / 64.0 * phi * std::log(phi) + 16.14 * phi) /
         (1.0 + 0.681 * phi - 8.48 * phi * phi + 8.16 * phi * phi * phi);
  } else {
    f0 = 10.0 * phi / (eps * eps * eps);
  }
  const double f3 = 0.0673 + 0.212 * phi + 0.0232 / std::pow(eps, 5);
  const double f = eps * (f0 + 0.5 * f3 * re_p);
  return eps * f;
}

// MFIX DRAG_TYPE = 'KOCH_HILL' (Benyahia et al. 2006, MFIX `drag_gs.f`). Returns beta/(3 pi mu d),
// i.e. eps^2 F. Re_kh = 0.5 eps Re is the radius-based Reynolds number of HKL.
double benyahia_hkl(double re, double eps) {
  const double phi = std::clamp(1.0 - eps, 1e-10, 1.0);
  const double re_kh = 0.5 * eps * re;
  const double w = std::exp(-10.0 * (0.4 - phi) / phi);
  const double dense = 10.0 * phi / std::pow(1.0 - phi, 3);
  const double sq = 3.0 * std::sqrt(phi / 2.0), ln = 135.0 / 64.0 * phi * std::log(phi);
  double f0, f1, f2, f3;
  if (phi < 0.4) {
    f0 = (1.0 - w) * (1.0 + sq + ln + 17.14 * phi) /
             (1.0 + 0.681 * phi - 8.48 * phi * phi + 8.16 * phi * phi * phi) +
         w * dense;
    f2 = (1.0 - w) * (1.0 + sq + ln + 17.89 * phi) /
             (1.0 + 0.681 * phi - 11.03 * phi * phi + 15.41 * phi * phi * phi) +
         w * dense;
  } else {
    f0 = f2 = dense;
  }
  f1 = phi <= 0.1 ? std::sqrt(2.0 / phi) / 40.0 : 0.11 + 5.1e-4 * std::exp(11.6 * phi);
  f3 = phi < 0.0953 ? 0.9351 * phi + 0.03667
                    : 0.0673 + 0.212 * phi + 0.0232 / std::pow(1.0 - phi, 5);
  double f;
  if (phi <= 0.01) {
    const double re_t1 = (f2 - 1.0) / (3.0 / 8.0 - f3);
    f = re_kh <= re_t1 ? 1.0 + 3.0 / 8.0 * re_kh : f2 + f3 * re_kh;
  } else {
    const double re_t2 = (f3 + std::sqrt(f3 * f3 - 4.0 * f1 * (f0 - f2))) / (2.0 * f1);
    f = re_kh <= re_t2 ? f0 + f1 * re_kh * re_kh : f2 + f3 * re_kh;
  }
  return eps * eps * f;
}

// CFDEM DiFeliceDrag: C_drag = 1/8 C_D rho pi d^2 eps^(2-chi) |U_r|, Re_p = d eps |U_r| / nu,
// eps clamped to [0.3, 1] (CFDEM `DiFeliceDrag.C`; Di Felice 1994). Returns beta/(3 pi mu d).
double di_felice(double re, double eps_in) {
  const double eps = std::clamp(eps_in, 0.3, 1.0);
  const double re_p = std::max(re * eps, kReMin);
  const double cd = std::pow(0.63 + 4.8 / std::sqrt(re_p), 2);
  const double lg = 1.5 - std::log10(re_p);
  const double chi = 3.7 - 0.65 * std::exp(-0.5 * lg * lg);
  // (1/8) C_D rho pi d^2 |U_r| / (3 pi mu d) = C_D Re / 24.
  return cd * re / 24.0 * std::pow(eps, 2.0 - chi);
}

// Gidaspow (1994), drag_laws.hpp: Ergun below eps = 0.8, Wen & Yu above. Returns
// beta / (3 pi mu d) with beta = beta_gs V_p / phi, Re = |u_r| d / nu (interstitial slip):
//   Ergun:   150 phi^2 mu / (eps d^2) V_p / phi / (3 pi mu d) = 25 phi / (3 eps),
//            1.75 phi rho |u_r| / d V_p / phi / (3 pi mu d) = 1.75 Re / 18;
//   Wen-Yu:  3/4 C_D eps^-1.65 rho |u_r| / d V_p / (3 pi mu d) = C_D Re / 24 eps^-1.65.
// eps clamped to [0.1, 1] (the Ergun term grows as 1/eps: a bound for a mapped alpha_f floor).
double gidaspow(double re, double eps_in) {
  const double eps = std::clamp(eps_in, 0.1, 1.0);
  const double phi = 1.0 - eps;
  if (eps < 0.8) return 25.0 * phi / (3.0 * eps) + 1.75 * re / 18.0;
  const double re_e = eps * re;
  const double cd_re24 =
      re_e < 1000.0 ? (1.0 + 0.15 * std::pow(re_e, 0.687)) / eps : 0.44 * re / 24.0;
  return cd_re24 * std::pow(eps, -1.65);
}

struct Named {
  std::string_view name, reference;
};
Named info(const SchillerNaumann&) {
  return {"schiller_naumann", "Schiller & Naumann (1933), spheres, Newton C_D 0.44 above Re 1000"};
}
Named info(const KochHillCfdem&) {
  return {"koch_hill_cfdem",
          "CFDEMcoupling KochHillDrag as coded (the source study's law); isolated C_D -> 1.086"};
}
Named info(const BenyahiaHkl&) {
  return {
      "benyahia_hkl",
      "Hill-Koch-Ladd (2001) extended by Benyahia et al. (2006), as in MFIX; isolated C_D -> 0.44"};
}
Named info(const DiFelice&) {
  return {"di_felice", "Di Felice (1994) voidage function on the Dallavalle C_D, as in CFDEM"};
}
Named info(const HaiderLevenspiel&) {
  return {"haider_levenspiel", "Haider & Levenspiel (1989), non-spherical, by sphericity"};
}
Named info(const Ganser&) {
  return {"ganser", "Ganser (1993), isometric non-spherical particles, by sphericity"};
}
Named info(const BrownLawler&) {
  return {"brown_lawler", "Brown & Lawler (2003), sphere data fit to Re 2e5"};
}
Named info(const Cheng&) {
  return {"cheng", "Cheng (2009), spheres to Re 2e5"};
}
Named info(const Gidaspow&) {
  return {"gidaspow",
          "Gidaspow (1994): Ergun (1952) below fluid fraction 0.8, Wen & Yu (1966) above; "
          "isolated C_D -> 0.44"};
}
Named info(const Stokes&) {
  return {"stokes", "Stokes (1851) creeping flow, Re < 0.1 only"};
}

// beta / (3 pi mu d) as a function of Re and eps, for every law.
double beta_factor(const DragLaw& law, double re, double eps) {
  return std::visit(
      [&](const auto& m) -> double {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, KochHillCfdem>) {
          return koch_hill_cfdem(re, eps);
        } else if constexpr (std::is_same_v<T, BenyahiaHkl>) {
          return benyahia_hkl(re, eps);
        } else if constexpr (std::is_same_v<T, DiFelice>) {
          return di_felice(re, eps);
        } else if constexpr (std::is_same_v<T, Gidaspow>) {
          return gidaspow(std::max(re, 0.0), eps);
        } else {
          return cd_re24(m, std::max(re, kReMin));
        }
      },
      law);
}

}  // namespace

double drag_fluid_fraction_floor(const DragLaw& law) {
  if (std::holds_alternative<KochHillCfdem>(law)) return 0.4;
  if (std::holds_alternative<DiFelice>(law)) return 0.3;
  if (std::holds_alternative<Gidaspow>(law)) return 0.1;
  return 0.0;
}

double drag_beta(const DragLaw& law, const DragInput& in) {
  if (in.clamps != nullptr) {
    const bool uses_eps =
        std::holds_alternative<KochHillCfdem>(law) || std::holds_alternative<DiFelice>(law) ||
        std::holds_alternative<BenyahiaHkl>(law) || std::holds_alternative<Gidaspow>(law);
    if (uses_eps && in.eps < drag_fluid_fraction_floor(law)) ++in.clamps->below;
    if (uses_eps && in.eps > 1.0) ++in.clamps->above;
  }
  const double mu = in.fluid_density * in.viscosity;
  const double re = in.slip_speed * in.diameter / in.viscosity;
  return 3.0 * kPi * mu * in.diameter * beta_factor(law, re, in.eps);
}

double drag_cd(const DragLaw& law, double reynolds, double eps) {
  return 24.0 / reynolds * beta_factor(law, reynolds, eps);
}

std::string_view drag_name(const DragLaw& law) {
  return std::visit([](const auto& m) { return info(m).name; }, law);
}
std::string_view drag_reference(const DragLaw& law) {
  return std::visit([](const auto& m) { return info(m).reference; }, law);
}

bool drag_uses_sphericity(const DragLaw& law) {
  return std::holds_alternative<HaiderLevenspiel>(law) || std::holds_alternative<Ganser>(law);
}

// The one table of drag laws (STYLE.md section 2.2): adding a law is one struct, one kernel and
// one line here.
const std::vector<DragLaw>& law_table() {
  static const std::vector<DragLaw> table = {
      SchillerNaumann{}, KochHillCfdem{}, BenyahiaHkl{}, DiFelice{}, HaiderLevenspiel{},
      Ganser{},          BrownLawler{},   Cheng{},       Gidaspow{}, Stokes{}};
  return table;
}

bool make_drag_law(std::string_view name, double sphericity, DragLaw& out) {
  for (const auto& law : law_table()) {
    if (drag_name(law) != name) continue;
    out = law;
    std::visit(
        [&](auto& m) {
          if constexpr (requires { m.sphericity; }) m.sphericity = sphericity;
        },
        out);
    return true;
  }
  return false;
}

const std::vector<std::string>& drag_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& law : law_table()) v.emplace_back(drag_name(law));
    return v;
  }();
  return names;
}

}  // namespace riprap::coupling

#pragma once
// Stone gradations: the continuous grading curves an engineer specifies, the EN 13383 standard
// classes, and reproducible sampling of stones from them.
//
// Every continuous gradation is a mass-passing curve y(d): the fraction by mass of stones whose
// volume-equivalent (sphere) diameter is below d, tabulated as knots (ln d_k, y_k) and
// interpolated linearly in ln d between them ("log-linear", the way grading curves are drawn on
// semi-log paper). Three ways to give one:
//  - d15/d50/d85: the knots (d15, 0.15), (d50, 0.50), (d85, 0.85); below d15 and above d85 the
//    curve continues with the slope of its first / last segment down to y = 0 at d0 and up to
//    y = 1 at d100, so the curve is bounded: d0 = d15 (d15/d50)^(0.15/0.35),
//    d100 = d85 (d85/d50)^(0.15/0.35).
//  - Rosin-Rammler mass distribution (CIRIA/CUR/CETMEF 2007, The Rock Manual, C683, section
//    3.4.3, Eq. 3.9-3.10):  y(M) = 1 - exp(-ln2 (M/M50)^n_RRM), with
//    n_RRM = ln(ln(1-0.15)/ln(1-0.85)) / ln(M15/M85)  (= 2.4575 / ln(M85/M15)).
//    Tabulated on 200 knots between y = 0.001 and y = 0.999 (the unbounded tails are cut there:
//    0.1 % of the mass at each end).
//  - an EN 13383-1 class by name (table in en13383.cpp): sampled as the Rosin-Rammler curve
//    closest to the middle of the standard's windows: a search over (M50, n_RRM) minimising the
//    squared distances, in half-widths, of the mass share below NLL (window 0-10 %, coarse
//    0-15 %), below NUL (70-100 %, coarse 90-100 %) and of the mean mass M_em (category A
//    window) from their window centres, with the share below ELL kept under half its limit and
//    the share above EUL under half of what is allowed. (With two parameters and three targets
//    the fit is a compromise: e.g. LMA 10-60 gets 4.2 % below NLL, 84.6 % below NUL and
//    M_em = 26.8 kg.)
//
// Sampling (number of stones from mass): with m = c d^3 (c = rho pi / 6), the number of stones
// per unit of y is 1/m, so on a segment with slope s = dy/d(ln d) the number is
// (s / 3c) (d_a^-3 - d_b^-3), and the inverse of the number CDF on it is closed form. N stones
// are drawn by stratified sampling u_i = (i + U_i)/N (U_i uniform from the seeded stream), which
// makes the realised quantiles follow the request closely also for a few hundred stones; for a
// requested total mass N = round(total / mean mass) and the diameters are then scaled by
// (total / sum)^(1/3) so the total is exact (the scale factor is reported; it is within a few
// 0.1 % for thousands of stones).
#include <string>
#include <vector>

#include "common/rng.hpp"

namespace riprap::scene {

/// Mass passing vs diameter, log-linear between knots.
struct GradingCurve {
  std::vector<double> log_d;  ///< ln(d) of the knots, ascending [ln m]
  std::vector<double> y;      ///< mass fraction finer, non-decreasing from 0 to 1
  double passing(double d) const;
  double diameter_at(double fraction) const;
  double d_min() const;
  double d_max() const;
  /// Number-mean stone mass of the curve (total mass / number of stones) [kg].
  double mean_mass(double density) const;
};

GradingCurve curve_from_d15_d50_d85(double d15, double d50, double d85);
/// Rosin-Rammler in mass (M50 [kg], n_RRM) at the given rock density.
GradingCurve curve_rosin_rammler(double m50, double n_rrm, double density);
/// n_RRM from the grading width M85/M15 (Rock Manual Eq. 3.10).
double n_rrm_from_width(double m85_over_m15);

/// One EN 13383-1 standard grading (limits as in the standard; see en13383.cpp for sources).
struct En13383Class {
  const char* name;           ///< "LMA 10-60"
  const char* group;          ///< "coarse" (limits are sieve sizes), "light", "heavy" (masses)
  double ell, nll, nul, eul;  ///< extreme/nominal lower/upper limits [kg] or sieve size [m]
  double mem_lo, mem_hi;      ///< category A mean mass window [kg]; 0 = none
  // Required share (by mass) finer than each limit: [lo, hi] fractions.
  double ell_max, nll_lo, nll_hi, nul_lo, nul_hi, eul_min;
  const char* source;  ///< table of the standard and of the Rock Manual
  /// Coarse gradings: an intermediate sieve [m] with at most mid_max passing; 0 = none.
  double mid = 0.0, mid_max = 1.0;
  /// false: no available EN 13383-1 class list confirms the class (note says which were read).
  bool standard = true;
  const char* note = "";
};
const std::vector<En13383Class>& en13383_classes();
/// The class of that name (case and spaces ignored: "lma10-60" works), or nullptr.
const En13383Class* find_en13383(const std::string& name);
/// Diameter of a limit of the class for rock of this density [m]: mass limits through the sphere
/// of that mass, sieve sizes through D_n = 0.84 D (Rock Manual section 3.4.2) and the sphere of
/// the same volume as the cube D_n^3.
double en13383_limit_diameter(const En13383Class& c, double limit, double density);

struct RrmFit {
  double m50 = 0.0, n_rrm = 0.0;
};
/// The Rosin-Rammler curve the tool samples for a class (see the header comment).
RrmFit en13383_fit(const En13383Class& c, double density);

enum class GradationKind { table, curve, rosin_rammler, standard };

/// A continuous gradation as read from the scene (kind != table).
struct GradationSpec {
  GradationKind kind = GradationKind::table;
  double d15 = 0.0, d50 = 0.0, d85 = 0.0;  ///< curve [m]
  double m50 = 0.0, n_rrm = 0.0;           ///< rosin_rammler, and the fit of a standard class
  std::string standard;                    ///< EN 13383 class name (kind standard)
  double total_mass = 0.0;                 ///< requested total [kg]; 0 = from count or preset
  int count = 0;                           ///< requested number of stones; 0 = from mass
  double density = 2650.0;                 ///< [kg/m^3]
  GradingCurve curve;                      ///< what is sampled
  std::vector<double> bin_edges;           ///< size classes of the sampled stones [m], ascending
  std::vector<std::string> bin_names;      ///< one per class
};

/// Builds curve and classes of a spec whose kind and parameters are set.
void finish_gradation(GradationSpec& g);

/// Stratified sample of diameters (ascending) from the curve: `count` stones, or as many as
/// make `total_mass` (then scaled so the total is exact). Throws InputError at `pointer` when
/// the number of stones would exceed `max_stones`.
std::vector<double> sample_diameters(const GradationSpec& g, double total_mass, int count, Rng& rng,
                                     const std::string& pointer,
                                     std::size_t max_stones = 2'000'000);

/// Diameter below which `fraction` of the mass of the stones lies (stones sorted by size; each
/// stone counts as passing at half its mass at its own diameter; log-linear in between).
double mass_quantile(std::vector<std::pair<double, double>> diameter_mass, double fraction);

}  // namespace riprap::scene

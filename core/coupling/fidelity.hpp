#pragma once
// Which fidelity a scene needs, and why (SPEC.md "Fidelity: skip what a scene doesn't need").
// One-way coupling (a prescribed current) is accurate when the stones do not set the water in
// motion enough to change where they land. The stones move the water collectively in two ways,
// and the criterion estimates each per size class k:
//
// 1. A compact group (bag, grab: released within the time a stone needs to fall the depth,
//    T < H / w_s) descends as a thermal until it has slowed to the stones' own settling speed;
//    then the stones rain out. Bush, Thurber & Blanchette (2003, J. Fluid Mech. 489:29), high-Re_p
//    fit for a monodisperse cloud: Z_f = (9 +- 2) a N^(1/2) (a = stone radius). The thermal's
//    buoyancy Q ~ g' N <a^3> slows as w ~ Q^(1/2)/z, and class k rains out where w = w_s,k ~
//    a_k^(1/2) (Newton regime), so for a mixed gradation
//      Z_f,k = 9 (N <a^3> / a_k)^(1/2)                                                   (1)
//    (equal to Bush's fit for one size; the fine classes stay in the cloud longest). Above Z_f,k
//    the class moves with the thermal, w = w_s,k Z_f,k / z (z from the release), which takes
//    Z_f,k / (2 w_s,k) instead of Z_f,k / w_s,k: the fall time, and so the drift, shrinks by
//      delta_k = Z_f,k / (2 H)  for Z_f,k <= H,   1 - H / (2 Z_f,k)  otherwise           (2)
//    (H = fall height). Only groups with a solid fraction >= 0.01 in the sphere around them
//    count as compact (a spread-out row is not a cloud).
// 2. A sustained release (barge doors, side dump, a chute: T >= H / w_s) is a plume fed with a
//    steady solid volume flux. Entrainment assumption of Morton, Taylor & Turner (1956, Proc. R.
//    Soc. Lond. A 234:1) in top-hat form, with the buoyancy per unit height of the stones that
//    are in the plume, g'_k q_k / (w + w_s,k) (they pass at w + w_s,k):
//    - line plume (source length L >= 3 x width: a hold's door slot, a deck edge), flux per unit
//      length q_k = V_k / (T L); half-width b = alpha z, volume flux 2 b w, momentum 2 b w^2;
//      the velocity is the same at every depth:  2 alpha w^2 = sum_k g'_k q_k / (w + w_s,k)  (3)
//      alpha = 0.11 +- 15 % (Richardson & Hunt 2022, "What is the entrainment coefficient of a
//      pure turbulent line plume?", J. Fluid Mech., the consensus value). Without slip (3) is
//      w = (F / (2 alpha))^(1/3), F = sum g' q.
//    - round plume (compact source), flux Q_k = V_k / T: b = 6 alpha z / 5 and
//      w^2 = 25 / (48 pi alpha^2 z) sum_k g'_k Q_k / (w + w_s,k)                            (4)
//      (MTT's pure-plume solution with the slip-reduced buoyancy flux), alpha = 0.1 (MTT 1956
//      measured 0.093).
//    Class k then falls at w_s,k + w: its fall time, and its drift, shrinks by
//      delta_k = 1 - (w_s,k / H) integral_0^H dz / (w_s,k + w(z))  (= w / (w_s,k + w) for (3)).
//    A release with fewer than one stone in the water at a time (N t_fall / T < 1) forms no
//    plume: the stones fall one by one ("spread").
//    A source of finite width spreads the same buoyancy over more water near the source and a
//    cross-current dilutes the plume faster, so (3)-(4) are upper estimates of the effect.
//
// Tolerance: one-way is accurate when every class's delta_k <= kDriftTolerance (5 % of the
// drift: the landing scatter that turbulence alone gives a stone, 5-10 % of its drift, Nezu &
// Nakagawa 1993 intensities with a crossing-trajectory random walk). Otherwise two-way coupling
// is recommended ("recommended"); "coupling" stays the coupling that runs.
#include <cstddef>
#include <string>
#include <vector>

#include "common/vec3.hpp"
#include "coupling/simulation.hpp"

namespace riprap::coupling {

enum class CouplingRequest { automatic, one_way, two_way };

/// What "changes the landing result" means: relative change of a class's mean drift (and of its
/// fall time) that collective settling may cause before one-way coupling is no longer accurate.
inline constexpr double kDriftTolerance = 0.05;
/// Entrainment coefficients (top-hat) of the plume estimate: see the header comment.
inline constexpr double kAlphaLinePlume = 0.11;
inline constexpr double kAlphaRoundPlume = 0.1;

/// How the release moves the water, as judged from the release times and positions.
enum class ReleaseKind {
  none,       ///< dry run or a single stone
  compact,    ///< a compact group: cloud (thermal), Bush et al. (2003)
  spread,     ///< spread out (solid fraction < 0.01) or one stone at a time: no cloud, no plume
  sustained,  ///< a release lasting longer than the fall time: plume (MTT 1956)
};
const char* release_kind_name(ReleaseKind k);

/// The verdict for one size class.
struct ClassVerdict {
  int cls = 0;
  std::size_t count = 0;        ///< stones of the class in the release
  double diameter = 0.0;        ///< mean volume-equivalent diameter [m]
  double terminal_speed = 0.0;  ///< mean still-water w_s,k [m/s]
  double fallout_height = 0.0;  ///< compact group: Z_f,k of (1) [m]; else 0
  double plume_speed = 0.0;     ///< sustained: induced downflow w (depth mean for (4)) [m/s]
  double plume_ratio = 0.0;     ///< w / w_s,k
  double drift_change = 0.0;    ///< delta_k: estimated relative drift reduction one-way misses
  bool exceeds_tolerance = false;
};

struct FidelityChoice {
  std::string coupling;         ///< the coupling that runs: "one_way", or "two_way" when requested
  std::string recommended;      ///< what the criterion asks for: "one_way" | "two_way"
  std::string contacts;         ///< how stone-bed and stone-stone contacts are handled
  std::string reason;           ///< one sentence, for summary.json and the report
  std::size_t group_size = 0;   ///< N: stones released together (compact) or in total
  double fallout_height = 0.0;  ///< largest Z_f,k of the group [m] (compact only)
  double group_solid_fraction = 0.0;   ///< of that group, in the sphere around it
  bool cloud_effects_ignored = false;  ///< true: recommended two_way but one_way runs
  // The criterion's basis (header comment), for summary.json.
  ReleaseKind release = ReleaseKind::none;
  double release_duration = 0.0;  ///< T: first to last release [s]
  double fall_time = 0.0;         ///< H / (mean w_s) [s]
  double fall_height = 0.0;       ///< H: mean release height above the bed, in water [m]
  std::string plume_source;       ///< sustained: "line" | "round"
  double source_length = 0.0;     ///< sustained: plan extent along / across the source [m]
  double source_width = 0.0;
  double tolerance = kDriftTolerance;
  double max_drift_change = 0.0;  ///< largest delta_k
  std::vector<ClassVerdict> classes;
};

/// Largest number of stones released together (within the time a stone takes to sink its own
/// diameter), their mean radius, and their solid fraction in the sphere that holds them (Bush et
/// al.'s clouds start as compact masses; a spread-out row is not a cloud).
void release_group(const std::vector<StoneInit>& stones, const std::vector<double>& w_s,
                   std::size_t& n, double& mean_radius, double& solid_fraction);

struct FidelityInput {
  CouplingRequest request = CouplingRequest::automatic;
  double depth = 0.0;             ///< water depth [m]; the bed at z = 0
  bool water = true;              ///< false: dry run
  double water_density = 1000.0;  ///< [kg/m^3]
  double gravity = 9.81;          ///< |g| [m/s^2]
  double tolerance = kDriftTolerance;
  /// request auto and one-way runs although the criterion asks for two-way: why (e.g. "the
  /// domain is unbounded"); empty: auto ran what the criterion asks for
  std::string auto_fallback;
};

FidelityChoice choose_fidelity(const FidelityInput& in, const std::vector<StoneInit>& stones,
                               const std::vector<double>& terminal_speeds);
/// Same with fresh water, g = 9.81 and the default tolerance.
FidelityChoice choose_fidelity(CouplingRequest request, const std::vector<StoneInit>& stones,
                               const std::vector<double>& terminal_speeds, double depth,
                               bool water);

/// Line-plume speed of (3): the root w >= 0 of 2 alpha w^2 = sum_k b_k / (w + w_s,k), with
/// b_k = g'_k q_k [m^3/s^3] per class.
double line_plume_speed(const std::vector<double>& buoyancy_flux, const std::vector<double>& w_s,
                        double alpha = kAlphaLinePlume);
/// Round-plume speed of (4) at distance z below the source.
double round_plume_speed(const std::vector<double>& buoyancy_flux, const std::vector<double>& w_s,
                         double z, double alpha = kAlphaRoundPlume);

}  // namespace riprap::coupling

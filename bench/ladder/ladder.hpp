#pragma once
// Run time against error (issue 15 item 1): a ladder of settings ("rungs") of one scene, each a
// list of `--set` overrides, run by the riprap CLI and compared with a converged reference run
// of the same scene on what the engineer reads: per size class the mean drift, the mean
// settling time and the landing distribution (1-D Wasserstein distance of drift x), the landed
// share and, when the scene has a design area, the share of stones landing inside it.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace riprap::ladder {

using Json = nlohmann::ordered_json;

/// The error target the `auto` settings are held to (docs/dem.md "Run time against error"):
/// every class's mean drift x and mean settling time within 2 % of the reference.
inline constexpr double kTargetDrift = 0.02;
inline constexpr double kTargetSettling = 0.02;

/// One setting of the ladder.
struct Rung {
  std::string name;               ///< file-safe, e.g. "dem-step-0.5"
  std::string tier;               ///< "contacts", "points", "two-way", ...
  std::string knob;               ///< what is varied, e.g. "DEM step (fraction of Rayleigh time)"
  std::string value;              ///< its value in words
  std::vector<std::string> sets;  ///< --set overrides (key=value) on top of the scene
  std::string reference;          ///< rung it is compared with (empty: it is a reference)
  std::string same_run_as;        ///< reuse the run of that rung (a second comparison of it)
  bool is_auto = false;           ///< the scene as given: what `auto` picks
  bool noise = false;             ///< a different realisation (seed), not a setting
  bool check = false;  ///< a convergence check (of the reference), not a setting: no candidate
  std::string note;    ///< shown in the table
  /// The rung whose run is the one-way companion this run includes (a two-way `riprap run`
  /// also runs the scene one-way for summary.json landing_shift): its CPU time is subtracted
  /// from this rung's, so the time compared is the setting's own.
  std::string companion;
};

/// Scene facts the ladder is sized from (scene/scene.hpp, dem/contact_law.hpp).
struct SceneFacts {
  std::string name;
  std::size_t stones = 0;
  bool contacts = true;         ///< contact.model resolves to hertz_mindlin
  double rayleigh_min = 0.0;    ///< Rayleigh time of the smallest stone [s]
  double youngs_modulus = 0.0;  ///< material.youngs_modulus [Pa]
  double cell_size_auto = 0.0;  ///< two-way grid cell of fluid.cell_size "auto" [m]
  double dt_max = 0.05;         ///< the scene's fluid.dt_max [s]
  bool two_way = false;         ///< the two-way ladder instead of the one-way one
};

/// The default ladder of a scene: the two-way ladder when `f.two_way`, else the one-way one
/// (contacts and point particles, every rung pinned to fluid.coupling=one_way). The reference
/// of the contact tier is the finest setting: DEM step 0.05 x Rayleigh time, fluid load at
/// every contact substep, outer step 2.5 ms.
std::vector<Rung> default_ladder(const SceneFacts& f);

/// The two-way ladder (bench_ladder --two-way; docs/dem.md "The two-way tier"):
/// fluid cell size 0.5, 0.7, 1, 1.41 and 2 x the automatic cell, fluid step bound
/// (fluid.dt_max) x 2, / 2 and / 4, centre-cell mapping (at 1 and 2 x), the Oseen slip
/// correction, another seed, the reference's cell at dt_max / 4 (the second finest), and
/// one-way with contacts, all against the reference: cell 0.5 x auto and dt_max / 8. Every
/// rung pins fluid.coupling and turns the VTK and HDF5 output off (output changes no result;
/// the flow fields of the fine grids would dominate the time). Their time is CPU time.
std::vector<Rung> two_way_ladder(const SceneFacts& f);

/// The time a ladder compares, per rung: the wall time of the run (one-way ladder, runs one at a
/// time on an idle machine) or its CPU time, user + system, minus its companion's (two-way
/// ladder: runs single-threaded and niced beside other work, where wall time means little).
enum class TimeMeasure { wall, cpu };
TimeMeasure time_measure(const SceneFacts& f);

/// 1-D Wasserstein distance W1 = integral over u in (0,1) of |F^-1(u) - G^-1(u)| between the
/// empirical distributions of two samples (Villani 2009, remark 2.19; for 1-D distributions
/// W1 is the L1 distance of the quantile functions). Throws std::invalid_argument when a
/// sample is empty.
double wasserstein1(std::vector<double> a, std::vector<double> b);

/// Per size class: what the engineer reads, against the reference.
struct ClassError {
  int cls = 0;
  double diameter = 0.0;
  double drift_ref = 0.0, drift = 0.0;        ///< mean drift x of landed stones [m]
  double settling_ref = 0.0, settling = 0.0;  ///< mean settling time [s]
  double drift_err = 0.0;                     ///< |drift - drift_ref| / |drift_ref|
  double settling_err = 0.0;                  ///< |settling - settling_ref| / settling_ref
  double wasserstein = 0.0;                   ///< W1 of drift x [m]
  double wasserstein_rel = 0.0;               ///< W1 / |drift_ref|
  bool comparable = true;                     ///< both runs landed stones of this class
};

struct RunError {
  std::vector<ClassError> classes;
  double drift_err = 0.0;                   ///< max over classes
  double settling_err = 0.0;                ///< max over classes
  double wasserstein_rel = 0.0;             ///< max over classes
  double landed_share_diff = 0.0;           ///< |landed/stones - ref|
  std::optional<double> design_share_diff;  ///< |share_inside - ref| (scene with a design area)
  bool within_target() const {
    return drift_err <= kTargetDrift && settling_err <= kTargetSettling;
  }
};

/// Compares two summary.json documents of the same scene (classes matched by index). Throws
/// std::runtime_error naming the field when a summary lacks one.
RunError compare(const Json& run, const Json& reference);

/// One measured rung: its run's summary, its wall and CPU time and its error (when the
/// reference has been run too).
struct Result {
  Rung rung;
  bool ran = false;
  bool failed = false;  ///< the run exited non-zero (message in `failure`)
  std::string failure;
  double wall_s = 0.0, cpu_s = 0.0;
  double time_s = 0.0;           ///< what the ladder compares (time_measure); set by resolve_times
  double companion_cpu_s = 0.0;  ///< subtracted from cpu_s (Rung::companion)
  Json summary;
  std::optional<RunError> error;
};

/// Sets every result's time_s: wall_s, or cpu_s minus the CPU time of its companion rung (when
/// that rung ran; else cpu_s, and companion_cpu_s stays 0).
void resolve_times(std::vector<Result>& results, TimeMeasure m);

/// Indices of the results on the Pareto front of (time_s, max class mean-drift error):
/// no other result is both faster and more accurate. Only results with an error count.
std::vector<std::size_t> pareto_front(const std::vector<Result>& results);

/// Of the results of one knob (same tier and knob, plus the rung `auto` runs), the cheapest
/// within target; -1 when none is.
long cheapest_within_target(const std::vector<Result>& results, const std::string& knob);

}  // namespace riprap::ladder

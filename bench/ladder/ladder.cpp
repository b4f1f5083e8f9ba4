#include "bench/ladder/ladder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace riprap::ladder {

namespace {

std::string g(double v) {
  return fmt::format("{:.6g}", v);
}

Rung rung(std::string name, std::string tier, std::string knob, std::string value,
          std::vector<std::string> sets, std::string reference) {
  Rung r;
  r.name = std::move(name);
  r.tier = std::move(tier);
  r.knob = std::move(knob);
  r.value = std::move(value);
  r.sets = std::move(sets);
  r.reference = std::move(reference);
  return r;
}

const Json& field(const Json& j, const char* key, const char* where) {
  if (!j.is_object() || !j.contains(key))
    throw std::runtime_error(fmt::format("summary.json lacks {}/{}", where, key));
  return j[key];
}

struct ClassSample {
  std::vector<double> drift_x, settling;
};

// Landed stones per class index (summary.json "stones": class, status, drift_x, settling_time).
std::vector<ClassSample> samples(const Json& s, std::size_t classes) {
  std::vector<ClassSample> out(classes);
  for (const auto& st : field(s, "stones", "")) {
    if (field(st, "status", "/stones/*").get<std::string>() != "landed") continue;
    const auto c = field(st, "class", "/stones/*").get<std::size_t>();
    if (c >= classes) continue;
    out[c].drift_x.push_back(field(st, "drift_x", "/stones/*").get<double>());
    out[c].settling.push_back(field(st, "settling_time", "/stones/*").get<double>());
  }
  return out;
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double rel(double v, double ref) {
  const double d = std::abs(v - ref);
  return std::abs(ref) > 0.0 ? d / std::abs(ref) : (d == 0.0 ? 0.0 : d);
}

double landed_share(const Json& s) {
  const auto& run = field(s, "run", "");
  const double n = field(run, "stones", "/run").get<double>();
  return n > 0.0 ? field(run, "landed", "/run").get<double>() / n : 0.0;
}

std::optional<double> design_share(const Json& s) {
  const auto& run = field(s, "run", "");
  if (!run.contains("design") || !run["design"].is_object()) return std::nullopt;
  const auto& d = run["design"];
  if (!d.contains("share_inside") || !d["share_inside"].is_number()) return std::nullopt;
  return d["share_inside"].get<double>();
}

}  // namespace

std::vector<Rung> default_ladder(const SceneFacts& f) {
  if (f.two_way) return two_way_ladder(f);
  std::vector<Rung> l;
  const std::string dem_step = "DEM contact step (fixed, x Rayleigh time of the smallest stone)";
  const std::string ref = "reference";
  if (f.contacts) {
    // The finest setting: a quarter of the automatic step's Rayleigh bound, the fluid load at
    // every contact substep (dem_load_tolerance 0) and a quarter of the default outer step.
    Rung r = rung("reference", "contacts", "reference", "finest", {}, "");
    r.sets = {"time.dem_step=" + g(0.05 * f.rayleigh_min), "time.dem_load_tolerance=0",
              "time.outer_step=0.0025"};
    r.note = fmt::format("DEM step 0.05 t_R = {} s, fluid load every substep, outer step 2.5 ms",
                         g(0.05 * f.rayleigh_min));
    l.push_back(r);
  }
  Rung a = rung("auto", f.contacts ? "contacts" : "points", "auto", "scene as given", {},
                f.contacts ? ref : "");
  a.is_auto = true;
  a.note = "the scene's own (automatic) settings";
  l.push_back(a);
  if (f.contacts) {
    Rung n = rung("seed-2", "contacts", "realisation (seed)", "seed 2", {"seed=2"}, ref);
    n.noise = true;
    n.note = "another packing of the same load: the spread of the answer itself";
    l.push_back(n);
    for (double k : {0.1, 0.2, 0.5, 0.9}) {
      l.push_back(rung(fmt::format("dem-step-{}", k), "contacts", dem_step,
                       fmt::format("{} t_R", k), {"time.dem_step=" + g(k * f.rayleigh_min)}, ref));
    }
    const std::string stiff = "contact stiffness (Young's modulus scaled)";
    for (int div : {10, 100, 1000}) {
      l.push_back(rung(fmt::format("stiffness-1-{}", div), "contacts", stiff,
                       fmt::format("E / {}", div),
                       {"material.youngs_modulus=" + g(f.youngs_modulus / div)}, ref));
    }
    const std::string tol = "fluid-load tolerance (time.dem_load_tolerance)";
    for (double t : {0.0, 0.05, 0.2}) {
      l.push_back(rung(fmt::format("load-tol-{}", t), "contacts", tol, g(t),
                       {"time.dem_load_tolerance=" + g(t)}, ref));
    }
    const std::string outer = "outer step (time.outer_step)";
    for (double o : {0.0025, 0.04}) {
      l.push_back(rung(fmt::format("outer-{}", o), "contacts", outer, g(o) + " s",
                       {"time.outer_step=" + g(o)}, ref));
    }
  }
  const std::string cadence = "output cadence (output.frames_per_second)";
  for (int fps : {5, 100}) {
    Rung c = rung(fmt::format("frames-{}", fps), a.tier, cadence, fmt::format("{} /s", fps),
                  {fmt::format("output.frames_per_second={}", fps)}, f.contacts ? ref : "auto");
    c.note = "must not change any result (docs/scene.md time.outer_step)";
    l.push_back(c);
  }
  const std::string relax = "point particles: relaxation fraction (time.relaxation_fraction)";
  for (double r : {0.01, 0.05, 0.2}) {
    Rung p = rung(fmt::format("points-relax-{}", r), "points", relax, g(r),
                  {"contact.model=none", "time.relaxation_fraction=" + g(r)},
                  f.contacts ? ref : "points-relax-0.01");
    p.note = f.contacts ? "no collisions: error includes the missing contact physics" : "";
    if (!f.contacts && r == 0.01) p.reference.clear();
    l.push_back(p);
  }
  if (f.contacts) {  // the slowest contact rung last (about 10 x auto on the paper sample)
    l.push_back(rung("sleep-off", "contacts", "sleeping of resting stones (contact.sleep)", "off",
                     {"contact.sleep=false"}, ref));
  }
  // Every rung pins the coupling: what fluid.coupling "auto" picks is not this ladder's knob.
  for (auto& r : l) r.sets.insert(r.sets.begin(), "fluid.coupling=one_way");
  return l;
}

std::vector<Rung> two_way_ladder(const SceneFacts& f) {
  if (!(f.cell_size_auto > 0.0) || !(f.dt_max > 0.0))
    throw std::invalid_argument("two_way_ladder: the automatic cell size and dt_max are needed");
  const std::string tw = "two-way", ref = "two-way-reference", one = "one-way";
  const std::vector<std::string> base{"fluid.coupling=two_way", "output.vtk=false",
                                      "output.hdf5=false"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> s = base;
    s.insert(s.end(), extra.begin(), extra.end());
    return s;
  };
  const double a = f.cell_size_auto;
  std::vector<Rung> l;
  // The finest setting affordable here: half the automatic cell (8 x the cells) and a quarter
  // of the fluid step bound (0.00625 s at the default 0.025 s).
  Rung r = rung(ref, tw, "reference", "finest",
                with({"fluid.cell_size=" + g(0.5 * a), "fluid.dt_max=" + g(0.25 * f.dt_max)}), "");
  r.note = fmt::format("cell 0.5 x auto = {} m, fluid step bound dt_max {} s", g(0.5 * a),
                       g(0.25 * f.dt_max));
  l.push_back(r);
  // The second-finest: the reference's cell at twice its step. Their difference is how far the
  // reference is from convergence in its step.
  Rung rc = rung(fmt::format("reference-dt-{}", g(0.5 * f.dt_max)), tw,
                 "convergence (two runs of the ladder compared)",
                 fmt::format("reference's cell at dt_max {} s", g(0.5 * f.dt_max)),
                 with({"fluid.cell_size=" + g(0.5 * a), "fluid.dt_max=" + g(0.5 * f.dt_max)}), ref);
  rc.check = true;
  rc.note = "the two finest rungs: the reference's cell at twice its step";
  l.push_back(rc);
  Rung au = rung("two-way-auto", tw, "auto", fmt::format("scene as given (cell {} m)", g(a)),
                 with({}), ref);
  au.is_auto = true;
  au.note = "two-way with the scene's own (automatic) fluid settings";
  l.push_back(au);
  Rung n = rung("two-way-seed-2", tw, "realisation (seed)", "seed 2", with({"seed=2"}), ref);
  n.noise = true;
  n.note = "another packing of the same load: the spread of the answer itself";
  l.push_back(n);
  const std::string cell = "fluid cell size (fluid.cell_size, x the automatic cell)";
  for (double k : {0.5, 0.7, 1.41, 2.0}) {
    Rung c = rung(fmt::format("cell-{}", k), tw, cell, fmt::format("{} x = {} m", k, g(k * a)),
                  with({"fluid.cell_size=" + g(k * a)}), ref);
    if (k == 0.5)
      c.note = "the reference's cell at the scene's dt_max: the step's share of the error";
    l.push_back(c);
  }
  const std::string step = "fluid step bound (fluid.dt_max; the step is min(CFL 0.8, dt_max))";
  for (double k : {4.0, 2.0, 0.5}) {
    const double dt = std::min(0.1, k * f.dt_max);  // 0.1 s: the key's upper bound
    l.push_back(rung(fmt::format("dt-max-{}", g(dt)), tw, step, g(dt) + " s",
                     with({"fluid.dt_max=" + g(dt)}), ref));
  }
  l.push_back(rung("mapping-centre", tw, "solid-to-grid mapping (fluid.mapping)", "centre cell",
                   with({"fluid.mapping=centre"}), ref));
  Rung mc = rung("mapping-centre-cell-2", tw, "solid-to-grid mapping (fluid.mapping)",
                 fmt::format("centre cell, cell 2 x = {} m", g(2.0 * a)),
                 with({"fluid.mapping=centre", "fluid.cell_size=" + g(2.0 * a)}), ref);
  mc.note = "centre-cell mapping where cells are larger than the stones; cell-2 is its kernel twin";
  l.push_back(mc);
  l.push_back(rung("slip-oseen", tw, "undisturbed-velocity correction (fluid.slip_correction)",
                   "oseen", with({"fluid.slip_correction=oseen"}), ref));
  // Convergence, from runs above (no run of their own): the two finest cells against each
  // other, and the step's effect at the automatic cell.
  const std::string conv = "convergence (two runs of the ladder compared)";
  Rung c1 = rung("conv-cell-0.7-vs-0.5", tw, conv, "cell 0.7 x against 0.5 x", {}, "cell-0.5");
  c1.same_run_as = "cell-0.7";
  c1.check = true;
  c1.note = "the two finest cells, both at the scene's dt_max";
  l.push_back(c1);
  Rung c2 = rung("conv-dt-at-auto-cell", tw, conv,
                 fmt::format("dt_max {} s against {} s", g(f.dt_max), g(0.5 * f.dt_max)), {},
                 fmt::format("dt-max-{}", g(0.5 * f.dt_max)));
  c2.same_run_as = "two-way-auto";
  c2.check = true;
  c2.note = "the step's effect at the automatic cell";
  l.push_back(c2);
  Rung c3 = rung("conv-centre-vs-kernel-cell-2", tw, conv, "centre against kernel at cell 2 x", {},
                 "cell-2");
  c3.same_run_as = "mapping-centre-cell-2";
  c3.check = true;
  c3.note = "the mapping's own effect, same cell";
  l.push_back(c3);
  for (auto& q : l) q.companion = one;
  Rung o = rung(one, "contacts", "coupling (fluid.coupling)", "one-way, contacts",
                {"fluid.coupling=one_way", "output.vtk=false", "output.hdf5=false"}, ref);
  o.note = "the prescribed current, no cloud: the evidence for two-way";
  l.push_back(o);
  return l;
}

TimeMeasure time_measure(const SceneFacts& f) {
  return f.two_way ? TimeMeasure::cpu : TimeMeasure::wall;
}

void resolve_times(std::vector<Result>& results, TimeMeasure m) {
  for (auto& r : results) {
    r.companion_cpu_s = 0.0;
    r.time_s = m == TimeMeasure::wall ? r.wall_s : r.cpu_s;
    if (m != TimeMeasure::cpu || r.rung.companion.empty()) continue;
    for (const auto& c : results)
      if (c.rung.name == r.rung.companion && c.ran && !c.failed) r.companion_cpu_s = c.cpu_s;
    // A run cheaper than its own companion cannot be: keep a tenth of it rather than <= 0.
    r.time_s = std::max(r.cpu_s - r.companion_cpu_s, 0.1 * r.cpu_s);
  }
}

double wasserstein1(std::vector<double> a, std::vector<double> b) {
  if (a.empty() || b.empty()) throw std::invalid_argument("wasserstein1: empty sample");
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  // Walk the merged quantile breakpoints k/n and l/m; between two, both quantile functions are
  // constant (a[i] and b[j]).
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  std::size_t i = 0, j = 0;
  double u = 0.0, w = 0.0;
  while (i < a.size() && j < b.size()) {
    const double ua = static_cast<double>(i + 1) / na, ub = static_cast<double>(j + 1) / nb;
    const double next = std::min(ua, ub);
    w += (next - u) * std::abs(a[i] - b[j]);
    u = next;
    if (ua <= next) ++i;
    if (ub <= next) ++j;
  }
  return w;
}

RunError compare(const Json& run, const Json& reference) {
  const auto& cr = field(reference, "classes", "");
  const auto& cs = field(run, "classes", "");
  if (cr.size() != cs.size())
    throw std::runtime_error(
        fmt::format("the runs have {} and {} size classes", cs.size(), cr.size()));
  const auto sr = samples(reference, cr.size());
  const auto ss = samples(run, cr.size());
  RunError e;
  for (std::size_t c = 0; c < cr.size(); ++c) {
    ClassError ce;
    ce.cls = static_cast<int>(c);
    ce.diameter = field(cr[c], "diameter", "/classes/*").get<double>();
    if (sr[c].drift_x.empty() || ss[c].drift_x.empty()) {
      ce.comparable = false;
      // A class that lands in one run and not the other is the largest error there is.
      ce.drift_err = ce.settling_err = ce.wasserstein_rel =
          sr[c].drift_x.empty() && ss[c].drift_x.empty() ? 0.0 : 1.0;
    } else {
      ce.drift_ref = mean(sr[c].drift_x);
      ce.drift = mean(ss[c].drift_x);
      ce.settling_ref = mean(sr[c].settling);
      ce.settling = mean(ss[c].settling);
      ce.drift_err = rel(ce.drift, ce.drift_ref);
      ce.settling_err = rel(ce.settling, ce.settling_ref);
      ce.wasserstein = wasserstein1(ss[c].drift_x, sr[c].drift_x);
      ce.wasserstein_rel =
          std::abs(ce.drift_ref) > 0.0 ? ce.wasserstein / std::abs(ce.drift_ref) : ce.wasserstein;
    }
    e.drift_err = std::max(e.drift_err, ce.drift_err);
    e.settling_err = std::max(e.settling_err, ce.settling_err);
    e.wasserstein_rel = std::max(e.wasserstein_rel, ce.wasserstein_rel);
    e.classes.push_back(ce);
  }
  e.landed_share_diff = std::abs(landed_share(run) - landed_share(reference));
  const auto dr = design_share(reference), ds = design_share(run);
  if (dr && ds) e.design_share_diff = std::abs(*ds - *dr);
  return e;
}

std::vector<std::size_t> pareto_front(const std::vector<Result>& results) {
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& ri = results[i];
    if (!ri.error || ri.rung.noise || ri.rung.check || !ri.rung.same_run_as.empty()) continue;
    bool dominated = false;
    for (std::size_t j = 0; j < results.size() && !dominated; ++j) {
      const auto& rj = results[j];
      if (j == i || !rj.error || rj.rung.noise || rj.rung.check || !rj.rung.same_run_as.empty())
        continue;
      const bool no_worse = rj.time_s <= ri.time_s && rj.error->drift_err <= ri.error->drift_err;
      const bool better = rj.time_s < ri.time_s || rj.error->drift_err < ri.error->drift_err;
      dominated = no_worse && better;
    }
    if (!dominated) front.push_back(i);
  }
  return front;
}

long cheapest_within_target(const std::vector<Result>& results, const std::string& knob) {
  long best = -1;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    if (!r.error || !r.error->within_target() || r.rung.noise || r.rung.check ||
        !r.rung.same_run_as.empty())
      continue;
    if (r.rung.knob != knob && !r.rung.is_auto) continue;
    if (best < 0 || r.time_s < results[static_cast<std::size_t>(best)].time_s)
      best = static_cast<long>(i);
  }
  return best;
}

}  // namespace riprap::ladder

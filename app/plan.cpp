// Release planning. The unknown is the horizontal release position p = (x, y) of the scene's
// release (release.position of a preset; every stone of an explicit list moves with it), the
// condition is F(p) = c(p) - T = 0, c the mass centroid of the landed stones where they came to
// rest, T the target. F is solved by Broyden's method (Broyden 1965, Math. Comp. 19:577, the
// "good" rank-one update) from J = I: in a current uniform in plan over a flat bed the load is
// carried the same way from every release point, F is a translation, J = I exactly and the
// first step lands on the target; over a slope, a heightmap or in a table profile the update
// learns the rest. Each step is bounded to the domain (a release outside it is refused).
// Tiers: the search runs on the fast tier (point particles, `contact.model: none`: no DEM, the
// stones stop at first bed contact), then the answer is confirmed at the scene's own fidelity
// and, if that misses by more than the tolerance, corrected there with the same update, the
// fast tier's J as the start.
// Objective "share" (maximise the mass share resting inside the design area): the share is a
// step function of the release point (whole stones cross the polygon's edge), so it has no
// useful gradient; a compass search (Kolda, Lewis & Torczon 2003, SIAM Review 45:385, the
// coordinate search of section 3 with step halving on failure) from the centroid plan's answer,
// with the steps bounded to the domain, finds the best release on the fast tier; ties of share
// go to the resting centroid deepest inside the area. Its answer and the centroid plan's release
// are both run at the scene's fidelity and the one with the larger share there is written.
// Turbulence (/current/turbulence): each turbulent run is one realisation, so F would be a
// random function of the release, which Broyden's method (and the compass search) cannot follow.
// The search therefore runs on the mean flow (turbulence "none" on both tiers; the walk's mean
// drift is within 1 % of the mean flow's, tests/turbulence), and the planned release is then
// confirmed by a small ensemble with turbulence at the scene's fidelity (--ensemble N members,
// seeds derived from the scene seed as riprap montecarlo derives them): plan.json "turbulence"
// gives the ensemble's mean resting centroid, its miss and shift from the mean-flow answer, the
// spread of the members' centroids along and across the current and the 95 % band of the mean
// (1.96 sd / sqrt(N)), and with a design area the members' mass share inside.
#include "app/plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

#include <Eigen/Dense>

#include "analysis/polygon.hpp"
#include "common/error.hpp"
#include "common/rng.hpp"
#include "common/text_file.hpp"
#include "common/timer.hpp"
#include "coupling/simulation.hpp"
#include "scene/json_reader.hpp"
#include "scene/scene.hpp"

namespace riprap::app {

namespace fs = std::filesystem;
using Vec2 = Eigen::Vector2d;

namespace {

struct Outcome {
  Vec2 centroid = Vec2::Zero();        ///< resting mass centroid of the landed stones
  std::map<int, Vec2> class_centroid;  ///< per size class
  std::map<int, double> class_mass;    ///< mass of one stone of the class [kg]
  std::size_t stones = 0, landed = 0;
  double mass_landed = 0.0;
  double mass = 0.0, mass_inside = 0.0;  ///< all stones; resting inside the design area
  double share() const { return mass > 0.0 ? mass_inside / mass : 0.0; }
  double wall = 0.0;  ///< [s]
};

struct Evaluation {
  std::string tier;  ///< "fast" or "scene"
  Vec2 release;
  Outcome out;
  Vec2 miss;  ///< centroid - target
};

// Horizontal release point of the scene: release.position, or the mean of an explicit list.
Vec2 release_point(const scene::Scene& sc) {
  if (sc.release.preset != scene::Preset::explicit_list || sc.release.stones.empty())
    return {sc.release.position.x(), sc.release.position.y()};
  Vec2 c = Vec2::Zero();
  for (const auto& s : sc.release.stones) c += Vec2(s.position.x(), s.position.y());
  return c / static_cast<double>(sc.release.stones.size());
}

// The scene text with the release moved to p (horizontal), as the planned scene is written.
scene::Json moved_scene(const scene::Json& base, const scene::Scene& sc, const Vec2& p) {
  scene::Json j = base;
  const Vec3 r0 = sc.release.position;
  scene::Json& rel = j.at("release");
  if (sc.release.preset == scene::Preset::explicit_list) {
    const Vec2 d = p - release_point(sc);
    for (auto& s : rel.at("stones")) {
      s["position"][0] = s["position"][0].get<double>() + d.x();
      s["position"][1] = s["position"][1].get<double>() + d.y();
    }
  } else {
    rel["position"] = {p.x(), p.y(), r0.z()};
  }
  return j;
}

Outcome simulate(const scene::Scene& sc) {
  const double t0 = wall_seconds();
  const auto stones = scene::make_stones(sc);
  coupling::Simulation sim(scene::make_one_way_model(sc), stones, scene::make_run_controls(sc),
                           scene::make_contact_setup(sc, stones.size()));
  if (auto pert = scene::make_flow_perturbation(sc, stones)) sim.add_flow_perturbation(pert);
  while (!sim.finished()) sim.advance_frame();
  Outcome o;
  const auto& p = sim.particles();
  o.stones = p.size();
  std::map<int, double> class_landed;
  for (std::size_t i = 0; i < p.size(); ++i) {
    o.class_mass[p.cls[i]] = p.mass[i];
    o.mass += p.mass[i];
    if (sim.tracks()[i].status != coupling::StoneStatus::landed) continue;
    const Vec2 x(p.x[i].x(), p.x[i].y());
    if (sc.design.area.size() >= 3 && analysis::inside(sc.design.area, x.x(), x.y()))
      o.mass_inside += p.mass[i];
    ++o.landed;
    o.mass_landed += p.mass[i];
    o.centroid += p.mass[i] * x;
    o.class_centroid.try_emplace(p.cls[i], Vec2::Zero()).first->second += p.mass[i] * x;
    class_landed[p.cls[i]] += p.mass[i];
  }
  if (o.mass_landed > 0.0) o.centroid /= o.mass_landed;
  for (auto& [k, c] : o.class_centroid) c /= class_landed[k];
  o.wall = wall_seconds() - t0;
  return o;
}

Vec2 parse_target(const std::string& text, const scene::Scene& sc) {
  if (text == "design") {
    if (sc.design.area.size() < 3)
      throw InputError("--target", text, "X,Y in metres, or \"design\" with a design.area");
    double a = 0.0, cx = 0.0, cy = 0.0;
    const auto& v = sc.design.area;
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
      const double cr = v[j][0] * v[i][1] - v[i][0] * v[j][1];
      a += cr;
      cx += (v[j][0] + v[i][0]) * cr;
      cy += (v[j][1] + v[i][1]) * cr;
    }
    return {cx / (3.0 * a), cy / (3.0 * a)};  // area centroid (shoelace; a is twice the area)
  }
  std::istringstream in(text);
  double x = 0.0, y = 0.0;
  char comma = 0;
  if (!(in >> x >> comma >> y) || comma != ',' || !(in >> std::ws).eof() || !std::isfinite(x) ||
      !std::isfinite(y))
    throw InputError("--target", text, "X,Y in metres (two numbers and a comma), or \"design\"");
  const auto& d = sc.domain;
  if (x < d.x0 || x > d.x1 || y < d.y0 || y > d.y1)
    throw InputError("--target", text,
                     fmt::format("a point inside the domain x [{:g}, {:g}], y [{:g}, {:g}] m", d.x0,
                                 d.x1, d.y0, d.y1));
  return {x, y};
}

// Bounded step: the release stays inside the domain, a stone diameter or more from its edge.
Vec2 bounded(const scene::Scene& sc, const Vec2& p) {
  const auto& d = sc.domain;
  const double m = std::min(1.0, 0.25 * std::min(d.x1 - d.x0, d.y1 - d.y0));
  return {std::clamp(p.x(), d.x0 + m, d.x1 - m), std::clamp(p.y(), d.y0 + m, d.y1 - m)};
}

// Signed distance of c from the polygon's boundary: positive inside, negative outside [m].
double depth_inside(const std::vector<std::array<double, 2>>& poly, const Vec2& c) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 a(poly[j][0], poly[j][1]), b(poly[i][0], poly[i][1]);
    const Vec2 ab = b - a;
    const double t = std::clamp((c - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
    d = std::min(d, (a + t * ab - c).norm());
  }
  return analysis::inside(poly, c.x(), c.y()) ? d : -d;
}

scene::Json eval_json(const Evaluation& e) {
  scene::Json classes = scene::Json::array();
  for (const auto& [k, c] : e.out.class_centroid)
    classes.push_back({{"class", k}, {"centroid", {c.x(), c.y()}}});
  return {{"tier", e.tier},
          {"release", {e.release.x(), e.release.y()}},
          {"centroid", {e.out.centroid.x(), e.out.centroid.y()}},
          {"miss", e.miss.norm()},
          {"landed", e.out.landed},
          {"mass_share_inside", e.out.share()},
          {"stones", e.out.stones},
          {"wall_s", e.out.wall}};
}

// The turbulent ensemble at the planned release (top of this file).
scene::Json confirm_with_turbulence(const scene::Json& base, const scene::Scene& sc,
                                    const Vec2& p_plan, const Evaluation& mean_flow,
                                    const Vec2& target, const PlanOptions& o) {
  const double dir = sc.current.direction_deg * kPi / 180.0;
  const Vec2 along(std::cos(dir), std::sin(dir)), across(-std::sin(dir), std::cos(dir));
  const std::string text = moved_scene(base, sc, p_plan).dump();
  std::vector<Vec2> c;
  std::vector<double> share;
  scene::Json members = scene::Json::array();
  double wall = 0.0;
  for (int m = 0; m < o.ensemble; ++m) {
    Rng rng(sc.seed, "uncertainty/member/" + std::to_string(m));  // as riprap montecarlo
    const std::uint64_t seed = rng.next() >> 11;
    const Outcome out =
        simulate(scene::load_scene_text(text, {"seed=" + std::to_string(seed)}, sc.base_dir));
    wall += out.wall;
    if (out.landed == 0) continue;  // counted below
    c.push_back(out.centroid);
    share.push_back(out.share());
    members.push_back({{"seed", seed},
                       {"centroid", {out.centroid.x(), out.centroid.y()}},
                       {"mass_share_inside", out.share()}});
    if (!o.quiet)
      std::printf("plan: turbulent member %d (seed %llu) -> centroid (%8.3f, %8.3f)\n", m,
                  static_cast<unsigned long long>(seed), out.centroid.x(), out.centroid.y());
  }
  const double n = static_cast<double>(c.size());
  Vec2 mean = Vec2::Zero();
  double ms = 0.0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    mean += c[k] / n;
    ms += share[k] / n;
  }
  double va = 0.0, vc = 0.0, vs = 0.0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    va += std::pow((c[k] - mean).dot(along), 2) / std::max(1.0, n - 1);
    vc += std::pow((c[k] - mean).dot(across), 2) / std::max(1.0, n - 1);
    vs += std::pow(share[k] - ms, 2) / std::max(1.0, n - 1);
  }
  const double sd_a = std::sqrt(va), sd_c = std::sqrt(vc);
  const double band = n > 1 ? 1.96 * std::sqrt(va + vc) / std::sqrt(n) : 0.0;
  const Vec2 shift = mean - mean_flow.out.centroid;
  const double miss = (mean - target).norm();
  if (!o.quiet) {
    std::printf(
        "plan: with turbulence (%zu members) the mean resting centroid is %.3f m from the target "
        "(95 %% band of the mean %.3f m), %.3f m from the mean-flow answer; members' sd %.3f m "
        "along, %.3f m across the current\n",
        c.size(), miss, band, shift.norm(), sd_a, sd_c);
    if (miss > std::max(o.tolerance, band))
      std::printf(
          "plan: WARNING: the turbulent mean misses by more than the tolerance and its "
          "band\n");
  }
  return {{"model", sc.turbulence.model == coupling::turbulence::TurbulenceModel::homogeneous
                        ? "homogeneous"
                        : "nezu_nakagawa"},
          {"method",
           "search on the mean flow (turbulence none), confirmed by an ensemble with turbulence at "
           "the scene's fidelity, seeds as riprap montecarlo's members"},
          {"members", o.ensemble},
          {"members_landed", c.size()},
          {"mean_centroid", {mean.x(), mean.y()}},
          {"miss_of_mean", miss},
          {"ci95_of_mean", band},
          {"shift_from_mean_flow", {shift.x(), shift.y()}},
          {"centroid_sd_along_current", sd_a},
          {"centroid_sd_across_current", sd_c},
          {"mass_share_inside", sc.design.area.size() >= 3
                                    ? scene::Json{{"mean", ms}, {"sd", std::sqrt(vs)}}
                                    : scene::Json(nullptr)},
          {"within_tolerance", miss <= std::max(o.tolerance, band)},
          {"wall_time_s", wall},
          {"member_results", members}};
}

}  // namespace

int plan_command(const PlanOptions& o) {
  const double t_start = wall_seconds();
  const scene::Scene sc = scene::load_scene_file(o.scene, o.overrides);
  if (!(o.tolerance > 0.0))
    throw InputError("--tolerance", fmt::format("{:g}", o.tolerance), "a distance > 0 m");
  const Vec2 target = parse_target(o.target, sc);
  const scene::Json base = scene::Json::parse(sc.resolved_json);
  const bool turbulent = sc.turbulence.enabled() && sc.water.present;
  // the search runs on the mean flow (turbulence: see the top of this file)
  const auto scene_at = [&](const Vec2& p, bool fast) {
    const scene::Json j = moved_scene(base, sc, p);
    std::vector<std::string> sets;
    if (fast) sets.push_back("contact.model=none");
    if (turbulent) sets.push_back("current.turbulence=none");
    return scene::load_scene_text(j.dump(), sets, sc.base_dir);
  };
  std::vector<Evaluation> evals;
  const auto evaluate = [&](const Vec2& p, bool fast, bool allow_empty = false) {
    Evaluation e{fast ? "fast" : "scene", p, simulate(scene_at(p, fast)), Vec2::Zero()};
    if (e.out.landed == 0 && allow_empty) {  // the share search may try a release that loses all
      e.miss = Vec2::Constant(std::numeric_limits<double>::infinity());
      evals.push_back(e);
      return e;
    }
    if (e.out.landed == 0)
      throw NumericalError("plan", "release at " + fmt::format("({:.2f}, {:.2f})", p.x(), p.y()),
                           "no stone landed in the domain: no centroid to place");
    e.miss = e.out.centroid - target;
    evals.push_back(e);
    if (!o.quiet)
      std::printf("plan: %-5s release (%8.3f, %8.3f) -> centroid (%8.3f, %8.3f), miss %.3f m\n",
                  e.tier.c_str(), p.x(), p.y(), e.out.centroid.x(), e.out.centroid.y(),
                  e.miss.norm());
    return e;
  };
  // Broyden's good update: J += (dF - J dp) dp^T / (dp . dp).
  Eigen::Matrix2d jac = Eigen::Matrix2d::Identity();
  const auto search = [&](Vec2 p, Evaluation e, bool fast, int max_iter) {
    for (int it = 0; it < max_iter && e.miss.norm() > o.tolerance; ++it) {
      const Vec2 p_new = bounded(sc, p - jac.lu().solve(e.miss));
      const Vec2 dp = p_new - p;
      if (dp.norm() < 1e-9) break;  // pinned at the domain's edge
      const Evaluation e_new = evaluate(p_new, fast);
      jac += (e_new.miss - e.miss - jac * dp) * dp.transpose() / dp.squaredNorm();
      p = p_new;
      e = e_new;
    }
    return std::make_pair(p, e);
  };
  const bool by_share = o.objective == "share";
  if (by_share && sc.design.area.size() < 3)
    throw InputError("--objective", o.objective, "\"share\" with a scene that has a design.area");
  if (sc.campaign.enabled())
    throw InputError("/campaign",
                     "a campaign of " + std::to_string(sc.campaign.throws.size()) + " throws",
                     "a scene of one throw: riprap plan moves one release (a campaign suggests "
                     "its own next throw, run.campaign.suggested_next_throw)");
  const Vec2 p0 = release_point(sc);
  auto [p_fast, e_fast] = search(p0, evaluate(p0, true), true, o.max_fast);
  scene::Json share_report = nullptr;
  bool share_converged = false;
  if (by_share) {
    // Compass search on the fast tier from the centroid plan's release.
    // Ties of share (a plateau where all the rock is inside) go to the release whose resting
    // centroid lies deepest inside the area, away from the edges, where the scatter of the
    // stones at the scene's fidelity loses least.
    const auto depth = [&](const Evaluation& e) {
      return e.out.landed == 0 ? -std::numeric_limits<double>::infinity()
                               : depth_inside(sc.design.area, e.out.centroid);
    };
    const auto better = [&](const Evaluation& a, const Evaluation& b) {
      const double da = a.out.share() - b.out.share();
      if (std::abs(da) > 1e-12) return da > 0.0;
      return depth(a) > depth(b);
    };
    double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
    for (const auto& v : sc.design.area) {
      xmin = std::min(xmin, v[0]), xmax = std::max(xmax, v[0]);
      ymin = std::min(ymin, v[1]), ymax = std::max(ymax, v[1]);
    }
    double step = 0.25 * std::min(xmax - xmin, ymax - ymin);
    const double step0 = step;
    Vec2 p = p_fast;
    Evaluation best = e_fast;
    const Evaluation centroid_fast = e_fast;
    int used = 0, moves = 0;
    while (step >= o.tolerance && used < o.max_share) {
      bool moved = false;
      Evaluation round_best = best;
      for (const Vec2& d : {Vec2(step, 0.0), Vec2(-step, 0.0), Vec2(0.0, step), Vec2(0.0, -step)}) {
        if (used >= o.max_share) break;
        const Vec2 q = bounded(sc, p + d);
        if ((q - p).norm() < 1e-9) continue;
        const Evaluation e = evaluate(q, true, true);
        ++used;
        if (better(e, round_best)) round_best = e, moved = true;
      }
      if (moved) {
        best = round_best;
        p = best.release;
        ++moves;
      } else {
        step *= 0.5;
      }
    }
    share_converged = step < o.tolerance;
    // Confirm at the scene's fidelity: the share release against the centroid release.
    const Evaluation at_share = evaluate(p, false, true);
    const Evaluation at_centroid = evaluate(p_fast, false, true);
    const bool take_share = !better(at_centroid, at_share);
    p_fast = take_share ? p : p_fast;
    e_fast = take_share ? at_share : at_centroid;
    share_report = {
        {"method",
         "compass search (Kolda, Lewis & Torczon 2003) on the fast tier from the centroid "
         "plan's release, steps bounded to the domain, halved on failure; both releases "
         "confirmed at the scene's fidelity"},
        {"initial_step", step0},
        {"final_step", step},
        {"fast_simulations", used},
        {"moves", moves},
        {"fast",
         {{"at_centroid_release", centroid_fast.out.share()},
          {"at_share_release", best.out.share()}}},
        {"scene",
         {{"at_centroid_release", at_centroid.out.share()},
          {"at_share_release", at_share.out.share()}}},
        {"centroid_release", {centroid_fast.release.x(), centroid_fast.release.y()}},
        {"share_release", {p.x(), p.y()}},
        {"chosen", take_share ? "share_release" : "centroid_release"}};
    if (!o.quiet)
      std::printf(
          "plan: share inside %.3f at the centroid release, %.3f at the share release "
          "(scene fidelity); %d fast simulations in the search\n",
          at_centroid.out.share(), at_share.out.share(), used);
  }
  auto [p_plan, e_plan] = by_share ? std::make_pair(p_fast, e_fast)
                                   : search(p_fast, evaluate(p_fast, false), false, o.max_full);

  const scene::Json turbulence_report =
      turbulent && o.ensemble > 0
          ? confirm_with_turbulence(base, sc, p_plan, e_plan, target, o)
          : scene::Json(turbulent ? scene::Json{{"members", 0}} : scene::Json(nullptr));

  // Offsets from the planned release point to where each class and the load came to rest, and
  // what the practice formula L = k V H / W^(1/6) (W in kg) gives along the current with the
  // k range of site practice, 0.74-0.9.
  const double speed = sc.current.mean_speed, depth = sc.water.present ? sc.water.depth : 0.0;
  const double dir = sc.current.direction_deg * kPi / 180.0;
  const Vec2 along(std::cos(dir), std::sin(dir));
  scene::Json classes = scene::Json::array();
  double practice_lo = 0.0, practice_hi = 0.0, mass_sum = 0.0;
  for (const auto& [k, c] : e_plan.out.class_centroid) {
    const double w = e_plan.out.class_mass.at(k);
    const double l = speed * depth / std::pow(w, 1.0 / 6.0);
    const Vec2 off = c - p_plan;
    classes.push_back({{"class", k},
                       {"stone_mass", w},
                       {"offset", {off.x(), off.y()}},
                       {"offset_along_current", off.dot(along)},
                       {"practice_offset_along_current", {0.74 * l, 0.9 * l}}});
  }
  // Mass-weighted practice offset of the whole load (every stone, by its own class mass).
  {
    const auto stones = scene::make_stones(scene_at(p_plan, false));
    for (const auto& s : stones) {
      const double m = s.density * sphere_volume(s.diameter);
      const double l = speed * depth / std::pow(m, 1.0 / 6.0);
      practice_lo += m * 0.74 * l;
      practice_hi += m * 0.9 * l;
      mass_sum += m;
    }
  }
  const Vec2 offset = e_plan.out.centroid - p_plan;
  std::size_t n_fast = 0, n_full = 0;
  scene::Json history = scene::Json::array();
  double wall_fast = 0.0, wall_full = 0.0;
  for (const Evaluation& e : evals) {
    (e.tier == "fast" ? n_fast : n_full) += 1;
    (e.tier == "fast" ? wall_fast : wall_full) += e.out.wall;
    history.push_back(eval_json(e));
  }
  scene::Json planned = moved_scene(base, sc, p_plan);
  // The search and its confirmation run one-way (simulate: no grid). Say so when the scene asks
  // for two-way (requested, or auto and the cloud criterion).
  std::string tier;
  if (const auto d = scene::decide_coupling(sc, scene::make_stones(sc)); d.two_way)
    tier =
        "the search runs on the one-way tier (a prescribed current, no grid) although the "
        "scene asks for two_way (" +
        d.reason + "); `riprap run planned-scene.json` gives the coupled landing (docs/two_way.md)";
  planned["name"] = sc.name + "-planned";
  planned["description"] =
      by_share ? fmt::format(
                     "{} Release planned by riprap plan for the largest mass share resting "
                     "inside the design area ({:.3f}): release at ({:.3f}, {:.3f}) m.",
                     sc.description, e_plan.out.share(), p_plan.x(), p_plan.y())
               : fmt::format(
                     "{} Release planned by riprap plan to put the resting mass centroid "
                     "on ({:.2f}, {:.2f}) m: release at ({:.3f}, {:.3f}) m.",
                     sc.description, target.x(), target.y(), p_plan.x(), p_plan.y());
  scene::Json report = {
      {"objective", o.objective},
      {"target", {target.x(), target.y()}},
      {"tolerance", o.tolerance},
      {"mass_share_inside",
       sc.design.area.size() >= 3 ? scene::Json(e_plan.out.share()) : scene::Json(nullptr)},
      {"share_search", share_report},
      {"converged", by_share ? share_converged : e_plan.miss.norm() <= o.tolerance},
      {"release", {p_plan.x(), p_plan.y()}},
      {"original_release", {p0.x(), p0.y()}},
      {"miss", e_plan.miss.norm()},
      {"offset", {offset.x(), offset.y()}},
      {"offset_along_current", offset.dot(along)},
      {"practice_offset_along_current",
       {mass_sum > 0 ? practice_lo / mass_sum : 0.0, mass_sum > 0 ? practice_hi / mass_sum : 0.0}},
      {"practice_k", {0.74, 0.9}},
      {"classes", classes},
      {"simulations", {{"fast", n_fast}, {"scene", n_full}}},
      {"wall_time_s",
       {{"fast", wall_fast}, {"scene", wall_full}, {"total", wall_seconds() - t_start}}},
      {"method",
       "Broyden (1965) on the resting mass centroid, J0 = I; fast tier contact.model "
       "none, confirmed and corrected at the scene's fidelity"},
      {"turbulence", turbulence_report},
      {"coupling_tier", tier},
      {"history", history}};
  fs::create_directories(o.out);
  write_text_atomic(o.out / "planned-scene.json", planned.dump(2) + "\n");
  write_text_atomic(o.out / "plan.json", report.dump(2) + "\n");
  if (!o.quiet) {
    if (!tier.empty()) std::printf("plan: %s\n", tier.c_str());
    std::printf(
        "plan: release at (%.3f, %.3f) m puts the resting mass centroid %.3f m from the "
        "target (%zu fast + %zu scene simulations, %.1f s)\n",
        p_plan.x(), p_plan.y(), e_plan.miss.norm(), n_fast, n_full, wall_seconds() - t_start);
    std::printf("plan: offset along the current %.2f m; the practice formula gives %.2f-%.2f m\n",
                offset.dot(along), mass_sum > 0 ? practice_lo / mass_sum : 0.0,
                mass_sum > 0 ? practice_hi / mass_sum : 0.0);
    if (!by_share && e_plan.miss.norm() > o.tolerance)
      std::printf(
          "plan: WARNING: not within the tolerance of %.3f m after %d corrections at the "
          "scene's fidelity (plan.json \"converged\": false)\n",
          o.tolerance, o.max_full);
    std::printf("wrote %s\n", (o.out / "planned-scene.json").string().c_str());
  }
  return 0;
}

}  // namespace riprap::app

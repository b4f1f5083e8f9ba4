#include "io/turbulence_json.hpp"

#include <fmt/format.h>

#include "coupling/turbulence/nezu_nakagawa.hpp"
#include "coupling/turbulence/subgrid.hpp"
#include "fluid/current.hpp"

namespace riprap::io {

using OrderedJson = nlohmann::ordered_json;

namespace {

OrderedJson vec(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}

OrderedJson local_json(const coupling::turbulence::LocalTurbulence& s) {
  return {{"sigma", vec(s.sigma)},
          {"lagrangian_time", s.lagrangian_time},
          {"eulerian_length", s.eulerian_length}};
}

}  // namespace

OrderedJson turbulence_json(const scene::Scene& sc, bool two_way) {
  namespace tb = coupling::turbulence;
  const tb::TurbulenceSpec& t = sc.turbulence;
  if (!t.enabled() || !sc.water.present)
    return {{"model", "none"},
            {"applied_to", "nothing: the stones see the mean current"},
            {"text", "none (the stones see the mean current)"}};
  const double depth = sc.water.depth;
  const fluid::Current current(sc.current, depth);
  const double mean = current.depth_mean();
  const auto stats = tb::make_statistics(t, depth, mean, sc.current.bed_roughness);
  OrderedJson j;
  std::string what;
  if (t.model == tb::TurbulenceModel::nezu_nakagawa) {
    const double us = static_cast<const tb::NezuNakagawa&>(*stats).friction_velocity();
    j["model"] = "nezu_nakagawa";
    j["source"] =
        "Nezu & Nakagawa (1993): sigma_i = D_i u* exp(-z/h), T_L = nu_t / sigma_v^2, nu_t = "
        "kappa u* h xi (1 - xi), L_E = h sqrt(xi) (xi < 0.6) or 0.77 h; xi clamped to [0.1, 0.9]";
    j["coefficients"] = vec(t.coefficients);
    j["friction_velocity"] = us;
    j["friction_velocity_from"] =
        t.friction_velocity > 0.0
            ? "the scene (current.turbulence.friction_velocity)"
            : "the rough-bed log law of the depth-mean current over current.bed_roughness";
    j["mid_depth"] = local_json(stats->at(0.5 * depth, depth));
    j["near_bed"] = local_json(stats->at(tb::NezuNakagawa::kXiMin * depth, depth));
    what = fmt::format("nezu_nakagawa, u* = {:.3g} m/s", us);
  } else {
    j["model"] = "homogeneous";
    j["source"] = "fixed intensities and time scales given in the scene";
    j["given"] = local_json(stats->at(0.5 * depth, depth));
    what = fmt::format("homogeneous, sigma = ({:.3g}, {:.3g}, {:.3g}) m/s, T_L = {:.3g} s",
                       t.sigma.x(), t.sigma.y(), t.sigma.z(), t.lagrangian_time);
  }
  const tb::LocalTurbulence mid = stats->at(0.5 * depth, depth);
  j["time_step"] = t.time_step;
  j["crossing_trajectories"] =
      "Csanady (1963): T_par = T_L / sqrt(1 + (beta w_r / sigma)^2), T_perp with 2 beta";
  j["seed"] = sc.seed;
  j["seed_rule"] =
      "the draws of stone id at walk step k are N(0,1) from common/rng.hpp seeded by a splitmix64 "
      "hash of (scene seed, stone id, k), stream \"current.turbulence\": the same seed gives the "
      "same walks whatever the thread count, cadence or resume";
  if (two_way) {
    const tb::SubgridRule rule = tb::subgrid_rule();
    j["applied_to"] =
        "two_way: every stone in the water column sees the grid flow plus the sub-grid part of "
        "the walk";
    j["two_way"] = {{"grid_eddy_viscosity", rule.closure},
                    {"k_resolved", rule.k_resolved},
                    {"walk_variance", rule.walk_variance},
                    {"double_counting", rule.reason}};
    what += "; two-way: grid " + std::string(rule.closure) + " eddy viscosity, walk on " +
            std::string(rule.walk_variance);
  } else {
    j["applied_to"] = "one_way: every stone in the water column, until it lands";
  }
  j["text"] = fmt::format(
      "{}; mid-depth sigma = ({:.3g}, {:.3g}, {:.3g}) m/s (streamwise, spanwise, vertical), "
      "T_L = {:.3g} s, L_E = {:.3g} m; walk step {:g} s; draws from seed {} and each stone's id",
      what, mid.sigma.x(), mid.sigma.y(), mid.sigma.z(), mid.lagrangian_time, mid.eulerian_length,
      t.time_step, sc.seed);
  return j;
}

}  // namespace riprap::io

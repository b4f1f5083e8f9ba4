// summary.json "gradation": what was asked for and what the stones of the run are.
#include "scene/gradation_report.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace riprap::scene {

namespace {

using OJson = nlohmann::ordered_json;

const char* kind_name(const Scene& s) {
  if (s.release.preset == Preset::explicit_list) return "explicit";
  switch (s.stones.gradation.kind) {
    case GradationKind::table:
      return "table";
    case GradationKind::curve:
      return "curve";
    case GradationKind::rosin_rammler:
      return "rosin_rammler";
    case GradationKind::standard:
      return "en13383";
  }
  return "table";
}

OJson quantiles(const std::vector<std::pair<double, double>>& dm, double density) {
  OJson q;
  q["d15"] = mass_quantile(dm, 0.15);
  q["d50"] = mass_quantile(dm, 0.50);
  q["d85"] = mass_quantile(dm, 0.85);
  q["m50"] = density > 0.0 ? OJson(density * sphere_volume(q["d50"].get<double>())) : OJson();
  return q;
}

// Share of the mass below each limit of an EN 13383 class, with the standard's bounds.
OJson en13383_check(const En13383Class& c, double density,
                    const std::vector<std::pair<double, double>>& dm, double total,
                    double mean_mass) {
  const double limits[] = {c.ell, c.nll, c.nul, c.eul};
  const char* keys[] = {"ell", "nll", "nul", "eul"};
  const double lo[] = {0.0, c.nll_lo, c.nul_lo, c.eul_min};
  const double hi[] = {c.ell_max, c.nll_hi, c.nul_hi, 1.0};
  OJson out;
  out["reference"] = c.source;
  out["limits_are"] = std::string(c.group) == "coarse" ? "sieve size [m]" : "mass [kg]";
  bool ok = true;
  for (int k = 0; k < 4; ++k) {
    const double d = en13383_limit_diameter(c, limits[k], density);
    double below = 0.0;
    for (const auto& [di, mi] : dm) below += di < d ? mi : 0.0;
    const double share = below / total;
    const bool pass = share >= lo[k] && share <= hi[k];
    ok = ok && pass;
    out[keys[k]] = {{"limit", limits[k]},
                    {"diameter", d},
                    {"share_below", share},
                    {"required", {lo[k], hi[k]}},
                    {"within", pass}};
  }
  if (c.mid > 0.0) {  // the intermediate sieve of the wide CP gradings
    const double d = en13383_limit_diameter(c, c.mid, density);
    double below = 0.0;
    for (const auto& [di, mi] : dm) below += di < d ? mi : 0.0;
    const bool pass = below / total <= c.mid_max;
    ok = ok && pass;
    out["intermediate"] = {{"limit", c.mid},
                           {"diameter", d},
                           {"share_below", below / total},
                           {"required", {0.0, c.mid_max}},
                           {"within", pass}};
  }
  if (!c.standard) out["note"] = c.note;
  if (c.mem_lo > 0.0) {
    const bool pass = mean_mass >= c.mem_lo && mean_mass <= c.mem_hi;
    ok = ok && pass;
    out["mean_mass"] = {{"value", mean_mass}, {"required", {c.mem_lo, c.mem_hi}}, {"within", pass}};
  }
  out["conforms"] = ok;
  return out;
}

}  // namespace

OJson gradation_summary(const Scene& s, const std::vector<double>& diameter,
                        const std::vector<double>& mass, const std::vector<int>& cls) {
  const GradationSpec& g = s.stones.gradation;
  std::vector<std::pair<double, double>> dm;
  double total = 0.0;
  std::map<int, std::pair<double, std::size_t>> per_class;  // mass, count
  std::map<int, std::pair<double, double>> range;           // d_min, d_max
  for (std::size_t i = 0; i < diameter.size(); ++i) {
    dm.emplace_back(diameter[i], mass[i]);
    total += mass[i];
    auto& pc = per_class[cls[i]];
    pc.first += mass[i];
    pc.second += 1;
    auto [it, fresh] = range.try_emplace(cls[i], diameter[i], diameter[i]);
    it->second.first = std::min(it->second.first, diameter[i]);
    it->second.second = std::max(it->second.second, diameter[i]);
  }
  const double density = s.stones.continuous() ? g.density : 0.0;
  OJson out;
  out["kind"] = kind_name(s);
  OJson req;
  std::vector<double> req_share;  // requested mass share per class
  if (s.release.preset == Preset::explicit_list) {
    req = nullptr;
  } else if (s.stones.continuous()) {
    if (g.kind == GradationKind::standard) out["class"] = g.standard;
    req["d15"] = g.curve.diameter_at(0.15);
    req["d50"] = g.curve.diameter_at(0.50);
    req["d85"] = g.curve.diameter_at(0.85);
    req["m50"] = g.density * sphere_volume(req["d50"].get<double>());
    if (g.kind != GradationKind::curve) req["n_rrm"] = g.n_rrm;
    req["mean_mass"] = g.curve.mean_mass(g.density);
    req["total_mass"] = g.total_mass > 0.0 ? OJson(g.total_mass) : OJson();
    req["count"] = g.count > 0 ? OJson(g.count) : OJson();
    req["diameter_range"] = {g.curve.d_min(), g.curve.d_max()};
    for (std::size_t k = 0; k + 1 < g.bin_edges.size(); ++k) {
      req_share.push_back(g.curve.passing(g.bin_edges[k + 1]) - g.curve.passing(g.bin_edges[k]));
    }
  } else {
    std::vector<std::pair<double, double>> lumps;
    double m_all = 0.0;
    for (const auto& c : s.stones.classes) {
      const double m = c.count * c.density * sphere_volume(c.diameter);
      lumps.emplace_back(c.diameter, m);
      m_all += m;
    }
    for (const auto& l : lumps) req_share.push_back(l.second / m_all);
    req = quantiles(lumps, 0.0);
    req.erase("m50");
  }
  out["requested"] = req;
  OJson real = dm.empty() ? OJson() : quantiles(dm, density);
  if (!dm.empty()) {
    if (density <= 0.0) real.erase("m50");
    real["mean_mass"] = total / static_cast<double>(dm.size());
    real["total_mass"] = total;
    real["count"] = dm.size();
  }
  out["realised"] = real;
  OJson classes = OJson::array();
  for (const auto& [k, pc] : per_class) {
    OJson c;
    c["class"] = k;
    if (s.stones.continuous() && k < static_cast<int>(g.bin_names.size())) {
      c["name"] = g.bin_names[static_cast<std::size_t>(k)];
      c["d_min"] = g.bin_edges[static_cast<std::size_t>(k)];
      c["d_max"] = g.bin_edges[static_cast<std::size_t>(k) + 1];
    } else {
      c["d_min"] = range[k].first;
      c["d_max"] = range[k].second;
    }
    c["requested_mass_share"] = k >= 0 && k < static_cast<int>(req_share.size())
                                    ? OJson(req_share[static_cast<std::size_t>(k)])
                                    : OJson();
    c["realised_mass_share"] = pc.first / total;
    c["realised_mass"] = pc.first;
    c["count"] = pc.second;
    classes.push_back(c);
  }
  out["classes"] = classes;
  if (g.kind == GradationKind::standard && s.stones.continuous() && !dm.empty()) {
    out["en13383"] = en13383_check(*find_en13383(g.standard), g.density, dm, total,
                                   total / static_cast<double>(dm.size()));
  }
  return out;
}

}  // namespace riprap::scene

// The Monte Carlo ensemble: member m of a scene with seed S runs with seed
//   S_m = Rng(S, "uncertainty/member/<m>").next() >> 11   (53 bits: exact in JSON)
// (so a sampled gradation, the release order and packing and the turbulence are drawn anew) and
// five normal draws of the same generator, in this order whatever is enabled: release x, release
// y, heading, current speed, current direction, scaled by the /uncertainty standard deviations.
// The aggregate (montecarlo.json, landing_probability.csv, montecarlo.html) holds no wall times
// and no absolute paths: the same seed gives the same bytes, run here or through Slurm.
//
// Per class: the member means of drift_x and settling time, their mean over the members, the
// standard deviation between members and the 95 % confidence half-width of the ensemble mean,
// 1.96 sd / sqrt(N) (normal approximation; N >= 16 keeps the Student-t factor within 7 %).
// Landing-probability map: on one plan grid for all members, the share of members with at least
// one landing point (first bed contact) in the cell, and with a design thickness the share of
// members whose layer (analysis/placement.hpp thickness map of the resting stones, sampled at
// the cell centre) reaches it.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "analysis/placement.hpp"
#include "app/montecarlo.hpp"
#include "common/error.hpp"
#include "common/rng.hpp"
#include "scene/scene.hpp"

namespace riprap::app {
namespace {

using Json = io::OrderedJson;

struct Stat {
  double mean = 0.0, sd = 0.0, ci95 = 0.0;
  std::size_t n = 0;
};

Stat stat_of(const std::vector<double>& v) {
  Stat s;
  s.n = v.size();
  if (v.empty()) return s;
  for (double x : v) s.mean += x / static_cast<double>(v.size());
  if (v.size() > 1) {
    for (double x : v) s.sd += (x - s.mean) * (x - s.mean) / static_cast<double>(v.size() - 1);
    s.sd = std::sqrt(s.sd);
  }
  s.ci95 = 1.96 * s.sd / std::sqrt(static_cast<double>(v.size()));
  return s;
}

Json stat_json(const Stat& s) {
  return Json{{"mean", s.mean}, {"std", s.sd}, {"ci95", s.ci95}, {"members", s.n}};
}

std::vector<EnsembleMember> make_members(const scene::Scene& sc, int n) {
  const auto& u = sc.uncertainty;
  const auto& r = sc.release;
  std::vector<EnsembleMember> out;
  for (int m = 0; m < n; ++m) {
    Rng rng(sc.seed, "uncertainty/member/" + std::to_string(m));
    const std::uint64_t seed = rng.next() >> 11;
    double d[5];
    for (double& x : d) x = rng.normal();
    EnsembleMember e;
    e.folder = fmt::format("members/{:04d}", m);
    e.sets.push_back("seed=" + std::to_string(seed));
    if (u.position_error > 0.0) {
      const double x = r.position.x() + u.position_error * d[0];
      const double y = r.position.y() + u.position_error * d[1];
      e.sets.push_back(r.preset == scene::Preset::barge
                           ? fmt::format("release.position=[{},{}]", exact(x), exact(y))
                           : fmt::format("release.position=[{},{},{}]", exact(x), exact(y),
                                         exact(r.position.z())));
    }
    if (u.heading_error_deg > 0.0 &&
        (r.preset == scene::Preset::side_dump || r.preset == scene::Preset::barge))
      e.sets.push_back("release.heading_deg=" + exact(r.heading_deg + u.heading_error_deg * d[2]));
    if (u.current_speed > 0.0)
      e.sets.push_back("current.mean_speed=" +
                       exact(std::max(0.0, sc.current.mean_speed + u.current_speed * d[3])));
    if (u.current_direction_deg > 0.0)
      e.sets.push_back("current.direction_deg=" +
                       exact(sc.current.direction_deg + u.current_direction_deg * d[4]));
    out.push_back(std::move(e));
  }
  return out;
}

std::string svg_map(const std::vector<double>& p, int nx, int ny, double x0, double y0, double h,
                    const std::vector<std::array<double, 2>>& area, const std::string& title) {
  const double scale = std::min(640.0 / (nx * h), 480.0 / (ny * h));
  const double w = nx * h * scale, hh = ny * h * scale;
  std::ostringstream s;
  s << fmt::format(
      "<figure><figcaption>{}</figcaption><svg xmlns='http://www.w3.org/2000/svg' "
      "width='{:.0f}' height='{:.0f}' viewBox='0 0 {:.1f} {:.1f}'>",
      title, w + 60, hh + 30, w + 60, hh + 30);
  s << fmt::format("<rect x='0' y='0' width='{:.1f}' height='{:.1f}' fill='#fff' stroke='#888'/>",
                   w, hh);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double v = p[static_cast<std::size_t>(i + nx * j)];
      if (v <= 0.0) continue;
      const int c = static_cast<int>(std::lround(255.0 * (1.0 - v)));
      s << fmt::format(
          "<rect x='{:.2f}' y='{:.2f}' width='{:.2f}' height='{:.2f}' "
          "fill='rgb({},{},255)'/>",
          i * h * scale, hh - (j + 1) * h * scale, h * scale + 0.3, h * scale + 0.3, c, c);
    }
  if (area.size() >= 3) {
    s << "<polygon fill='none' stroke='#d00' stroke-width='2' points='";
    for (const auto& a : area)
      s << fmt::format("{:.1f},{:.1f} ", (a[0] - x0) * scale, hh - (a[1] - y0) * scale);
    s << "'/>";
  }
  s << fmt::format(
      "<text x='2' y='{:.0f}' font-size='11'>x {:.1f}..{:.1f} m, y {:.1f}..{:.1f} m; "
      "white 0, blue 1; red: design area</text>",
      hh + 22, x0, x0 + nx * h, y0, y0 + ny * h);
  s << "</svg></figure>\n";
  return s.str();
}

}  // namespace

int montecarlo_command(const MonteCarloOptions& opt) {
  const EnsembleOptions& o = opt.ensemble;
  const scene::Scene sc = scene::load_scene_file(o.scene, o.overrides);
  const int n = opt.members > 0 ? opt.members : sc.uncertainty.members;
  if (n < 2) throw InputError("--members", std::to_string(n), "at least 2 members for a spread");
  std::vector<EnsembleMember> members = make_members(sc, n);
  const std::string tier = pin_auto_coupling(o.scene, o.overrides, members, "montecarlo");
  if (!tier.empty() && !o.quiet) std::fprintf(stderr, "riprap: %s\n", tier.c_str());
  const std::filesystem::path out = std::filesystem::absolute(o.out);
  if (o.emit == "slurm") {
    std::vector<std::string> gather{"montecarlo", std::filesystem::absolute(o.scene).string(),
                                    "--out",      out.string(),
                                    "--members",  std::to_string(n),
                                    "--gather"};
    if (opt.cell > 0.0) gather.insert(gather.end(), {"--cell", exact(opt.cell)});
    for (const auto& s : o.overrides) gather.insert(gather.end(), {"--set", s});
    for (const auto& p : emit_slurm(o, "montecarlo", members, gather))
      std::printf("%s\n", p.string().c_str());
    return 0;
  }
  std::filesystem::create_directories(out);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<int> codes(members.size(), 0);
  if (!o.gather) codes = run_members(o, members);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Read the members.
  std::vector<Json> sums;
  Json runs = Json::array();
  for (std::size_t m = 0; m < members.size(); ++m) {
    Json r{{"folder", members[m].folder}, {"sets", members[m].sets}};
    const bool ok =
        codes[m] == 0 && std::filesystem::exists(out / members[m].folder / "summary.json");
    r["status"] = ok ? "done" : "failed";
    runs.push_back(r);
    if (ok) sums.push_back(read_member_summary(out / members[m].folder));
  }
  if (sums.empty()) throw std::runtime_error("no member finished (see DIR/members/*.log)");

  // Per class.
  std::map<int, std::vector<double>> drift, settle, stone_drift;
  for (const Json& s : sums) {
    for (const auto& c : s["classes"]) {
      if (c["landed"].get<int>() == 0) continue;
      drift[c["class"].get<int>()].push_back(c["drift_x"]["mean"].get<double>());
      settle[c["class"].get<int>()].push_back(c["settling_time"]["mean"].get<double>());
    }
    for (const auto& st : s["stones"])
      if (!st["drift_x"].is_null()) stone_drift[st["class"].get<int>()].push_back(st["drift_x"]);
  }
  Json classes = Json::array();
  for (const auto& [cls, v] : drift) {
    classes.push_back(Json{{"class", cls},
                           {"drift_x", stat_json(stat_of(v))},
                           {"settling_time", stat_json(stat_of(settle[cls]))},
                           {"stone_drift_x_std", stat_of(stone_drift[cls]).sd}});
  }

  // Landing-probability map on one grid.
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  std::vector<analysis::DepositStone> first;
  for (const auto& st : sums.front()["stones"]) {
    analysis::DepositStone d;
    d.diameter = st["diameter"];
    first.push_back(d);
  }
  for (const Json& s : sums)
    for (const auto& st : s["stones"]) {
      if (st["landing_point"].is_null()) continue;
      xmin = std::min(xmin, st["landing_point"][0].get<double>());
      xmax = std::max(xmax, st["landing_point"][0].get<double>());
      ymin = std::min(ymin, st["landing_point"][1].get<double>());
      ymax = std::max(ymax, st["landing_point"][1].get<double>());
    }
  for (const auto& a : sc.design.area) {
    xmin = std::min(xmin, a[0]);
    xmax = std::max(xmax, a[0]);
    ymin = std::min(ymin, a[1]);
    ymax = std::max(ymax, a[1]);
  }
  if (!(xmax >= xmin)) throw std::runtime_error("no stone of any member landed");
  const double h = opt.cell > 0.0 ? opt.cell
                   : sc.design.map_cell_size > 0.0
                       ? sc.design.map_cell_size
                       : analysis::auto_cell_size(first, std::max(xmax - xmin, ymax - ymin));
  const double x0 = std::floor(xmin / h) * h - h, y0 = std::floor(ymin / h) * h - h;
  const int nx = static_cast<int>(std::ceil((xmax - x0) / h)) + 1;
  const int ny = static_cast<int>(std::ceil((ymax - y0) / h)) + 1;
  if (static_cast<double>(nx) * ny > 4e6)
    throw InputError("--cell", exact(h), "a cell size giving at most 4e6 map cells");
  const std::size_t cells = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  std::vector<double> p_land(cells, 0.0), p_thick(cells, 0.0);
  const bool thick = sc.design.thickness > 0.0 && sc.design.area.size() >= 3;
  std::vector<double> coverage;
  for (const Json& s : sums) {
    std::vector<std::uint8_t> hit(cells, 0);
    std::vector<analysis::DepositStone> dep;
    for (const auto& st : s["stones"]) {
      if (!st["landing_point"].is_null()) {
        const int i = static_cast<int>(std::floor((st["landing_point"][0].get<double>() - x0) / h));
        const int j = static_cast<int>(std::floor((st["landing_point"][1].get<double>() - y0) / h));
        if (i >= 0 && j >= 0 && i < nx && j < ny) hit[static_cast<std::size_t>(i + nx * j)] = 1;
      }
      analysis::DepositStone d;
      d.x = st["final_position"][0];
      d.y = st["final_position"][1];
      d.diameter = st["diameter"];
      d.mass = st["mass"];
      d.cls = st["class"];
      d.resting = st["status"] == "landed";
      dep.push_back(d);
    }
    for (std::size_t c = 0; c < cells; ++c) p_land[c] += hit[c] / static_cast<double>(sums.size());
    if (!thick) continue;
    analysis::PlacementSpec ps;
    for (const auto& a : sc.design.area) ps.area.push_back({a[0], a[1]});
    ps.thickness = sc.design.thickness;
    ps.porosity = sc.design.porosity;
    ps.current_direction_deg = sc.current.direction_deg;
    ps.cell_size = h;
    const analysis::Placement pl = analysis::evaluate_placement(ps, dep);
    if (pl.coverage) coverage.push_back(*pl.coverage);
    const auto& mp = pl.map;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int mi = static_cast<int>(std::floor((x0 + (i + 0.5) * h - mp.x0) / mp.h));
        const int mj = static_cast<int>(std::floor((y0 + (j + 0.5) * h - mp.y0) / mp.h));
        if (mi < 0 || mj < 0 || mi >= mp.nx || mj >= mp.ny) continue;
        if (mp.thickness[mp.index(mi, mj)] >= sc.design.thickness)
          p_thick[static_cast<std::size_t>(i + nx * j)] += 1.0 / static_cast<double>(sums.size());
      }
  }

  Json agg{{"scene", sc.name},
           {"seed", sc.seed},
           {"members", n},
           {"members_done", sums.size()},
           {"coupling_tier", tier},
           {"uncertainty",
            {{"position_error", sc.uncertainty.position_error},
             {"heading_error_deg", sc.uncertainty.heading_error_deg},
             {"current_speed", sc.uncertainty.current_speed},
             {"current_direction_deg", sc.uncertainty.current_direction_deg}}},
           {"classes", classes},
           {"map",
            {{"origin", {x0, y0}},
             {"cell_size", h},
             {"cells", {nx, ny}},
             {"file", "landing_probability.csv"}}},
           {"runs", runs}};
  if (thick)
    agg["design"] = {{"thickness", sc.design.thickness},
                     {"coverage", stat_json(stat_of(coverage))}};
  write_text_atomic(out / "montecarlo.json", agg.dump(2) + "\n");
  std::ostringstream csv;
  csv << "x,y,p_landing" << (thick ? ",p_design_thickness" : "") << "\n";
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t c = static_cast<std::size_t>(i + nx * j);
      csv << exact(x0 + (i + 0.5) * h) << ',' << exact(y0 + (j + 0.5) * h) << ','
          << exact(p_land[c]);
      if (thick) csv << ',' << exact(p_thick[c]);
      csv << '\n';
    }
  write_text_atomic(out / "landing_probability.csv", csv.str());
  std::ostringstream html;
  html << "<!doctype html><html><head><meta charset='utf-8'><title>Monte Carlo: " << sc.name
       << "</title><style>body{font-family:sans-serif;max-width:60em;margin:1em auto}"
          "td,th{padding:2px 8px;text-align:right}</style></head><body>\n"
       << fmt::format(
              "<h1>Monte Carlo: {}</h1><p>{} members ({} finished), seed {}; "
              "perturbations: positioning error {} m, heading {} deg, current speed {} "
              "m/s, direction {} deg (standard deviations); every member draws its "
              "stones, order and turbulence from its own seed.</p>\n",
              sc.name, n, sums.size(), sc.seed, sc.uncertainty.position_error,
              sc.uncertainty.heading_error_deg, sc.uncertainty.current_speed,
              sc.uncertainty.current_direction_deg)
       << "<h2>Drift per class</h2><table><tr><th>class</th><th>drift_x mean [m]</th>"
          "<th>95 % band of the mean [m]</th><th>sd between members [m]</th>"
          "<th>sd of single stones [m]</th><th>settling time [s]</th></tr>\n";
  for (const auto& c : classes)
    html << fmt::format(
        "<tr><td>{}</td><td>{:.3f}</td><td>&plusmn; {:.3f}</td><td>{:.3f}</td>"
        "<td>{:.3f}</td><td>{:.2f} &plusmn; {:.2f}</td></tr>\n",
        c["class"].get<int>(), c["drift_x"]["mean"].get<double>(),
        c["drift_x"]["ci95"].get<double>(), c["drift_x"]["std"].get<double>(),
        c["stone_drift_x_std"].get<double>(), c["settling_time"]["mean"].get<double>(),
        c["settling_time"]["ci95"].get<double>());
  html << "</table>\n<h2>Landing probability</h2>"
       << svg_map(p_land, nx, ny, x0, y0, h, sc.design.area,
                  fmt::format("Share of members with a stone landing in each {:.2f} m cell", h));
  if (thick) {
    html << svg_map(
        p_thick, nx, ny, x0, y0, h, sc.design.area,
        fmt::format("Share of members reaching the design thickness {} m", sc.design.thickness));
    const Stat cv = stat_of(coverage);
    html << fmt::format(
        "<p>Design coverage (share of the area at the design thickness): "
        "{:.3f} &plusmn; {:.3f} (95 % band of the mean).</p>\n",
        cv.mean, cv.ci95);
  }
  html << "<p>Data: montecarlo.json, landing_probability.csv; members in "
          "members/.</p></body></html>\n";
  write_text_atomic(out / "montecarlo.html", html.str());
  write_text_atomic(
      out / "montecarlo-timing.json",
      Json{{"wall_time_s", wall}, {"jobs", o.jobs}, {"gather_only", o.gather}}.dump(2) + "\n");
  if (!o.quiet)
    std::printf("Monte Carlo: %zu/%d members, %.1f s; %s\n", sums.size(), n, wall,
                (out / "montecarlo.html").string().c_str());
  return sums.size() == members.size() ? 0 : 1;
}

}  // namespace riprap::app

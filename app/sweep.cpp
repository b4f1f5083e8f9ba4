// riprap sweep SCENE --out DIR --vary key=v1,v2,... [--vary ...]: the Cartesian product of the
// varied keys (the first --vary changes slowest), one ordinary run per point in DIR/runs/NNNN,
// and one combined report: per class the settling time and the drift against the first varied
// key (the study's figure 2 and its drift companion), with the trends the study states
// (SPEC.md, the reference case) checked per class: for a given size, settling time and drift
// increase with the current speed.
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/montecarlo.hpp"
#include "common/error.hpp"
#include "scene/scene.hpp"

namespace riprap::app {
namespace {

using Json = io::OrderedJson;

struct Axis {
  std::string key;
  std::vector<std::string> values;
};

Axis parse_vary(const std::string& v) {
  const auto eq = v.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 >= v.size())
    throw InputError("--vary", v, "key.path=v1,v2,... (at least one value)");
  Axis a{v.substr(0, eq), {}};
  std::string cur;
  for (char c : v.substr(eq + 1)) {
    if (c == ',') {
      a.values.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  a.values.push_back(cur);
  for (const auto& x : a.values)
    if (x.empty()) throw InputError("--vary", v, "no empty value between commas");
  return a;
}

std::string svg_lines(const std::vector<double>& x, const std::map<int, std::vector<double>>& y,
                      const std::string& xlabel, const std::string& ylabel) {
  double ymin = 1e300, ymax = -1e300;
  for (const auto& [c, v] : y)
    for (double q : v)
      if (std::isfinite(q)) ymin = std::min(ymin, q), ymax = std::max(ymax, q);
  if (!(ymax >= ymin) || x.size() < 2) return "<p>(no chart: fewer than two points)</p>";
  if (ymax - ymin < 1e-9) ymax = ymin + 1.0;
  const double x0 = x.front(), x1 = x.back();
  const double W = 520, H = 300, L = 60, B = 40;
  auto px = [&](double v) { return L + (v - x0) / (x1 - x0) * W; };
  auto py = [&](double v) { return H - (v - ymin) / (ymax - ymin) * (H - 20); };
  static const char* colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728",
                                  "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};
  std::ostringstream s;
  s << fmt::format("<svg xmlns='http://www.w3.org/2000/svg' width='{}' height='{}'>", W + L + 120,
                   H + B);
  s << fmt::format("<line x1='{}' y1='{}' x2='{}' y2='{}' stroke='#000'/>", L, H, L + W, H);
  s << fmt::format("<line x1='{}' y1='0' x2='{}' y2='{}' stroke='#000'/>", L, L, H);
  for (double v : x)
    s << fmt::format("<text x='{:.1f}' y='{}' font-size='11' text-anchor='middle'>{:g}</text>",
                     px(v), H + 14, v);
  s << fmt::format("<text x='{:.1f}' y='{}' font-size='12' text-anchor='middle'>{}</text>",
                   L + W / 2, H + 32, xlabel);
  s << fmt::format("<text x='4' y='12' font-size='12'>{} ({:.3g}..{:.3g})</text>", ylabel, ymin,
                   ymax);
  int k = 0;
  for (const auto& [c, v] : y) {
    const char* col = colours[k++ % 8];
    s << "<polyline fill='none' stroke='" << col << "' stroke-width='2' points='";
    for (std::size_t i = 0; i < v.size() && i < x.size(); ++i)
      if (std::isfinite(v[i])) s << fmt::format("{:.1f},{:.1f} ", px(x[i]), py(v[i]));
    s << "'/>";
    s << fmt::format("<text x='{}' y='{}' font-size='11' fill='{}'>class {}</text>", L + W + 10,
                     14 + 14 * k, col, c);
  }
  s << "</svg>";
  return s.str();
}

}  // namespace

int sweep_command(const SweepOptions& opt) {
  const EnsembleOptions& o = opt.ensemble;
  if (opt.vary.empty()) throw InputError("--vary", "none", "at least one --vary key=v1,v2,...");
  std::vector<Axis> axes;
  for (const auto& v : opt.vary) axes.push_back(parse_vary(v));
  // Every point must be a valid scene before anything runs (exit 2 naming the key).
  std::vector<EnsembleMember> runs;
  std::vector<std::vector<std::string>> values;
  std::size_t total = 1;
  for (const auto& a : axes) total *= a.values.size();
  if (total > 100000) throw InputError("--vary", std::to_string(total), "at most 100000 runs");
  for (std::size_t r = 0; r < total; ++r) {
    EnsembleMember m;
    m.folder = fmt::format("runs/{:04d}", r);
    std::vector<std::string> v(axes.size());
    std::size_t rest = r;
    for (std::size_t k = axes.size(); k-- > 0;) {
      v[k] = axes[k].values[rest % axes[k].values.size()];
      rest /= axes[k].values.size();
    }
    for (std::size_t k = 0; k < axes.size(); ++k) m.sets.push_back(axes[k].key + "=" + v[k]);
    std::vector<std::string> all = o.overrides;
    all.insert(all.end(), m.sets.begin(), m.sets.end());
    (void)scene::load_scene_file(o.scene, all);
    runs.push_back(m);
    values.push_back(v);
  }
  const std::string tier = pin_auto_coupling(o.scene, o.overrides, runs, "sweep");
  if (!tier.empty() && !o.quiet) std::fprintf(stderr, "riprap: %s\n", tier.c_str());
  const std::filesystem::path out = std::filesystem::absolute(o.out);
  if (o.emit == "slurm") {
    std::vector<std::string> gather{"sweep", std::filesystem::absolute(o.scene).string(), "--out",
                                    out.string(), "--gather"};
    for (const auto& v : opt.vary) gather.insert(gather.end(), {"--vary", v});
    for (const auto& s : o.overrides) gather.insert(gather.end(), {"--set", s});
    for (const auto& p : emit_slurm(o, "sweep", runs, gather))
      std::printf("%s\n", p.string().c_str());
    return 0;
  }
  std::filesystem::create_directories(out);
  std::vector<int> codes(runs.size(), 0);
  if (!o.gather) codes = run_members(o, runs);

  // Combined table: per run, per class.
  Json rows = Json::array();
  std::map<int, std::vector<double>> settle, drift;  // by class, over the first axis (others at
                                                     // their first value)
  std::vector<double> xs;
  std::vector<std::filesystem::path> dirs;
  const std::size_t stride = total / axes[0].values.size();
  bool numeric = true;
  for (const auto& v : axes[0].values) {
    char* end = nullptr;
    const double d = std::strtod(v.c_str(), &end);
    numeric &= end != v.c_str() && *end == '\0';
    xs.push_back(d);
  }
  for (std::size_t r = 0; r < runs.size(); ++r) {
    Json row{{"folder", runs[r].folder}, {"sets", runs[r].sets}};
    const bool ok = codes[r] == 0 && std::filesystem::exists(out / runs[r].folder / "summary.json");
    row["status"] = ok ? "done" : "failed";
    Json cls = Json::array();
    if (ok) {
      dirs.push_back(out / runs[r].folder);
      const Json s = read_member_summary(out / runs[r].folder);
      for (const auto& c : s["classes"]) {
        const bool landed = c["landed"].get<int>() > 0;
        const double st = landed ? c["settling_time"]["mean"].get<double>() : NAN;
        const double dx = landed ? c["drift_x"]["mean"].get<double>() : NAN;
        cls.push_back(Json{{"class", c["class"]},
                           {"diameter", c["diameter"]},
                           {"landed", c["landed"]},
                           {"exited", c["exited"]},
                           {"settling_time_mean", landed ? Json(st) : Json(nullptr)},
                           {"drift_x_mean", landed ? Json(dx) : Json(nullptr)}});
        if (r % stride == 0) {
          settle[c["class"].get<int>()].push_back(st);
          drift[c["class"].get<int>()].push_back(dx);
        }
      }
    }
    row["classes"] = cls;
    rows.push_back(row);
  }
  // Trends along the first axis (study: settling time and drift increase with current speed).
  Json trends = Json::array();
  auto trend = [](const std::vector<double>& v) {
    bool up = true, down = true;
    for (std::size_t i = 1; i < v.size(); ++i) {
      up &= v[i] > v[i - 1];
      down &= v[i] < v[i - 1];
    }
    return up ? "increases" : down ? "decreases" : "not monotonic";
  };
  for (const auto& [c, st] : settle) {
    const auto& dx = drift[c];
    trends.push_back(Json{{"class", c},
                          {"settling_time", st},
                          {"settling_time_trend", trend(st)},
                          {"settling_time_change", st.back() - st.front()},
                          {"drift_x", dx},
                          {"drift_x_trend", trend(dx)},
                          {"study_settling_time", "increases with current speed"},
                          {"study_drift", "increases with current speed"}});
  }
  Json agg{{"scene", std::filesystem::path(o.scene).filename().string()},
           {"vary", opt.vary},
           {"first_axis", {{"key", axes[0].key}, {"values", axes[0].values}}},
           {"runs", rows},
           {"coupling_tier", tier},
           {"trends", trends}};
  write_text_atomic(out / "sweep.json", agg.dump(2) + "\n");
  std::ostringstream html;
  html << "<!doctype html><html><head><meta charset='utf-8'><title>Sweep</title><style>"
          "body{font-family:sans-serif;max-width:60em;margin:1em auto}td,th{padding:2px 8px}"
          "</style></head><body><h1>Sweep of "
       << std::filesystem::path(o.scene).filename().string() << "</h1>\n<p>" << total
       << " runs; varied: ";
  for (const auto& v : opt.vary) html << "<code>" << v << "</code> ";
  html << "</p>\n";
  if (numeric && xs.size() >= 2) {
    html << "<h2>Settling time against " << axes[0].key << " per class (the study's figure 2)</h2>"
         << svg_lines(xs, settle, axes[0].key, "mean settling time [s]") << "<h2>Drift against "
         << axes[0].key << " per class</h2>"
         << svg_lines(xs, drift, axes[0].key, "mean drift_x [m]");
  }
  html << "<h2>Trends against the study's</h2><table><tr><th>class</th><th>settling time [s]</th>"
          "<th>trend (study: increases)</th><th>drift_x [m]</th><th>trend (study: increases)"
          "</th></tr>\n";
  for (const auto& t : trends) {
    std::string st, dx;
    for (const auto& v : t["settling_time"]) st += fmt::format("{:.3f} ", v.get<double>());
    for (const auto& v : t["drift_x"]) dx += fmt::format("{:.2f} ", v.get<double>());
    html << fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                        t["class"].get<int>(), st, t["settling_time_trend"].get<std::string>(), dx,
                        t["drift_x_trend"].get<std::string>());
  }
  html << "</table>\n<p>Data: sweep.json; runs in runs/; per-run reports in runs/NNNN/"
          "report.html; comparison page compare/comparison.html (riprap report).</p>"
          "</body></html>\n";
  write_text_atomic(out / "sweep.html", html.str());
  // The comparison page of `riprap report A B ... --out` (needs each run's results.h5).
  if (dirs.size() >= 2 && !o.gather) {
    try {
      std::filesystem::create_directories(out / "compare");
      report_command(dirs, out / "compare", false);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "riprap: sweep: no comparison page: %s\n", e.what());
    }
  }
  if (!o.quiet)
    std::printf("sweep: %zu runs; %s\n", runs.size(), (out / "sweep.html").string().c_str());
  for (int c : codes)
    if (c != 0) return 1;
  return 0;
}

}  // namespace riprap::app

#include "bench/ladder/page.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkNew.h>
#include <vtkPlotPoints.h>
#include <kainjow/mustache.hpp>

#include "common/text_file.hpp"
#include "render/chart_style.hpp"
#include "render/offscreen.hpp"
#include "render/plot_util.hpp"
#include "render/report.hpp"
#include "render/report_files.hpp"

namespace riprap::ladder {

namespace {

using Data = kainjow::mustache::data;

// An error of exactly zero (the reference against itself, an output-cadence rung) has no place
// on a log axis: it is drawn at this floor, and the caption says so.
constexpr double kErrorFloor = 1e-4;  // 0.01 %

const Result* find(const std::vector<Result>& rs, const std::string& name) {
  for (const auto& r : rs)
    if (r.rung.name == name) return &r;
  return nullptr;
}

double reference_time(const std::vector<Result>& rs, const Result& r) {
  const Result* ref = find(rs, r.rung.reference.empty() ? r.rung.name : r.rung.reference);
  return ref && ref->ran && !ref->failed ? ref->time_s : 0.0;
}

const Result* find_auto(const std::vector<Result>& rs) {
  for (const auto& r : rs)
    if (r.rung.is_auto) return &r;
  return nullptr;
}

const Result* find_noise(const std::vector<Result>& rs) {
  for (const auto& r : rs)
    if (r.rung.noise) return &r;
  return nullptr;
}

// The x axis and the table's time column.
std::string time_title(TimeMeasure m) {
  return m == TimeMeasure::wall ? "wall time of the run [s]"
                                : "CPU time of the run, one thread, companion subtracted [s]";
}

std::string pct(double v) {
  return fmt::format("{:.2f}", 100.0 * v);
}

std::string read_bytes(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + f.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

enum class Metric { drift, wasserstein };

double metric(const RunError& e, Metric m) {
  return m == Metric::drift ? e.drift_err : e.wasserstein_rel;
}

// Time against error, log-log: one colour per knob, auto a large diamond, the reference a
// square, the other realisation a cross, the Pareto front (on the drift error) a grey line.
void pareto_figure(const std::vector<Result>& rs, Metric m, TimeMeasure tm,
                   const std::filesystem::path& png) {
  render::Canvas canvas(1200, 640);
  vtkNew<vtkChartXY> chart;
  canvas.context_view()->GetScene()->AddItem(chart);
  const std::string y_title = m == Metric::drift ? "largest class error of mean drift x [-]"
                                                 : "largest class W1 of drift x / mean drift [-]";
  render::style_chart(chart,
                      m == Metric::drift ? "Run time against error: class mean drift"
                                         : "Run time against error: landing distribution",
                      time_title(tm), y_title);
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  std::vector<std::string> knobs;
  for (const auto& r : rs) {
    if (!r.error || r.rung.is_auto || r.rung.noise || r.rung.reference.empty()) continue;
    if (!r.rung.same_run_as.empty() || r.rung.check) continue;
    if (std::find(knobs.begin(), knobs.end(), r.rung.knob) == knobs.end())
      knobs.push_back(r.rung.knob);
  }
  double t0 = 1e300, t1 = 0.0, e0 = 1e300, e1 = 0.0;
  auto extend = [&](double t, double e) {
    t0 = std::min(t0, t);
    t1 = std::max(t1, t);
    e0 = std::min(e0, e);
    e1 = std::max(e1, e);
  };
  auto y_of = [&](const Result& r) { return std::max(metric(*r.error, m), kErrorFloor); };
  for (std::size_t k = 0; k < knobs.size(); ++k) {
    std::vector<double> x, y;
    for (const auto& r : rs) {
      if (!r.error || r.rung.knob != knobs[k] || r.rung.is_auto || r.rung.noise) continue;
      if (!r.rung.same_run_as.empty() || r.rung.reference.empty()) continue;
      x.push_back(r.time_s);
      y.push_back(y_of(r));
      extend(x.back(), y.back());
    }
    render::add_points(chart, x, y,
                       render::class_colour(static_cast<int>(k), static_cast<int>(knobs.size())),
                       9.0f, knobs[k]);
  }
  auto single = [&](const Result& r, const render::Rgb& c, float size, const std::string& label,
                    int marker) {
    const double y = y_of(r);
    extend(r.time_s, y);
    render::add_points(chart, {r.time_s}, {y}, c, size, label, marker);
  };
  for (const auto& r : rs) {
    if (!r.error) continue;
    if (r.rung.reference.empty())
      single(r, {0.2, 0.2, 0.2}, 11.0f, "reference: " + r.rung.name + " (error 0, at the floor)",
             vtkPlotPoints::SQUARE);
    else if (r.rung.noise)
      single(r, {0.85, 0.1, 0.1}, 13.0f, "other realisation (" + r.rung.value + "): noise floor",
             vtkPlotPoints::CROSS);
    else if (r.rung.is_auto)
      single(r, {0.9, 0.45, 0.0}, 18.0f, "auto: what the scene runs with", vtkPlotPoints::DIAMOND);
  }
  if (m == Metric::drift) {
    auto front = pareto_front(rs);
    std::sort(front.begin(), front.end(),
              [&](std::size_t a, std::size_t b) { return rs[a].time_s < rs[b].time_s; });
    std::vector<double> x, y;
    for (auto i : front) {
      x.push_back(rs[i].time_s);
      y.push_back(y_of(rs[i]));
    }
    if (x.size() >= 2) render::add_line(chart, x, y, {0.6, 0.6, 0.6}, 1.5f, "Pareto front");
  }
  // The target line.
  if (t1 > 0.0) {
    const double tgt = m == Metric::drift ? kTargetDrift : 0.0;
    if (tgt > 0.0) {
      extend(t0, tgt);
      render::add_line(chart, {t0 / 1.5, t1 * 1.5}, {tgt, tgt}, {0.85, 0.1, 0.1}, 1.0f,
                       fmt::format("target {} %", 100.0 * tgt));
    }
  }
  if (!(t1 > 0.0)) {
    t0 = 1.0;
    t1 = 10.0;
    e0 = kErrorFloor;
    e1 = 1.0;
  }
  vtkAxis* ax = chart->GetAxis(vtkAxis::BOTTOM);
  vtkAxis* ay = chart->GetAxis(vtkAxis::LEFT);
  ax->SetLogScale(true);
  ay->SetLogScale(true);
  ax->SetBehavior(vtkAxis::FIXED);
  ay->SetBehavior(vtkAxis::FIXED);
  ax->SetUnscaledRange(t0 / 1.5, t1 * 1.5);
  // Room above the data for the legend (about 22 px a row in a 520 px plot).
  const double rows = static_cast<double>(knobs.size() + 5);
  const double decades = std::log10(std::max(e1, 2.0 * e0) / e0) + 0.3;
  const double frac = std::min(0.6, 22.0 * rows / 520.0);
  ay->SetUnscaledRange(e0 / 2.0, e0 * std::pow(10.0, decades / (1.0 - frac)));
  canvas.write_png(png);
}

Json error_json(const RunError& e) {
  Json j;
  j["drift_error"] = e.drift_err;
  j["settling_error"] = e.settling_err;
  j["wasserstein_relative"] = e.wasserstein_rel;
  j["landed_share_difference"] = e.landed_share_diff;
  j["design_share_difference"] = e.design_share_diff ? Json(*e.design_share_diff) : Json(nullptr);
  j["within_target"] = e.within_target();
  Json cls = Json::array();
  for (const auto& c : e.classes) {
    cls.push_back({{"class", c.cls},
                   {"diameter", c.diameter},
                   {"comparable", c.comparable},
                   {"drift_x_mean", c.drift},
                   {"drift_x_mean_reference", c.drift_ref},
                   {"drift_error", c.drift_err},
                   {"settling_time_mean", c.settling},
                   {"settling_time_mean_reference", c.settling_ref},
                   {"settling_error", c.settling_err},
                   {"wasserstein", c.wasserstein},
                   {"wasserstein_relative", c.wasserstein_rel}});
  }
  j["classes"] = cls;
  return j;
}

}  // namespace

Json ladder_json(const SceneFacts& f, const std::vector<Result>& rs) {
  Json j;
  j["scene"] = f.name;
  j["stones"] = f.stones;
  j["contacts"] = f.contacts;
  j["rayleigh_time_smallest_stone"] = f.rayleigh_min;
  const TimeMeasure tm = time_measure(f);
  j["time_measure"] = tm == TimeMeasure::wall ? "wall" : "cpu";
  j["time_meaning"] = time_title(tm);
  if (f.two_way) {
    j["cell_size_auto"] = f.cell_size_auto;
    j["dt_max"] = f.dt_max;
  }
  j["target"] = {{"drift", kTargetDrift},
                 {"settling", kTargetSettling},
                 {"meaning",
                  "every size class's mean drift x and mean settling time (landed stones) within "
                  "this fraction of the reference run's"}};
  const auto front = pareto_front(rs);
  Json rungs = Json::array();
  for (std::size_t i = 0; i < rs.size(); ++i) {
    const auto& r = rs[i];
    Json q;
    q["name"] = r.rung.name;
    q["tier"] = r.rung.tier;
    q["knob"] = r.rung.knob;
    q["value"] = r.rung.value;
    q["sets"] = r.rung.sets;
    q["reference"] = r.rung.reference;
    q["auto"] = r.rung.is_auto;
    q["noise"] = r.rung.noise;
    q["ran"] = r.ran;
    q["failed"] = r.failed;
    if (r.failed) q["failure"] = r.failure;
    if (r.ran && !r.failed) {
      q["wall_s"] = r.wall_s;
      q["cpu_s"] = r.cpu_s;
      if (!r.rung.companion.empty()) {
        q["companion"] = r.rung.companion;
        q["companion_cpu_s"] = r.companion_cpu_s;
      }
      q["time_s"] = r.time_s;
      const double rw = reference_time(rs, r);
      q["time_fraction_of_reference"] = rw > 0.0 ? Json(r.time_s / rw) : Json(nullptr);
    }
    // The grid the two-way run used (summary.json run.fidelity.two_way): cell, steps, the step
    // range (dt_max binding or the CFL bound below it).
    if (r.summary.is_object() && r.summary.contains("run") &&
        r.summary["run"].contains("fidelity") && r.summary["run"]["fidelity"].contains("two_way")) {
      const auto& t = r.summary["run"]["fidelity"]["two_way"];
      Json g;
      for (const char* k : {"cell_size", "grid_cells", "fluid_steps", "dt_min", "dt_max"})
        if (t.contains(k)) g[k] = t[k];
      // wall seconds of the fluid and the DEM (summary.json wall_time; older summaries held
      // them in run.fidelity.two_way as wall_seconds_fluid / wall_seconds_dem)
      const auto& w = r.summary.contains("wall_time") ? r.summary["wall_time"] : Json::object();
      for (const auto& [now, old] :
           {std::pair{"fluid_s", "wall_seconds_fluid"}, std::pair{"dem_s", "wall_seconds_dem"}}) {
        if (w.contains(now)) {
          g[old] = w[now];
        } else if (t.contains(old)) {
          g[old] = t[old];
        }
      }
      q["two_way"] = g;
    }
    q["pareto"] = std::find(front.begin(), front.end(), i) != front.end();
    q["error"] = r.error ? error_json(*r.error) : Json(nullptr);
    rungs.push_back(q);
  }
  j["rungs"] = rungs;
  Json cheapest = Json::array();
  std::vector<std::string> knobs;
  for (const auto& r : rs)
    if (!r.rung.is_auto && !r.rung.noise && !r.rung.reference.empty() &&
        r.rung.same_run_as.empty() && !r.rung.check &&
        std::find(knobs.begin(), knobs.end(), r.rung.knob) == knobs.end())
      knobs.push_back(r.rung.knob);
  for (const auto& k : knobs) {
    const long b = cheapest_within_target(rs, k);
    cheapest.push_back(
        {{"knob", k},
         {"rung", b >= 0 ? Json(rs[static_cast<std::size_t>(b)].rung.name) : Json(nullptr)}});
  }
  j["cheapest_within_target"] = cheapest;
  return j;
}

const std::string& ladder_css() {
  return render::report_css_template();
}

void write_page(const SceneFacts& f, const std::vector<Result>& rs,
                const std::filesystem::path& out_dir) {
  const auto figs = out_dir / "figures";
  std::filesystem::create_directories(figs);
  const Json j = ladder_json(f, rs);
  write_text_atomic(out_dir / "ladder.json", j.dump(1) + "\n");

  Data d;
  d.set("css", ladder_css());
  d.set("scene_name", f.name);
  d.set("stones", std::to_string(f.stones));
  d.set("target_drift", pct(kTargetDrift));
  d.set("target_settling", pct(kTargetSettling));
  d.set("rayleigh", fmt::format("{:.4g}", f.rayleigh_min));
  const TimeMeasure tm = time_measure(f);
  d.set("time_title", tm == TimeMeasure::wall ? "wall [s]" : "CPU [s]");
  d.set("time_method",
        tm == TimeMeasure::wall
            ? "Time is the wall time of the whole `riprap run` (HDF5 and VTK output on, the report "
              "off) on this machine."
            : "Time is the CPU time (user + system) of the whole `riprap run`, run with one "
              "thread (OMP_NUM_THREADS=1, niced beside other work, where wall time means little) "
              "and with the VTK and HDF5 output off (output changes no result), minus the CPU "
              "time of the rung named as its companion: a two-way run also runs the scene "
              "one-way for summary.json landing_shift, and that one-way run is the one-way rung "
              "(for another seed, approximately).");
  d.set("reference_method",
        f.two_way
            ? fmt::format("The two-way reference is the finest setting affordable here: fluid cell "
                          "0.5 × the automatic {} m and fluid step bound dt_max {} s (an eighth "
                          "of the scene's). Its convergence: the row reference-dt-{} (the same "
                          "cell at twice the step: the two finest rungs) and the rows marked "
                          "convergence, which compare two runs of the ladder.",
                          fmt::format("{:.4g}", f.cell_size_auto),
                          fmt::format("{:.4g}", 0.125 * f.dt_max),
                          fmt::format("{:.6g}", 0.25 * f.dt_max))
            : fmt::format("The contact-tier reference is the finest setting: fixed DEM step 0.05 "
                          "× the Rayleigh time of the smallest stone (t<sub>R</sub> = {:.4g} s), "
                          "fluid load at every contact substep, outer step 2.5 ms.",
                          f.rayleigh_min));
  Data rows{Data::type::list};
  std::size_t ran = 0;
  for (std::size_t i = 0; i < rs.size(); ++i) {
    const auto& r = rs[i];
    const auto& q = j["rungs"][i];
    Data row;
    row.set("name", r.rung.name);
    row.set("tier", r.rung.tier);
    row.set("knob", r.rung.knob);
    row.set("value", r.rung.value);
    std::string sets;
    for (const auto& s : r.rung.sets) {
      if (!sets.empty()) sets += ' ';
      sets.append("--set ").append(s);
    }
    if (!r.rung.same_run_as.empty()) sets = "(the run of " + r.rung.same_run_as + ")";
    row.set("sets", sets.empty() ? "–" : sets);
    row.set("reference", r.rung.reference.empty() ? "itself" : r.rung.reference);
    row.set("note", r.rung.note);
    row.set("class", r.rung.is_auto ? "auto" : (r.rung.reference.empty() ? "ref" : ""));
    std::string state = "not run yet";
    if (r.failed) state = "failed: " + r.failure;
    row.set("wall", r.ran && !r.failed ? fmt::format("{:.1f}", r.time_s) : state);
    row.set("fraction",
            q.contains("time_fraction_of_reference") && q["time_fraction_of_reference"].is_number()
                ? fmt::format("{:.2f}", q["time_fraction_of_reference"].get<double>())
                : "–");
    if (r.error) {
      ++ran;
      row.set("drift", pct(r.error->drift_err));
      row.set("settling", pct(r.error->settling_err));
      row.set("w1", pct(r.error->wasserstein_rel));
      row.set("landed", pct(r.error->landed_share_diff));
      row.set("design", r.error->design_share_diff ? pct(*r.error->design_share_diff) : "–");
      row.set("verdict", r.rung.noise ? "noise" : (r.error->within_target() ? "yes" : "no"));
      Data cells{Data::type::list};
      for (const auto& c : r.error->classes) {
        Data cell;
        cell.set("v", c.comparable ? fmt::format("{:.2f} / {:.2f}", 100.0 * c.drift_err,
                                                 100.0 * c.wasserstein_rel)
                                   : "–");
        cells.push_back(cell);
      }
      row.set("cells", cells);
    } else {
      for (const char* k : {"drift", "settling", "w1", "landed", "design", "verdict"})
        row.set(k, "–");
      row.set("cells", Data{Data::type::list});
    }
    row.set("pareto", q["pareto"].get<bool>() ? "●" : "");
    rows.push_back(row);
  }
  d.set("rungs", rows);
  Data heads{Data::type::list};
  for (const auto& r : rs) {
    if (!r.error) continue;
    for (const auto& c : r.error->classes) {
      Data h;
      h.set("d", fmt::format("{:.3f}", c.diameter));
      heads.push_back(h);
    }
    break;
  }
  d.set("class_heads", heads);

  // Auto's verdict and the cheapest setting within target per knob.
  std::string verdict = "auto has not been compared with the reference yet.";
  if (const Result* a = find_auto(rs); a && a->error) {
    const double rw = reference_time(rs, *a);
    verdict = fmt::format(
        "auto (the scene's settings) is {} target: largest class error {} % on mean drift, {} % "
        "on mean settling time, in {:.1f} s{}.",
        a->error->within_target() ? "within" : "NOT within", pct(a->error->drift_err),
        pct(a->error->settling_err), a->time_s,
        rw > 0.0 ? fmt::format(", {:.2f} of the reference's {:.1f} s", a->time_s / rw, rw) : "");
  }
  if (const Result* n = find_noise(rs); n && n->error) {
    verdict += fmt::format(
        " Another realisation of the same load (seed 2, same settings as auto) differs from the "
        "reference by {} % on mean drift and {} % on settling time: errors below that are noise "
        "of one throw, not of the settings.",
        pct(n->error->drift_err), pct(n->error->settling_err));
  }
  d.set("verdict", verdict);
  Data cheap{Data::type::list};
  for (const auto& c : j["cheapest_within_target"]) {
    Data row;
    row.set("knob", c["knob"].get<std::string>());
    row.set("rung", c["rung"].is_string() ? c["rung"].get<std::string>() : "none within target");
    cheap.push_back(row);
  }
  d.set("cheapest", cheap);
  d.set("progress", fmt::format("{} of {} rungs compared with their reference", ran, rs.size()));

  Data figures{Data::type::list};
  const std::pair<Metric, const char*> which[] = {{Metric::drift, "pareto_drift.png"},
                                                  {Metric::wasserstein, "pareto_wasserstein.png"}};
  for (const auto& [m, file] : which) {
    pareto_figure(rs, m, tm, figs / file);
    Data fig;
    fig.set("file", std::string("figures/") + file);
    fig.set("src", "data:image/png;base64," + render::base64(read_bytes(figs / file)));
    fig.set("title", m == Metric::drift ? "Wall time against class mean-drift error"
                                        : "Wall time against landing-distribution distance");
    fig.set("caption",
            m == Metric::drift
                ? "Each point is one rung: its time (see Method) against the largest "
                  "relative error over the size classes of the mean drift x of the landed "
                  "stones. Log-log; an error of zero is drawn at 0.01 %. Grey line: the Pareto "
                  "front (no rung is both faster and more accurate); red line: the target."
                : "The same rungs against the largest 1-D Wasserstein distance W1 (the L1 "
                  "distance of the quantile functions) between a class's drift-x distribution "
                  "and the reference's, divided by the reference class's mean drift.");
    figures.push_back(fig);
  }
  d.set("figures", figures);
  kainjow::mustache::mustache m{ladder_html_template()};
  if (!m.is_valid()) throw std::runtime_error("ladder template: " + m.error_message());
  const std::string html = m.render(d);
  if (!m.is_valid()) throw std::runtime_error("ladder rendering: " + m.error_message());
  write_text_atomic(out_dir / "ladder.html", html);
}

}  // namespace riprap::ladder

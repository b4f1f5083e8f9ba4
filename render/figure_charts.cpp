// Charts of a run (or of several runs of one scene): drift vs time, drift distribution, deposit
// thickness along the centreline, settling time vs current speed.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotBar.h>
#include <vtkPlotPoints.h>
#include <vtkTable.h>

#include "common/vec3.hpp"
#include "render/chart_style.hpp"
#include "render/figures.hpp"
#include "render/offscreen.hpp"
#include "render/plot_util.hpp"

namespace riprap::render {

namespace {

constexpr int kChartHeight = 560;

struct ChartCanvas {
  Canvas canvas;
  vtkNew<vtkChartXY> chart;
  ChartCanvas(int width, const std::string& title, const std::string& xt, const std::string& yt)
      : canvas(width, kChartHeight) {
    canvas.context_view()->GetScene()->AddItem(chart);
    style_chart(chart, title, xt, yt);
    chart->SetShowLegend(true);
    chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
    chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  }
};

// A range with a little room: [lo, hi] padded by 5 %, never empty.
std::pair<double, double> padded(double lo, double hi) {
  if (!(hi > lo)) {
    const double m = std::isfinite(lo) ? lo : 0.0;
    return {m - 1.0, m + 1.0};
  }
  const double pad = 0.05 * (hi - lo);
  return {lo - pad, hi + pad};
}

// Top of a y range with room above the data for a legend of `entries` rows in the chart's
// top corner (about 19 px a row in a plot about 450 px high), so the legend covers no data.
double with_legend_room(double lo, double hi, int entries) {
  const double frac = std::min(0.6, (19.0 * entries + 14.0) / 450.0);
  return hi + (hi - lo) * frac / (1.0 - frac);
}

}  // namespace

void drift_time(const RunData& r, const std::filesystem::path& png, const FigureOptions& o) {
  const History& h = r.history.value();
  ChartCanvas cc(o.width, "Horizontal drift while sinking: mean per size class", "time t [s]",
                 "drift x (from water entry) [m]");
  const int nc = static_cast<int>(r.classes.size());
  double ymin = 0.0, ymax = 0.0;
  for (int c = 0; c < nc; ++c) {
    std::vector<double> ts, ds;
    for (std::size_t f = 0; f < h.frames(); ++f) {
      double sum = 0.0;
      int n = 0;
      for (std::size_t i = 0; i < r.stones.size(); ++i) {
        const auto& s = r.stones[i];
        const auto st = h.status_at(f, i);
        if (s.cls != r.classes[static_cast<std::size_t>(c)].cls || (st != 1 && st != 2)) continue;
        if (!(h.time[f] >= s.entry_time)) continue;  // in the air or not released
        sum += h.at(f, i)[0] - s.entry[0];
        ++n;
      }
      if (n == 0) continue;
      ts.push_back(h.time[f]);
      ds.push_back(sum / n);
      ymin = std::min(ymin, ds.back());
      ymax = std::max(ymax, ds.back());
    }
    if (ts.size() >= 2) {
      add_line(cc.chart, ts, ds, class_colour(c, nc), 2.5f,
               class_label(r.classes[static_cast<std::size_t>(c)]));
    }
  }
  const auto [y0, y1] = padded(ymin, ymax);
  set_ranges(cc.chart, 0.0, std::max(h.time.back(), 1e-3), y0, with_legend_room(y0, y1, nc));
  cc.chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::LEFT);
  cc.canvas.write_png(png);
}

void drift_histogram(const RunData& r, const std::filesystem::path& png, const FigureOptions& o) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  std::size_t landed = 0;
  for (const auto& s : r.stones) {
    if (!s.landed()) continue;
    lo = std::min(lo, s.drift_x);
    hi = std::max(hi, s.drift_x);
    ++landed;
  }
  ChartCanvas cc(o.width, "Drift distribution per size class (landed stones)",
                 "drift x (water entry to landing) [m]", "stones per bin");
  if (landed == 0) {
    cc.canvas.write_png(png);
    return;
  }
  // Bins: about sqrt(n) of them (8..30), on a width rounded to 1, 2 or 5 x 10^k.
  const int want = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(landed))), 8, 30);
  const double raw = std::max((hi - lo) / want, 1e-3);
  const double p10 = std::pow(10.0, std::floor(std::log10(raw)));
  const double width = raw / p10 < 1.5   ? p10
                       : raw / p10 < 3.5 ? 2 * p10
                       : raw / p10 < 7.5 ? 5 * p10
                                         : 10 * p10;
  const double start = std::floor(lo / width) * width;
  const int nb = std::max(1, static_cast<int>(std::ceil((hi - start) / width + 1e-9)));
  vtkNew<vtkTable> t;
  vtkNew<vtkDoubleArray> centre;
  centre->SetName("drift");
  centre->SetNumberOfValues(nb);
  for (int b = 0; b < nb; ++b) centre->SetValue(b, start + (b + 0.5) * width);
  t->AddColumn(centre);
  const int nc = static_cast<int>(r.classes.size());
  double ymax = 1.0;
  for (int c = 0; c < nc; ++c) {
    vtkNew<vtkDoubleArray> count;
    count->SetName(fmt::format("c{}", c).c_str());
    count->SetNumberOfValues(nb);
    count->Fill(0.0);
    for (const auto& s : r.stones) {
      if (!s.landed() || s.cls != r.classes[static_cast<std::size_t>(c)].cls) continue;
      const int b = std::clamp(static_cast<int>((s.drift_x - start) / width), 0, nb - 1);
      count->SetValue(b, count->GetValue(b) + 1.0);
    }
    for (int b = 0; b < nb; ++b) ymax = std::max(ymax, count->GetValue(b));
    t->AddColumn(count);
  }
  for (int c = 0; c < nc; ++c) {
    auto* bar = vtkPlotBar::SafeDownCast(cc.chart->AddPlot(vtkChart::BAR));
    bar->SetInputData(t, 0, c + 1);
    const Rgb col = class_colour(c, nc);
    bar->SetColor(col[0], col[1], col[2]);
    bar->SetLabel(class_label(r.classes[static_cast<std::size_t>(c)]));
  }
  cc.chart->SetBarWidthFraction(0.9f);
  set_ranges(cc.chart, start - 0.5 * width, start + (nb + 0.5) * width, 0.0,
             with_legend_room(0.0, std::ceil(ymax * 1.05), nc));
  cc.canvas.write_png(png);
}

void deposit_profile(const RunData& r, const std::filesystem::path& png, const FigureOptions& o) {
  // Centreline: the current's line through the release point, y = y_release.
  const double yc = r.release_position[1];
  double d50 = 0.0;
  {
    std::vector<double> d;
    for (const auto& s : r.stones) d.push_back(s.diameter);
    if (!d.empty()) {
      std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
      d50 = d[d.size() / 2];
    }
  }
  const double dx = std::max(0.5, 2.0 * d50);  // bins of two median stones
  const int nb = std::max(1, static_cast<int>(std::ceil((r.x1 - r.x0) / dx)));
  std::vector<double> top(static_cast<std::size_t>(nb), 0.0),
      vol(static_cast<std::size_t>(nb), 0.0);
  for (const auto& s : r.stones) {
    if (!s.landed()) continue;
    const P3& p = s.final_position;
    if (std::abs(p[1] - yc) > o.strip_half_width) continue;
    const int b = static_cast<int>((p[0] - r.x0) / dx);
    if (b < 0 || b >= nb) continue;
    top[static_cast<std::size_t>(b)] =
        std::max(top[static_cast<std::size_t>(b)], p[2] + 0.5 * s.diameter);
    vol[static_cast<std::size_t>(b)] += sphere_volume(s.diameter);
  }
  std::vector<double> xs, t_top, t_vol;
  double ymax = 0.1;
  for (int b = 0; b < nb; ++b) {
    const auto k = static_cast<std::size_t>(b);
    xs.push_back(r.x0 + (b + 0.5) * dx);
    t_top.push_back(top[k]);
    t_vol.push_back(vol[k] / (dx * 2.0 * o.strip_half_width * (1.0 - r.design_porosity)));
    ymax = std::max({ymax, t_top.back(), t_vol.back()});
  }
  ChartCanvas cc(o.width,
                 fmt::format("Deposit along the centreline (strip |y {} {:.1f} m| ≤ {:.1f} m)",
                             yc < 0.0 ? "+" : "−", std::abs(yc), o.strip_half_width),
                 "x (downstream) [m]", "thickness [m]");
  add_line(cc.chart, xs, t_top, {0.15, 0.15, 0.15}, 2.5f, "top of deposit (highest stone)");
  add_line(cc.chart, xs, t_vol, {0.85, 0.4, 0.05}, 2.5f,
           fmt::format("layer thickness from stone volume, porosity {:.2f}", r.design_porosity));
  if (r.design_thickness > 0.0) {
    add_line(cc.chart, {r.x0, r.x1}, {r.design_thickness, r.design_thickness}, {0.8, 0.1, 0.1},
             2.0f, fmt::format("design thickness {:.2f} m", r.design_thickness))
        ->GetPen()
        ->SetLineType(vtkPen::DASH_LINE);
    ymax = std::max(ymax, r.design_thickness);
  }
  set_ranges(cc.chart, r.x0, r.x1, 0.0,
             with_legend_room(0.0, ymax * 1.05, r.design_thickness > 0.0 ? 3 : 2));
  cc.canvas.write_png(png);
}

void settling_vs_current(const std::vector<RunData>& runs, const std::filesystem::path& png,
                         const FigureOptions& o) {
  ChartCanvas cc(o.width, "Settling time vs current speed, mean per size class",
                 "depth-mean current speed [m/s]", "settling time (entry to landing) [s]");
  // Classes are matched across runs by their index in the gradation (same scene, other speed).
  std::map<int, std::vector<std::pair<double, double>>> series;
  std::map<int, ClassRecord> label;
  double umax = 0.0, tmin = std::numeric_limits<double>::infinity(), tmax = 0.0;
  for (const auto& r : runs) {
    for (const auto& c : r.classes) {
      double sum = 0.0;
      int n = 0;
      for (const auto& s : r.stones) {
        if (s.cls == c.cls && s.landed()) {
          sum += s.settling_time;
          ++n;
        }
      }
      if (n == 0) continue;
      series[c.cls].push_back({r.mean_speed, sum / n});
      label.emplace(c.cls, c);
      umax = std::max(umax, r.mean_speed);
      tmin = std::min(tmin, sum / n);
      tmax = std::max(tmax, sum / n);
    }
  }
  const int nc = static_cast<int>(series.size());
  int k = 0;
  for (auto& [cls, pts] : series) {
    std::sort(pts.begin(), pts.end());
    std::vector<double> u, t;
    for (const auto& [a, b] : pts) {
      u.push_back(a);
      t.push_back(b);
    }
    const Rgb col = class_colour(k++, nc);
    add_line(cc.chart, u, t, col, 2.0f, class_label(label[cls]));
    add_points(cc.chart, u, t, col, 9.0f, "")->SetLegendVisibility(false);
  }
  const auto [y0, y1] = padded(std::isfinite(tmin) ? tmin : 0.0, tmax);
  set_ranges(cc.chart, 0.0, std::max(umax * 1.1, 0.1), std::max(0.0, y0),
             with_legend_room(std::max(0.0, y0), y1, nc));
  cc.canvas.write_png(png);
}

}  // namespace riprap::render

// True-scale views of a run: the side view (x-z) at a frame and the landing map (plan x-y).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlotLine.h>
#include <vtkPlotPoints.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkVector.h>

#include "render/chart_style.hpp"
#include "render/figures.hpp"
#include "render/flow_field.hpp"
#include "render/offscreen.hpp"
#include "render/plot_util.hpp"

namespace riprap::render {

namespace {

constexpr std::array<int, 4> kViewMargins = {80, 64, 250, 56};  // left, bottom, right, top

double pixels_per_metre(int width, double lx) {
  return (width - kViewMargins[0] - kViewMargins[2]) / lx;
}

// Canvas height that fits a true-scale plot of the given extent into `width`.
int true_scale_height(int width, double lx, double ly) {
  const double scale = (width - kViewMargins[0] - kViewMargins[2]) / lx;
  return static_cast<int>(std::ceil(scale * ly)) + kViewMargins[1] + kViewMargins[3];
}

// Plots flatter than this get a vertical exaggeration (side view) or a wider y range (map),
// so the legend and the colour bar fit beside them and the stones can be told apart.
constexpr double kMinPlotHeight = 360.0;

// A plan view at true scale over [x0, x1] x [y0, y1]; a narrow strip grows across (about its
// middle) until the plot is kMinPlotHeight tall, so the legend fits beside it.
struct PlanExtent {
  double x0, x1, y0, y1;
  int width, height;
  double scale;  // pixels per metre
};

PlanExtent plan_extent(double x0, double x1, double y0, double y1, int width) {
  const double min_ly = kMinPlotHeight / pixels_per_metre(width, x1 - x0);
  if (y1 - y0 < min_ly) {
    const double grow = 0.5 * (min_ly - (y1 - y0));
    y0 -= grow;
    y1 += grow;
  }
  return {x0,
          x1,
          y0,
          y1,
          width,
          true_scale_height(width, x1 - x0, y1 - y0),
          pixels_per_metre(width, x1 - x0)};
}

// Vertical exaggeration of a side view: 1 when the true-scale plot is tall enough, else the
// smallest of 2, 3, 4, 5, 10, 20, 50 that makes it so.
double vertical_exaggeration(int width, double lx, double lz) {
  const double h = pixels_per_metre(width, lx) * lz;
  if (h >= kMinPlotHeight) return 1.0;
  for (double f : {2.0, 3.0, 4.0, 5.0, 10.0, 20.0, 50.0}) {
    if (h * f >= kMinPlotHeight) return f;
  }
  return 50.0;
}

// Linear interpolation in a sampled profile (z ascending), clamped at the ends.
double interpolate(const std::vector<double>& z, const std::vector<double>& u, double at) {
  if (at <= z.front()) return u.front();
  if (at >= z.back()) return u.back();
  const auto k = static_cast<std::size_t>(std::upper_bound(z.begin(), z.end(), at) - z.begin());
  const double f = (at - z[k - 1]) / (z[k] - z[k - 1]);
  return u[k - 1] + f * (u[k] - u[k - 1]);
}

float marker_pixels(double diameter, double scale) {
  return static_cast<float>(std::max(3.0, diameter * scale));
}

void place_legend(vtkChartXY* chart, int width, int height) {
  chart->SetShowLegend(true);
  vtkChartLegend* legend = chart->GetLegend();
  legend->SetInline(false);
  // Right of the plot, level with its top: CUSTOM keeps the chart's layout from moving it
  // back over the data; the anchor is the box's lower-left corner.
  legend->SetHorizontalAlignment(vtkChartLegend::CUSTOM);
  legend->SetVerticalAlignment(vtkChartLegend::CUSTOM);
  int entries = 0;
  for (vtkIdType i = 0; i < chart->GetNumberOfPlots(); ++i) {
    entries += chart->GetPlot(i)->GetLegendVisibility() && !chart->GetPlot(i)->GetLabel().empty();
  }
  legend->SetPoint(static_cast<float>(width - kViewMargins[2] + 10),
                   static_cast<float>(height - kViewMargins[3] - 8 - 19 * entries));
}

}  // namespace

const FlowSlice* grid_side_slice(const RunData& r, std::size_t frame) {
  if (!r.flow || frame >= r.flow->side.size() || r.flow->side[frame].speed.empty()) return nullptr;
  return &r.flow->side[frame];
}

void side_view(const RunData& r, std::size_t frame, const std::filesystem::path& png,
               const FigureOptions& o) {
  const History& h = r.history.value();
  const double t = h.time.at(frame);
  double ztop = std::max(r.depth, 1.0);
  for (const auto& s : r.stones) ztop = std::max(ztop, s.release[2] + s.diameter);
  ztop = std::ceil(ztop * 1.04 + 0.5);
  const double lx = r.x1 - r.x0;
  const double ve = vertical_exaggeration(o.width, lx, ztop);
  const int width = o.width, height = true_scale_height(width, lx, ve * ztop);
  const double scale = pixels_per_metre(width, lx);
  Canvas canvas(width, height);
  vtkNew<vtkChartXY> chart;
  canvas.context_view()->GetScene()->AddItem(chart);
  const bool on_grid = o.flow_background && grid_side_slice(r, frame) != nullptr;
  style_chart(chart,
              fmt::format("Side view at t = {:.2f} s: stones by diameter over the {}{}", t,
                          on_grid ? "grid flow" : "current",
                          ve > 1.0 ? fmt::format(" (vertical scale ×{:g})", ve) : ""),
              "x (downstream) [m]", "z (above bed) [m]");
  set_true_scale(chart, width, height, r.x0, r.x1, 0.0, ve * ztop, kViewMargins);
  chart->GetAxis(vtkAxis::LEFT)->SetRange(0.0, ztop);  // exaggerated: same rectangle, z range

  // Colour bar below the legend (class entries + surface + not released), above the margin.
  const float legend_h = 19.0f * static_cast<float>(r.classes.size() + 2) + 24.0f;
  const float bar_top = static_cast<float>(height - kViewMargins[3]) - legend_h - 30.0f;
  const float bar_bottom = static_cast<float>(kViewMargins[1]);
  const float bar_x = static_cast<float>(width - kViewMargins[2] + 22);
  const float bar_h = std::clamp(bar_top - bar_bottom, 60.0f, 220.0f);
  const FlowSlice* grid = grid_side_slice(r, frame);
  if (o.flow_background && grid != nullptr) {
    // The grid flow of a two-way run: |u| on the vertical plane through the stones (the
    // study's figure 3), one colour scale for every frame of the run.
    add_speed_field(chart, *grid, max_speed(r.flow->side),
                    fmt::format("flow speed |u| at y = {:.2f} m, m/s", grid->position), bar_x,
                    bar_bottom, 18.0f, bar_h);
  } else if (o.flow_background && r.depth > 0.0 && r.profile_z.size() >= 2) {
    // |u|(z) of the prescribed current (uniform in x) as an image of 2 x nz cells covering the
    // water exactly; cell values interpolated from the profile samples at the cell centres.
    FlowSlice prof;
    prof.na = 2;
    prof.nb = 90;
    prof.a0 = r.x0;
    prof.da = 0.5 * lx;
    prof.db = r.depth / prof.nb;
    for (int k = 0; k < prof.nb; ++k) {
      const double u = std::abs(interpolate(r.profile_z, r.profile_u, (k + 0.5) * prof.db));
      prof.speed.insert(prof.speed.end(), {u, u});
    }
    add_speed_field(chart, prof, max_speed({prof}), "current speed |u|, m/s", bar_x, bar_bottom,
                    18.0f, bar_h);
  }
  if (r.depth > 0.0) {
    add_line(chart, {r.x0, r.x1}, {r.depth, r.depth}, {0.13, 0.4, 0.75}, 2.0f, "water surface");
  }
  // Stones released by frame time, one plot per class (legend entry and true-scale size).
  for (std::size_t c = 0; c < r.classes.size(); ++c) {
    std::vector<double> xs, zs;
    for (std::size_t i = 0; i < r.stones.size(); ++i) {
      if (r.stones[i].cls != r.classes[c].cls || h.status_at(frame, i) == 0) continue;
      const P3 p = h.at(frame, i);
      xs.push_back(p[0]);
      zs.push_back(p[2]);
    }
    add_points(chart, xs, zs, class_colour(static_cast<int>(c), static_cast<int>(r.classes.size())),
               marker_pixels(r.classes[c].diameter, scale), class_label(r.classes[c]));
  }
  std::vector<double> rx, rz;
  for (const auto& s : r.stones) {
    if (s.release_time <= t) continue;  // still waiting: show where it will be released
    rx.push_back(s.release[0]);
    rz.push_back(s.release[2]);
  }
  if (!rx.empty()) add_points(chart, rx, rz, {0.5, 0.5, 0.5}, 4.0f, "not yet released");
  place_legend(chart, width, height);
  canvas.write_png(png);
}

void landing_map(const RunData& r, const std::filesystem::path& png, const FigureOptions& o) {
  double x0 = r.x0, x1 = r.x1, y0 = r.y0, y1 = r.y1;
  for (const auto& v : r.design_area) {
    x0 = std::min(x0, v[0]);
    x1 = std::max(x1, v[0]);
    y0 = std::min(y0, v[1]);
    y1 = std::max(y1, v[1]);
  }
  const PlanExtent ext = plan_extent(x0, x1, y0, y1, o.width);
  y0 = ext.y0;
  y1 = ext.y1;
  const int width = ext.width, height = ext.height;
  const double scale = ext.scale;
  Canvas canvas(width, height);
  vtkNew<vtkChartXY> chart;
  canvas.context_view()->GetScene()->AddItem(chart);
  long landed = 0;
  for (const auto& s : r.stones) landed += s.landed() ? 1 : 0;
  style_chart(
      chart,
      o.final_positions
          ? fmt::format("Deposit (plan): where the {} landed stones came to rest", landed)
          : fmt::format("Landing map (plan): {} of {} stones landed", landed, r.stones.size()),
      "x (downstream) [m]", "y (across) [m]");
  set_true_scale(chart, width, height, x0, x1, y0, y1, kViewMargins);

  if (o.design_area && r.design_area.size() >= 3) {
    std::vector<double> px, py;
    for (const auto& v : r.design_area) {
      px.push_back(v[0]);
      py.push_back(v[1]);
    }
    px.push_back(r.design_area.front()[0]);
    py.push_back(r.design_area.front()[1]);
    add_line(chart, px, py, {0.8, 0.1, 0.1}, 2.5f, "design area")
        ->GetPen()
        ->SetLineType(vtkPen::DASH_LINE);
  }
  const int nc = static_cast<int>(r.classes.size());
  std::vector<Ellipse> ellipses(static_cast<std::size_t>(nc));
  for (int c = 0; c < nc; ++c) {
    const auto k = static_cast<std::size_t>(c);
    std::vector<double> xs, ys;
    for (const auto& s : r.stones) {
      if (s.cls != r.classes[k].cls || !s.landed()) continue;
      const P3& p = o.final_positions ? s.final_position : s.landing;
      xs.push_back(p[0]);
      ys.push_back(p[1]);
    }
    add_points(chart, xs, ys, class_colour(c, nc), marker_pixels(r.classes[k].diameter, scale),
               class_label(r.classes[k]));
    if (xs.size() >= 3) ellipses[k] = spread_ellipse(xs, ys);
  }
  // Centroids and ellipses over all the stones, so no class hides another's.
  for (int c = 0; o.spread_ellipses && c < nc; ++c) {
    const Ellipse& e = ellipses[static_cast<std::size_t>(c)];
    if (e.x.empty()) continue;
    const Rgb col = class_colour(c, nc);
    add_line(chart, e.x, e.y, {1.0, 1.0, 1.0}, 4.5f, "");  // white halo under the outline
    add_line(chart, e.x, e.y, col, 2.0f, "");
    add_points(chart, {e.cx}, {e.cy}, col, 18.0f, "", vtkPlotPoints::PLUS);
  }
  // The vessel track: where the release was early and late in the release, when it moved
  // (side dump, sailing barge); a bag or a grab releases all at once and has no track.
  std::vector<const StoneRecord*> order;
  for (const auto& s : r.stones) order.push_back(&s);
  std::stable_sort(order.begin(), order.end(), [](const StoneRecord* a, const StoneRecord* b) {
    return a->release_time < b->release_time;
  });
  if (order.size() >= 2 && order.back()->release_time > order.front()->release_time) {
    const std::size_t tenth = std::max<std::size_t>(1, order.size() / 10);
    auto centroid = [&](std::size_t from) {
      double cx = 0.0, cy = 0.0;
      for (std::size_t i = from; i < from + tenth; ++i) {
        cx += order[i]->release[0] / static_cast<double>(tenth);
        cy += order[i]->release[1] / static_cast<double>(tenth);
      }
      return std::array<double, 2>{cx, cy};
    };
    const auto a = centroid(0), b = centroid(order.size() - tenth);
    if (std::hypot(b[0] - a[0], b[1] - a[1]) > 0.5) {
      add_line(chart, {a[0], b[0]}, {a[1], b[1]}, {0.1, 0.1, 0.1}, 2.0f, "vessel track (release)");
    }
  }
  add_points(chart, {r.release_position[0]}, {r.release_position[1]}, {0.0, 0.0, 0.0}, 14.0f,
             "release point", vtkPlotPoints::CROSS);
  place_legend(chart, width, height);
  canvas.write_png(png);
}

}  // namespace riprap::render

namespace riprap::render {

void flow_plan(const RunData& r, std::size_t frame, const std::filesystem::path& png,
               const FigureOptions& o) {
  const History& h = r.history.value();
  const FlowHistory& fh = r.flow.value();
  const FlowSlice& s = fh.plan.at(frame);
  const double t = h.time.at(frame);
  double x0 = std::min(r.x0, s.a0), x1 = std::max(r.x1, s.a0 + s.na * s.da);
  double y0 = std::min(r.y0, s.b0), y1 = std::max(r.y1, s.b0 + s.nb * s.db);
  const PlanExtent ext = plan_extent(x0, x1, y0, y1, o.width);
  y0 = ext.y0;
  y1 = ext.y1;
  const int width = ext.width, height = ext.height;
  const double scale = ext.scale;
  Canvas canvas(width, height);
  vtkNew<vtkChartXY> chart;
  canvas.context_view()->GetScene()->AddItem(chart);
  style_chart(chart,
              fmt::format("Flow near the bed (z = {:.2f} m) at t = {:.2f} s, stones in plan",
                          s.position, t),
              "x (downstream) [m]", "y (across) [m]");
  set_true_scale(chart, width, height, x0, x1, y0, y1, kViewMargins);
  const float legend_h = 19.0f * static_cast<float>(r.classes.size()) + 24.0f;
  const float top = static_cast<float>(height - kViewMargins[3]) - legend_h - 30.0f;
  const float bottom = static_cast<float>(kViewMargins[1]);
  add_speed_field(chart, s, max_speed(fh.plan),
                  fmt::format("flow speed |u| at z = {:.2f} m, m/s", s.position),
                  static_cast<float>(width - kViewMargins[2] + 22), bottom, 18.0f,
                  std::clamp(top - bottom, 60.0f, 220.0f));
  // Stones in the water or on the bed at that time, by class, true size.
  for (std::size_t c = 0; c < r.classes.size(); ++c) {
    std::vector<double> xs, ys;
    for (std::size_t i = 0; i < r.stones.size(); ++i) {
      const std::uint8_t st = h.status_at(frame, i);
      if (r.stones[i].cls != r.classes[c].cls || (st != 1 && st != 2)) continue;
      const P3 p = h.at(frame, i);
      xs.push_back(p[0]);
      ys.push_back(p[1]);
    }
    add_points(chart, xs, ys, class_colour(static_cast<int>(c), static_cast<int>(r.classes.size())),
               marker_pixels(r.classes[c].diameter, scale), class_label(r.classes[c]));
  }
  place_legend(chart, width, height);
  canvas.write_png(png);
}

}  // namespace riprap::render

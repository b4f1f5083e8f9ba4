// Placement figures: the layer-thickness map against the design area and the histogram of the
// thickness inside it (analysis/placement.hpp computes both from the resting stones).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkColorLegend.h>
#include <vtkColorTransferFunction.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlotBar.h>
#include <vtkPlotHistogram2D.h>
#include <vtkPlotPoints.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkVector.h>

#include "render/chart_style.hpp"
#include "render/figures.hpp"
#include "render/offscreen.hpp"
#include "render/plot_util.hpp"

namespace riprap::render {

namespace {

constexpr std::array<int, 4> kMapMargins = {80, 64, 200, 56};  // left, bottom, right, top
constexpr double kMinMapHeight = 360.0;

// Thickness colours: white (bare) through light to dark brown (rock), with the design
// thickness at 60 % of the bar so thin and thick read at a glance.
Rgb rock_colour(double s) {
  s = std::clamp(s, 0.0, 1.0);
  const Rgb a{1.0, 1.0, 1.0}, b{0.86, 0.72, 0.45}, c{0.35, 0.2, 0.08};
  const double f = s < 0.6 ? s / 0.6 : (s - 0.6) / 0.4;
  const Rgb& lo = s < 0.6 ? a : b;
  const Rgb& hi = s < 0.6 ? b : c;
  return {lo[0] + f * (hi[0] - lo[0]), lo[1] + f * (hi[1] - lo[1]), lo[2] + f * (hi[2] - lo[2])};
}

void add_polygon(vtkChartXY* chart, const analysis::Polygon& poly) {
  std::vector<double> px, py;
  for (const auto& v : poly) px.push_back(v[0]), py.push_back(v[1]);
  px.push_back(poly.front()[0]);
  py.push_back(poly.front()[1]);
  add_line(chart, px, py, {0.8, 0.1, 0.1}, 2.5f, "design area")
      ->GetPen()
      ->SetLineType(vtkPen::DASH_LINE);
}

}  // namespace

analysis::PlacementSpec placement_spec_of(const RunData& r) {
  analysis::PlacementSpec spec;
  spec.area = r.design_area;
  spec.thickness = r.design_thickness;
  spec.porosity = r.design_porosity;
  spec.cell_size = r.design_map_cell_size;
  spec.current_direction_deg = r.direction_deg;
  return spec;
}

analysis::Placement placement_of(const RunData& r) {
  const analysis::PlacementSpec spec = placement_spec_of(r);
  std::vector<analysis::DepositStone> st;
  st.reserve(r.stones.size());
  for (const StoneRecord& s : r.stones) {
    st.push_back({s.final_position[0], s.final_position[1], s.diameter, s.mass, s.cls, s.landed()});
  }
  return analysis::evaluate_placement(spec, st);
}

void thickness_map(const RunData& r, const analysis::Placement& p, const std::filesystem::path& png,
                   const FigureOptions& o, const std::string& title,
                   const std::vector<MapMark>& marks) {
  const analysis::ThicknessMap& m = p.map;
  const double x0 = m.x0, x1 = m.x0 + m.nx * m.h;
  double y0 = m.y0, y1 = m.y0 + m.ny * m.h;
  const int width = o.width;
  const double scale = (width - kMapMargins[0] - kMapMargins[2]) / (x1 - x0);
  if (scale * (y1 - y0) < kMinMapHeight) {  // a narrow strip: show more across, true scale
    const double grow = 0.5 * (kMinMapHeight / scale - (y1 - y0));
    y0 -= grow;
    y1 += grow;
  }
  const int height =
      static_cast<int>(std::ceil(scale * (y1 - y0))) + kMapMargins[1] + kMapMargins[3];
  Canvas canvas(width, height);
  vtkNew<vtkChartXY> chart;
  canvas.context_view()->GetScene()->AddItem(chart);
  style_chart(chart,
              !title.empty() ? title
              : p.coverage
                  ? fmt::format("Layer thickness: {:.0f} % of the design area at or above "
                                "{:.2f} m",
                                100.0 * *p.coverage, r.design_thickness)
                  : std::string("Layer thickness over the bed (no design thickness given)"),
              "x (downstream) [m]", "y (across) [m]");
  set_true_scale(chart, width, height, x0, x1, y0, y1, kMapMargins);
  vtkNew<vtkImageData> img;
  img->SetDimensions(m.nx, m.ny, 1);
  img->SetOrigin(m.x0, m.y0, 0.0);
  img->SetSpacing(m.h, m.h, 1.0);
  img->AllocateScalars(VTK_DOUBLE, 1);
  double tmax = 0.0;
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const double t = m.thickness[m.index(i, j)];
      tmax = std::max(tmax, t);
      img->SetScalarComponentFromDouble(i, j, 0, 0, t);
    }
  // The bar's top: the design thickness at 60 % of it, or the thickest cell without one.
  const double top = r.design_thickness > 0.0 ? r.design_thickness / 0.6 : std::max(tmax, 1e-3);
  vtkNew<vtkColorTransferFunction> ctf;
  for (int k = 0; k <= 10; ++k) {
    const Rgb c = rock_colour(k / 10.0);
    ctf->AddRGBPoint(top * k / 10.0, c[0], c[1], c[2]);
  }
  ctf->ClampingOn();
  vtkNew<vtkPlotHistogram2D> field;
  field->SetInputData(img);
  field->SetTransferFunction(ctf);
  chart->AddPlot(field);
  add_polygon(chart, r.design_area);
  for (const MapMark& mk : marks)
    add_points(chart, {mk.x}, {mk.y}, {0.1, 0.3, 0.8}, 14.0f, mk.label,
               mk.marker > 0 ? mk.marker : vtkPlotPoints::CROSS);
  chart->SetShowLegend(true);
  vtkChartLegend* legend = chart->GetLegend();
  legend->SetInline(false);
  legend->SetHorizontalAlignment(vtkChartLegend::CUSTOM);
  legend->SetVerticalAlignment(vtkChartLegend::CUSTOM);
  legend->SetPoint(static_cast<float>(width - kMapMargins[2] + 10),
                   static_cast<float>(height - kMapMargins[3] - 8 - 19));
  vtkNew<vtkColorLegend> bar;
  bar->SetTransferFunction(ctf);
  bar->SetTitle(r.design_thickness > 0.0
                    ? fmt::format("thickness, m (design {:.2f})", r.design_thickness).c_str()
                    : "thickness, m");
  style_text(bar->GetLabelProperties(), 12);
  bar->SetOrientation(vtkColorLegend::VERTICAL);
  bar->SetDrawBorder(true);
  const float bar_top = static_cast<float>(height - kMapMargins[3]) - 70.0f;
  const float bottom = static_cast<float>(kMapMargins[1]);
  bar->SetPosition(vtkRectf(static_cast<float>(width - kMapMargins[2] + 22), bottom, 18.0f,
                            std::clamp(bar_top - bottom, 60.0f, 260.0f)));
  chart->AddItem(bar);
  bar->Update();  // builds the colour strip; painting without it dereferences a null image
  canvas.write_png(png);
}

void thickness_histogram(const RunData& r, const analysis::Placement& p,
                         const std::filesystem::path& png, const FigureOptions& o) {
  Canvas canvas(o.width, 560);
  vtkNew<vtkChartXY> chart;
  canvas.context_view()->GetScene()->AddItem(chart);
  style_chart(chart,
              fmt::format("Thickness inside the design area: mean {:.2f} m, CV {:.2f}",
                          p.mean_thickness_inside, p.thickness_cv),
              "layer thickness [m]", "share of the design area [%]");
  const analysis::ThicknessMap& m = p.map;
  double tmax = std::max(r.design_thickness, 1e-3);
  for (std::size_t c = 0; c < m.thickness.size(); ++c)
    if (m.in_area[c]) tmax = std::max(tmax, m.thickness[c]);
  constexpr int nb = 24;
  const double w = tmax * 1.0001 / nb;
  vtkNew<vtkTable> t;
  vtkNew<vtkDoubleArray> centre, share;
  centre->SetName("thickness");
  share->SetName("share");
  centre->SetNumberOfValues(nb);
  share->SetNumberOfValues(nb);
  share->Fill(0.0);
  const double per_cell = p.cells_inside ? 100.0 / double(p.cells_inside) : 0.0;
  for (int b = 0; b < nb; ++b) centre->SetValue(b, (b + 0.5) * w);
  for (std::size_t c = 0; c < m.thickness.size(); ++c) {
    if (!m.in_area[c]) continue;
    const int b = std::clamp(static_cast<int>(m.thickness[c] / w), 0, nb - 1);
    share->SetValue(b, share->GetValue(b) + per_cell);
  }
  double ymax = 1.0;
  for (int b = 0; b < nb; ++b) ymax = std::max(ymax, share->GetValue(b));
  t->AddColumn(centre);
  t->AddColumn(share);
  auto* bars = vtkPlotBar::SafeDownCast(chart->AddPlot(vtkChart::BAR));
  bars->SetInputData(t, 0, 1);
  const Rgb col = rock_colour(0.7);
  bars->SetColor(col[0], col[1], col[2]);
  bars->SetLabel("cells inside the area");
  chart->SetBarWidthFraction(0.9f);
  if (r.design_thickness > 0.0) {
    add_line(chart, {r.design_thickness, r.design_thickness}, {0.0, ymax * 1.1}, {0.8, 0.1, 0.1},
             2.0f, fmt::format("design thickness {:.2f} m", r.design_thickness));
  }
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  set_ranges(chart, 0.0, nb * w, 0.0, ymax * 1.25);
  canvas.write_png(png);
}

}  // namespace riprap::render

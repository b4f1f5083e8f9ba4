#include "render/flow_field.hpp"

#include <algorithm>

#include <vtkChartXY.h>
#include <vtkColorLegend.h>
#include <vtkColorTransferFunction.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPlotHistogram2D.h>
#include <vtkTextProperty.h>
#include <vtkVector.h>

#include "render/chart_style.hpp"

namespace riprap::render {

double max_speed(const std::vector<FlowSlice>& slices) {
  double umax = 1e-3;
  for (const FlowSlice& s : slices)
    for (double u : s.speed) umax = std::max(umax, u);
  return umax;
}

void add_speed_field(vtkChartXY* chart, const FlowSlice& s, double umax,
                     const std::string& bar_title, float x, float y, float w, float h) {
  vtkNew<vtkImageData> img;
  img->SetDimensions(s.na, s.nb, 1);
  img->SetOrigin(s.a0, s.b0, 0.0);  // the plot draws cell (i, k) over origin + [i, i+1] spacing
  img->SetSpacing(s.da, s.db, 1.0);
  img->AllocateScalars(VTK_DOUBLE, 1);
  for (int b = 0; b < s.nb; ++b)
    for (int a = 0; a < s.na; ++a)
      img->SetScalarComponentFromDouble(a, b, 0, 0, s.speed[std::size_t(a + s.na * b)]);
  vtkNew<vtkColorTransferFunction> ctf;
  for (int k = 0; k <= 8; ++k) {
    const Rgb c = flow_colour(k / 8.0);
    ctf->AddRGBPoint(umax * k / 8.0, c[0], c[1], c[2]);
  }
  vtkNew<vtkPlotHistogram2D> field;
  field->SetInputData(img);
  field->SetTransferFunction(ctf);
  chart->AddPlot(field);
  vtkNew<vtkColorLegend> bar;
  bar->SetTransferFunction(ctf);
  bar->SetTitle(bar_title.c_str());
  style_text(bar->GetLabelProperties(), 12);
  bar->SetOrientation(vtkColorLegend::VERTICAL);
  bar->SetDrawBorder(true);
  bar->SetPosition(vtkRectf(x, y, w, h));
  chart->AddItem(bar);
  bar->Update();  // builds the colour strip; painting without it dereferences a null image
}

}  // namespace riprap::render

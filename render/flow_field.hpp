#pragma once
// A field of flow speed drawn behind the stones of a true-scale view: cells of a FlowSlice as a
// colour image in chart coordinates (metres), with a vertical colour bar carrying its units.
#include <string>

#include "render/run_data.hpp"

class vtkChartXY;

namespace riprap::render {

/// Largest speed of the slices (at least 1 mm/s, so an empty or still field still has a scale).
double max_speed(const std::vector<FlowSlice>& slices);

/// Draws s under everything added to the chart after it, coloured from 0 to umax (flow_colour),
/// and a colour bar titled bar_title at the rectangle (x, y, w, h) in pixels.
void add_speed_field(vtkChartXY* chart, const FlowSlice& s, double umax,
                     const std::string& bar_title, float x, float y, float w, float h);

}  // namespace riprap::render

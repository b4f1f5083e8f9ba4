#pragma once
// The report's figures (PNG), each with title, axes with units and a legend or colour bar,
// drawn off-screen (offscreen.hpp) from a run read back from its folder (run_data.hpp):
//   side_view       x-z at time t: stones by diameter over the flow speed (study fig. 3): the
//                   grid's |u| on the vertical plane through the stones (two-way runs), else
//                   the prescribed current profile
//   flow_plan       two-way runs: plan x-y of the grid's |u| through the lowest cell layer, with
//                   the stones in the water and on the bed at that time
//   landing_map     plan x-y: landed stones by class, release point and vessel track, design
//                   area, per-class centroid and 1-sigma spread ellipse (study fig. 4); with
//                   final_positions: where they came to rest (they roll on after landing)
//   drift_time      mean horizontal drift vs time per class (study fig. 1)
//   drift_histogram drift distribution per class
//   deposit_profile deposit thickness along the centreline (layer porosity: design.porosity)
//   settling_vs_current  mean settling time per class vs current speed over runs (fig. 2)
//   thickness_map   plan x-y: layer thickness from the resting stones, design area, colour bar
//   thickness_histogram  share of the design area per thickness bin, design thickness
//   campaign_figures     a campaign's thickness map after each throw and the next throw
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/placement.hpp"
#include "render/run_data.hpp"

namespace riprap::render {

struct FigureOptions {
  int width = 1200;               ///< pixels; heights follow the content (true-scale views)
  bool flow_background = true;    ///< side views: draw |u| behind the stones
  bool design_area = true;        ///< landing map: draw the design polygon when the scene has one
  bool spread_ellipses = true;    ///< landing map: per-class centroid and 1-sigma ellipse
  bool final_positions = false;   ///< map: where landed stones came to rest, not first contact
  double strip_half_width = 1.0;  ///< deposit profile: |y - y_release| <= this [m]
};

struct Figure {
  std::string key;   ///< e.g. "side_view_2"
  std::string file;  ///< file name in the figure folder
  std::string title;
  std::string caption;  ///< what it shows and how it was computed
};

void side_view(const RunData& r, std::size_t frame, const std::filesystem::path& png,
               const FigureOptions& o = {});
void flow_plan(const RunData& r, std::size_t frame, const std::filesystem::path& png,
               const FigureOptions& o = {});
void landing_map(const RunData& r, const std::filesystem::path& png, const FigureOptions& o = {});
/// The grid slice the side view at `frame` draws (null: no grid flow, the profile is drawn).
const FlowSlice* grid_side_slice(const RunData& r, std::size_t frame);
void drift_time(const RunData& r, const std::filesystem::path& png, const FigureOptions& o = {});
void drift_histogram(const RunData& r, const std::filesystem::path& png,
                     const FigureOptions& o = {});
void deposit_profile(const RunData& r, const std::filesystem::path& png,
                     const FigureOptions& o = {});
void settling_vs_current(const std::vector<RunData>& runs, const std::filesystem::path& png,
                         const FigureOptions& o = {});

/// The run's design as analysis takes it (area, thickness, porosity, map cell, current direction).
analysis::PlacementSpec placement_spec_of(const RunData& r);
/// Placement quality of the run's resting stones against its design (analysis/placement.hpp),
/// from the summary (the same numbers as summary.json run.placement). Needs a design area.
analysis::Placement placement_of(const RunData& r);
/// A point drawn on the thickness map (a campaign's suggested release and its target).
struct MapMark {
  double x = 0.0, y = 0.0;  ///< [m]
  std::string label;
  int marker = 0;  ///< vtkPlotPoints marker style (0: cross)
};
/// title: empty for the default (coverage at the design thickness).
void thickness_map(const RunData& r, const analysis::Placement& p, const std::filesystem::path& png,
                   const FigureOptions& o = {}, const std::string& title = {},
                   const std::vector<MapMark>& marks = {});
void thickness_histogram(const RunData& r, const analysis::Placement& p,
                         const std::filesystem::path& png, const FigureOptions& o = {});

/// Campaign runs (summary.json run.campaign): the thickness map after each throw, from the frame
/// history at the throw's snapshot time (campaign_throw_NN.png), and the final map with the
/// suggested next throw (campaign_next_throw.png). Appends what it drew to `out`.
void campaign_figures(const RunData& r, const std::filesystem::path& folder, const FigureOptions& o,
                      std::vector<Figure>& out);

/// Frames shown as side views: a third and two thirds of the way to the last landing, and the
/// last frame (fewer when the history is short). Empty without a history.
std::vector<std::size_t> side_view_frames(const RunData& r);

/// Renders every figure that the run's data supports into `folder` and says what each shows.
std::vector<Figure> render_run_figures(const RunData& r, const std::filesystem::path& folder,
                                       const FigureOptions& o = {});

}  // namespace riprap::render

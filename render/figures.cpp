#include "render/figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace riprap::render {

std::vector<std::size_t> side_view_frames(const RunData& r) {
  if (!r.history || r.history->frames() == 0) return {};
  const History& h = *r.history;
  double t_last = 0.0;
  for (const auto& s : r.stones) {
    if (s.landed()) t_last = std::max(t_last, s.landing_time);
  }
  if (t_last <= 0.0) t_last = h.time.back();
  std::vector<std::size_t> frames;
  for (double f : {1.0 / 3.0, 2.0 / 3.0}) {
    const auto it = std::lower_bound(h.time.begin(), h.time.end(), f * t_last);
    frames.push_back(static_cast<std::size_t>(std::min<std::ptrdiff_t>(
        it - h.time.begin(), static_cast<std::ptrdiff_t>(h.frames()) - 1)));
  }
  frames.push_back(h.frames() - 1);
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

std::vector<Figure> render_run_figures(const RunData& r, const std::filesystem::path& folder,
                                       const FigureOptions& o) {
  std::filesystem::create_directories(folder);
  std::vector<Figure> out;
  const bool flow = o.flow_background && r.depth > 0.0;
  int k = 0;
  const auto frames = side_view_frames(r);
  for (std::size_t f : frames) {
    const FlowSlice* grid = o.flow_background ? grid_side_slice(r, f) : nullptr;
    const std::string behind =
        grid ? fmt::format(
                   "behind them the flow speed |u| of the grid (two-way coupling) on the "
                   "vertical plane y = {:.2f} m through the stones' mean position, "
                   "cell by cell, one colour scale for all side views.",
                   grid->position)
        : flow ? std::string(
                     "behind them the speed of the prescribed current profile (no grid "
                     "ran).")
               : std::string("no current drawn.");
    Figure fig{fmt::format("side_view_{}", ++k), fmt::format("side_view_{}.png", k),
               fmt::format("Side view at t = {:.2f} s", r.history->time[f]),
               "Stones (true size, coloured by size class) seen across the current; " + behind +
                   " Grey: stones not released yet, at their release points."};
    side_view(r, f, folder / fig.file, o);
    out.push_back(fig);
  }
  if (r.flow && !frames.empty() && frames[frames.size() / 2] < r.flow->plan.size()) {
    const std::size_t f = frames[frames.size() / 2];
    Figure fig{"flow_plan", "flow_plan.png",
               fmt::format("Flow near the bed at t = {:.2f} s", r.history->time[f]),
               fmt::format("Flow speed |u| of the grid (two-way coupling) through the centres of "
                           "the lowest cell layer, z = {:.2f} m above the bed, in plan, with the "
                           "stones in the water or on the bed at that time (true size, by "
                           "class); one colour scale for the whole run.",
                           r.flow->plan[f].position)};
    flow_plan(r, f, folder / fig.file, o);
    out.push_back(fig);
  }
  Figure map{"landing_map", "landing_map.png", "Landing map",
             "Landing points (centre at first bed contact) of the landed stones by size class, "
             "true size; cross: release point; line: vessel track when the release moves; "
             "per class the centroid (+) and the 1σ spread ellipse of the sample covariance" +
                 std::string(r.design_area.empty() ? "." : "; dashed red: the design area.")};
  landing_map(r, folder / map.file, o);
  out.push_back(map);
  // With contacts, landed stones roll and are pushed on: the deposit is not the landing map.
  double moved = 0.0;
  for (const auto& s : r.stones) {
    if (s.landed()) {
      moved = std::max(moved, std::hypot(s.final_position[0] - s.landing[0],
                                         s.final_position[1] - s.landing[1]));
    }
  }
  if (moved > 0.05) {
    Figure dep_map{"deposit_map", "deposit_map.png", "Deposit map",
                   fmt::format("Where the landed stones came to rest (final centre positions), "
                               "as the landing map; after landing, stones rolled or were pushed "
                               "up to {:.2f} m.",
                               moved)};
    FigureOptions fo = o;
    fo.final_positions = true;
    landing_map(r, folder / dep_map.file, fo);
    out.push_back(dep_map);
  }
  if (r.history) {
    Figure dt{"drift_time", "drift_time.png", "Drift vs time",
              "Mean horizontal displacement since water entry of the stones of each class that "
              "are in the water, at every saved frame; flat once the class has landed."};
    drift_time(r, folder / dt.file, o);
    out.push_back(dt);
  }
  Figure hist{"drift_histogram", "drift_histogram.png", "Drift distribution",
              "Number of landed stones per drift bin (water entry to landing, x component) and "
              "size class."};
  drift_histogram(r, folder / hist.file, o);
  out.push_back(hist);
  Figure dep{"deposit_profile", "deposit_profile.png", "Deposit along the centreline",
             fmt::format("Landed stones in a strip of ±{:.1f} m about the release line, binned "
                         "along x: the highest stone top, and the stone volume spread as a layer "
                         "of porosity {:.2f} over the strip.",
                         o.strip_half_width, r.design_porosity)};
  deposit_profile(r, folder / dep.file, o);
  out.push_back(dep);
  if (r.design_area.size() >= 3) {
    const analysis::Placement p = placement_of(r);
    Figure tm{"thickness_map", "thickness_map.png", "Layer thickness map",
              fmt::format("Bulk layer thickness from the resting stones: each stone's volume over "
                          "(1 - porosity {:.2f}) spread over its plan footprint, on cells of "
                          "{:.2f} m; dashed red: the design area.",
                          r.design_porosity, p.map.h)};
    thickness_map(r, p, folder / tm.file, o);
    out.push_back(tm);
    Figure th{"thickness_histogram", "thickness_histogram.png", "Thickness inside the design area",
              "Share of the design area (map cells whose centre is inside) per thickness bin" +
                  std::string(r.design_thickness > 0.0 ? "; red: the design thickness." : ".")};
    thickness_histogram(r, p, folder / th.file, o);
    out.push_back(th);
  }
  campaign_figures(r, folder, o, out);
  return out;
}

}  // namespace riprap::render

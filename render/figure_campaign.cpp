// Campaign figures: the layer after each throw (the deposit of every throw so far at the
// snapshot time of summary.json run.campaign, read from the frame history) and the final layer
// with the suggested next throw. The maps are those of figure_placement.cpp.
#include <fmt/format.h>

#include <cmath>
#include <limits>

#include <vtkPlotPoints.h>

#include "render/figures.hpp"

namespace riprap::render {

namespace {

std::string layer_title(const analysis::Placement& p, double thickness, std::size_t k,
                        std::size_t n) {
  std::string t = fmt::format("After throw {} of {}: ", k + 1, n);
  if (p.coverage)
    t += fmt::format("{:.0f} % at or above {:.2f} m, ", 100.0 * *p.coverage, thickness);
  return t + fmt::format("mean {:.2f} m inside", p.mean_thickness_inside);
}

}  // namespace

void campaign_figures(const RunData& r, const std::filesystem::path& folder, const FigureOptions& o,
                      std::vector<Figure>& out) {
  // A run read without its summary (or one without a campaign) has no throws to draw.
  if (!r.summary.is_object() || !r.summary.contains("run")) return;
  const auto& run = r.summary["run"];
  if (!run.contains("campaign") || r.design_area.size() < 3) return;
  const auto& c = run["campaign"];
  const auto& throws = c["throws"];
  const std::size_t n = throws.size();
  const analysis::PlacementSpec spec = placement_spec_of(r);
  FigureOptions small = o;
  small.width = std::max(480, o.width / 2);
  for (std::size_t k = 0; k < n; ++k) {
    const auto& t = throws[k];
    const std::size_t end =
        t["stones"]["first"].get<std::size_t>() + t["stones"]["count"].get<std::size_t>();
    std::vector<analysis::DepositStone> st;
    if (k + 1 == n) {  // the final state: where every stone came to rest
      for (std::size_t i = 0; i < end && i < r.stones.size(); ++i) {
        const StoneRecord& s = r.stones[i];
        st.push_back(
            {s.final_position[0], s.final_position[1], s.diameter, s.mass, s.cls, s.landed()});
      }
    } else {
      if (!r.history || r.history->frames() == 0) continue;  // no history: only the final map
      const History& h = *r.history;
      const double ts = t["snapshot_time"].get<double>();
      std::size_t f = 0;
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t q = 0; q < h.frames(); ++q)
        if (std::abs(h.time[q] - ts) < best) best = std::abs(h.time[q] - ts), f = q;
      for (std::size_t i = 0; i < end && i < r.stones.size(); ++i) {
        const StoneRecord& s = r.stones[i];
        const P3 x = h.at(f, i);
        st.push_back({x[0], x[1], s.diameter, s.mass, s.cls, h.status_at(f, i) == 2});
      }
    }
    const analysis::Placement p = analysis::evaluate_placement(spec, st);
    Figure fig{fmt::format("campaign_throw_{:02d}", k), fmt::format("campaign_throw_{:02d}.png", k),
               fmt::format("Campaign: layer after throw {}", k + 1),
               fmt::format("Layer thickness from the stones of throws 1-{} resting at t = {:.1f} s "
                           "({}), throw {} released at ({:.2f}, {:.2f}) m.",
                           k + 1, t["snapshot_time"].get<double>(),
                           k + 1 == n ? "the end of the run" : "when the next throw opened", k + 1,
                           t["release"][0].get<double>(), t["release"][1].get<double>())};
    thickness_map(r, p, folder / fig.file, small, layer_title(p, r.design_thickness, k, n));
    out.push_back(fig);
  }
  const auto& next = c["suggested_next_throw"];
  if (!next.is_object()) return;
  const analysis::Placement p = placement_of(r);
  std::vector<MapMark> marks = {
      {next["release"][0].get<double>(), next["release"][1].get<double>(), "suggested release", 0},
      {next["target"][0].get<double>(), next["target"][1].get<double>(), "deficit centre",
       vtkPlotPoints::CIRCLE}};
  const std::string load = next["load_mass"].is_number()
                               ? fmt::format("{:.1f} t", next["load_mass"].get<double>() / 1000.0)
                               : std::string("the release's load");
  Figure fig{"campaign_next_throw", "campaign_next_throw.png", "Campaign: the next throw",
             fmt::format("The final layer with the largest deficit ({:.1f} m² thinner than the "
                         "design, {:.2f} m³ of layer missing; circle: its deficit-weighted "
                         "centre) and the suggested next throw (cross: release at ({:.2f}, "
                         "{:.2f}) m, {}), aimed with the campaign's mean measured offset from "
                         "release to resting centroid.",
                         next["deficit"]["area"].get<double>(),
                         next["deficit"]["bulk_volume"].get<double>(),
                         next["release"][0].get<double>(), next["release"][1].get<double>(), load)};
  thickness_map(r, p, folder / fig.file, o, "The next throw for the largest deficit", marks);
  out.push_back(fig);
}

}  // namespace riprap::render

// run.campaign of summary.json. Throw k's deposit is the state of the stones of throws 0..k in
// the last recorded frame before throw k + 1 opens (the run's end for the last throw): the
// thickness map after each throw is the layer the next one lands on.
#include "io/campaign_summary.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include "analysis/campaign.hpp"
#include "analysis/placement.hpp"
#include "io/placement_json.hpp"

namespace riprap::io {

namespace {

using OJ = nlohmann::ordered_json;

// Positions, velocities and statuses of every stone at one time.
struct State {
  double time = 0.0;
  const std::vector<Vec3>* x = nullptr;
  const std::vector<Vec3>* v = nullptr;
  std::vector<coupling::StoneStatus> status;
};

OJ deficit_json(const std::optional<analysis::Deficit>& d) {
  if (!d) return nullptr;
  return {{"area", d->area},
          {"cells", d->cells},
          {"bulk_volume", d->bulk_volume},
          {"centre", point_json(d->centre)}};
}

OJ layer_json(const analysis::Placement& p, const analysis::PlacementSpec& spec) {
  const double t = spec.thickness;
  return {
      {"coverage", p.coverage ? OJ(*p.coverage) : OJ(nullptr)},
      {"mean_thickness_inside", p.mean_thickness_inside},
      {"thickness_cv", p.thickness_cv},
      {"rock_volume", p.rock_volume},
      {"rock_volume_inside", p.rock_volume_inside},
      {"rock_volume_wasted", p.rock_volume_wasted},
      {"excess_bulk_volume_inside", t > 0.0 ? OJ(analysis::excess_volume(p.map, t)) : OJ(nullptr)},
      {"largest_thin_patch",
       p.thin_patch ? OJ{{"area", p.thin_patch->area}, {"centre", point_json(p.thin_patch->centre)}}
                    : OJ(nullptr)},
      {"largest_deficit", deficit_json(analysis::largest_deficit(p.map, t))}};
}

}  // namespace

OJ campaign_json(const scene::Scene& sc, const coupling::RunView& view) {
  const scene::CampaignPlan plan = scene::campaign_plan(sc);
  const auto& p = view.particles();
  const auto& frames = view.frames();
  const analysis::PlacementSpec spec = placement_spec(sc);
  const bool design = spec.area.size() >= 3;
  // Rest speed of SPEC.md: 1 % of the still-water settling speed (dry: of sqrt(g d)).
  const auto rest_speed = [&](std::size_t i) {
    return 0.01 * (view.model().water.present
                       ? view.terminal_speeds()[i]
                       : std::sqrt(view.model().gravity.norm() * 2.0 * p.radius[i]));
  };
  double rock_mass = 0.0, rock_volume = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    rock_mass += p.mass[i];
    rock_volume += sphere_volume(2.0 * p.radius[i]);
  }
  const double density = rock_volume > 0.0 ? rock_mass / rock_volume : 0.0;
  // Barge: mass per bulk m^3 of load, for the requested loads and the hold's capacity.
  const bool barge = sc.release.preset == scene::Preset::barge;
  const double per_bulk = barge ? 1.0 / scene::barge_load_volume(sc, 1.0) : 0.0;
  OJ throws = OJ::array();
  double offset_moment[2] = {0.0, 0.0}, offset_mass = 0.0, requested_total = 0.0;
  bool all_requested = barge;
  std::optional<analysis::Placement> last;
  for (std::size_t k = 0; k < plan.throws.size(); ++k) {
    const auto& th = plan.throws[k];
    const bool final_throw = k + 1 == plan.throws.size();
    State st;
    if (final_throw) {
      st.time = view.time();
      st.x = &p.x;
      st.v = &p.v;
      for (const auto& tr : view.tracks()) st.status.push_back(tr.status);
    } else {
      const double t_next = plan.throws[k + 1].open_time;
      std::size_t f = 0;
      for (std::size_t q = 0; q < frames.size(); ++q)
        if (frames[q].time <= t_next + 1e-9) f = q;
      st.time = frames[f].time;
      st.x = &frames[f].x;
      st.v = &frames[f].v;
      st.status = frames[f].status;
    }
    const std::size_t end = th.first + th.count;
    std::vector<analysis::DepositStone> deposit;
    bool at_rest = true;
    std::size_t landed = 0;
    double cx = 0.0, cy = 0.0, m_rest = 0.0, m_inside = 0.0;
    for (std::size_t i = 0; i < end; ++i) {
      const bool rests = st.status[i] == coupling::StoneStatus::landed;
      const Vec3& x = (*st.x)[i];
      deposit.push_back({x.x(), x.y(), 2.0 * p.radius[i], p.mass[i], p.cls[i], rests});
      if (rests && (*st.v)[i].norm() >= rest_speed(i)) at_rest = false;
      if (!rests && st.status[i] != coupling::StoneStatus::exited) at_rest = false;
      if (i < th.first || !rests) continue;
      ++landed;
      cx += p.mass[i] * x.x();
      cy += p.mass[i] * x.y();
      m_rest += p.mass[i];
      if (design && analysis::inside(spec.area, x.x(), x.y())) m_inside += p.mass[i];
    }
    OJ j;
    j["throw"] = k;
    j["release"] = {th.x, th.y};
    j["planned"] = {sc.campaign.throws[k].planned_x, sc.campaign.throws[k].planned_y};
    j["open_time"] = th.open_time;
    j["stones"] = {{"first", th.first}, {"count", th.count}};
    const double requested = !barge ? 0.0
                             : sc.campaign.throws[k].load_mass > 0.0
                                 ? sc.campaign.throws[k].load_mass
                                 : sc.release.load_volume * per_bulk;
    requested_total += requested;
    j["load_requested"] = barge ? OJ(requested) : OJ(nullptr);
    j["load_mass"] = th.load_mass;
    j["landed"] = landed;
    j["snapshot_time"] = st.time;
    j["at_rest_before_next"] = at_rest;
    if (m_rest > 0.0) {
      const analysis::Point2 c{cx / m_rest, cy / m_rest};
      j["resting_centroid"] = point_json(c);
      j["offset"] = {c[0] - th.x, c[1] - th.y};
      offset_moment[0] += m_rest * (c[0] - th.x);
      offset_moment[1] += m_rest * (c[1] - th.y);
      offset_mass += m_rest;
    } else {
      j["resting_centroid"] = nullptr;
      j["offset"] = nullptr;
    }
    j["mass_share_inside"] =
        design && th.load_mass > 0.0 ? OJ(m_inside / th.load_mass) : OJ(nullptr);
    if (design) {
      last = analysis::evaluate_placement(spec, deposit);
      j["layer"] = layer_json(*last, spec);
    }
    throws.push_back(j);
  }
  OJ out;
  out["pattern"] = sc.campaign.pattern;
  out["throws_planned"] = plan.throws.size();
  out["scatter"] = sc.campaign.scatter;
  out["interval"] = plan.interval;
  out["interval_rule"] =
      plan.interval_auto
          ? "auto: twice the time throw 0 takes from its first release to its last stone on the "
            "bed on the fast tier (point particles)"
          : "given";
  out["first_throw_span"] = plan.interval_auto ? OJ(plan.first_throw_span) : OJ(nullptr);
  double placed = 0.0, inside = 0.0, outside_x = 0.0, outside_y = 0.0, outside_m = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (view.tracks()[i].status != coupling::StoneStatus::landed) continue;
    placed += p.mass[i];
    if (!design) continue;
    if (analysis::inside(spec.area, p.x[i].x(), p.x[i].y())) {
      inside += p.mass[i];
    } else {
      outside_m += p.mass[i];
      outside_x += p.mass[i] * p.x[i].x();
      outside_y += p.mass[i] * p.x[i].y();
    }
  }
  out["load_requested_total"] = all_requested ? OJ(requested_total) : OJ(nullptr);
  out["load_total"] = rock_mass;
  out["mass_placed"] = placed;
  out["mass_inside"] = design ? OJ(inside) : OJ(nullptr);
  out["throws"] = throws;
  if (!design || !last) {
    out["final"] = nullptr;
    out["suggested_next_throw"] = nullptr;
    return out;
  }
  out["final"] = layer_json(*last, spec);
  out["wasted"] = {
      {"mass_outside", outside_m},
      {"centroid_outside",
       outside_m > 0.0 ? point_json({outside_x / outside_m, outside_y / outside_m}) : OJ(nullptr)},
      {"excess_bulk_volume_inside", spec.thickness > 0.0
                                        ? OJ(analysis::excess_volume(last->map, spec.thickness))
                                        : OJ(nullptr)}};
  const analysis::Point2 offset =
      offset_mass > 0.0
          ? analysis::Point2{offset_moment[0] / offset_mass, offset_moment[1] / offset_mass}
          : analysis::Point2{0.0, 0.0};
  // A barge takes at most its hold; other presets repeat their own load.
  const double hold = sc.release.hold_length * sc.release.hold_width * sc.release.hold_height;
  const double max_load = barge ? hold * per_bulk : 0.0;
  const auto next = analysis::suggest_next_throw(last->map, spec.thickness, spec.porosity, offset,
                                                 density, max_load);
  if (!next) {
    out["suggested_next_throw"] = nullptr;
    return out;
  }
  OJ n;
  const bool inside_domain = next->release[0] >= sc.domain.x0 && next->release[0] <= sc.domain.x1 &&
                             next->release[1] >= sc.domain.y0 && next->release[1] <= sc.domain.y1;
  n["release"] = point_json(next->release);
  n["release_inside_domain"] = inside_domain;
  n["target"] = point_json(next->deficit.centre);
  n["offset"] = point_json(next->offset);
  n["load_mass"] = barge ? OJ(next->load_mass) : OJ(nullptr);
  n["deficit_mass"] = next->deficit_mass;
  n["capped_at_hold"] = barge && next->capped;
  n["deficit"] = deficit_json(next->deficit);
  n["method"] =
      "aim the resting centroid at the deficit-weighted centre of the largest thin region "
      "(release = centre - the campaign's mean measured offset); load = its missing rock";
  out["suggested_next_throw"] = n;
  return out;
}

}  // namespace riprap::io

#include "io/summary.hpp"

#include "io/auto_settings.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "analysis/placement.hpp"
#include "common/error.hpp"
#include "common/stats.hpp"
#include "io/campaign_summary.hpp"
#include "io/placement_json.hpp"
#include "io/turbulence_json.hpp"
#include "scene/gradation_report.hpp"

namespace riprap::io {

namespace {

OrderedJson vec(const Vec3& v) {
  return OrderedJson::array({v.x(), v.y(), v.z()});
}

OrderedJson stats_json(const Stats& s) {
  if (s.count() == 0) return nullptr;
  return OrderedJson{{"mean", s.mean()}, {"std", s.stddev()}, {"min", s.min()}, {"max", s.max()}};
}

const char* status_name(coupling::StoneStatus st) {
  switch (st) {
    case coupling::StoneStatus::pending:
      return "pending";
    case coupling::StoneStatus::moving:
      return "in_flight";
    case coupling::StoneStatus::landed:
      return "landed";
    case coupling::StoneStatus::exited:
      return "exited";
  }
  return "unknown";
}

struct ClassAcc {
  double diameter = 0.0, density = 0.0, mass = 0.0, w_s = 0.0, w_ref = 0.0;
  std::size_t count = 0, landed = 0, exited = 0, reached_bed = 0;
  Stats drift_x, drift, settling, rest;
};

OrderedJson stone_json(const coupling::RunView& view, std::size_t i, ClassAcc& acc) {
  const auto& p = view.particles();
  const auto& tr = view.tracks()[i];
  OrderedJson s;
  s["id"] = p.id[i];
  s["class"] = p.cls[i];
  s["diameter"] = 2.0 * p.radius[i];
  s["mass"] = p.mass[i];
  s["density"] = p.mass[i] / sphere_volume(2.0 * p.radius[i]);
  s["status"] = status_name(tr.status);
  s["release_time"] = tr.release_time;
  s["release_point"] = vec(tr.release_point);
  s["water_entry_time"] = tr.entered ? OrderedJson(tr.entry_time) : OrderedJson(nullptr);
  s["water_entry_point"] = tr.entered ? vec(tr.entry_point) : OrderedJson(nullptr);
  s["water_entry_velocity"] = tr.entered ? vec(tr.entry_velocity) : OrderedJson(nullptr);
  const bool landed = tr.status == coupling::StoneStatus::landed;
  const bool reached = tr.reached_bed;  // also a stone that landed and then rolled out
  s["landing_time"] = reached ? OrderedJson(tr.landing_time) : OrderedJson(nullptr);
  s["landing_point"] = reached ? vec(tr.landing_point) : OrderedJson(nullptr);
  s["landing_velocity"] = reached ? vec(tr.landing_velocity) : OrderedJson(nullptr);
  if (reached && tr.entered) {
    const Vec3 d = tr.landing_point - tr.entry_point;
    const double settling = tr.landing_time - tr.entry_time;
    const double rest = tr.rest_time - tr.entry_time;
    s["settling_time"] = settling;
    s["rest_time"] = tr.at_rest ? OrderedJson(rest) : OrderedJson(nullptr);
    s["drift_x"] = d.x();
    s["drift"] = std::hypot(d.x(), d.y());
    acc.drift_x.add(d.x());
    acc.drift.add(std::hypot(d.x(), d.y()));
    acc.settling.add(settling);
    if (tr.at_rest) acc.rest.add(rest);
  } else {
    for (const char* k : {"settling_time", "rest_time", "drift_x", "drift"}) s[k] = nullptr;
  }
  const bool exited = tr.status == coupling::StoneStatus::exited;
  s["exit_time"] = exited ? OrderedJson(tr.exit_time) : OrderedJson(nullptr);
  s["exit_point"] = exited ? vec(tr.exit_point) : OrderedJson(nullptr);
  s["final_position"] = vec(p.x[i]);
  s["final_velocity"] = vec(p.v[i]);
  s["final_angular_velocity"] = vec(p.omega[i]);
  s["terminal_speed"] =
      view.model().water.present ? OrderedJson(view.terminal_speeds()[i]) : OrderedJson(nullptr);
  acc.count += 1;
  acc.landed += landed;
  acc.reached_bed += reached;
  acc.exited += exited;
  return s;
}

// k of the practice drift formula L = k V H / W^(1/6) (W stone mass [kg], V depth-mean current
// [m/s], H depth [m]) that the class's mean drift implies; null without current or drift.
OrderedJson practice_k(const ClassAcc& a, double speed, double depth) {
  if (a.drift_x.count() == 0 || !(speed > 0.0) || !(depth > 0.0)) return nullptr;
  return a.drift_x.mean() * std::pow(a.mass, 1.0 / 6.0) / (speed * depth);
}

OrderedJson class_json(int cls, const ClassAcc& a, double speed, double depth) {
  OrderedJson c;
  c["class"] = cls;
  c["diameter"] = a.diameter;
  c["density"] = a.density;
  c["mass"] = a.mass;
  c["count"] = a.count;
  c["landed"] = a.landed;
  c["exited"] = a.exited;
  c["reached_bed"] = a.reached_bed;
  c["terminal_speed"] = a.w_s > 0.0 ? OrderedJson(a.w_s) : OrderedJson(nullptr);
  c["terminal_speed_schiller_naumann"] =
      a.w_ref > 0.0 ? OrderedJson(a.w_ref) : OrderedJson(nullptr);
  c["drift_x"] = stats_json(a.drift_x);
  c["drift"] = stats_json(a.drift);
  c["settling_time"] = stats_json(a.settling);
  c["rest_time"] = stats_json(a.rest);
  c["practice_k"] = practice_k(a, speed, depth);
  return c;
}

// How much of the throw met the design: landed stones inside the design area by their landing
// point (centre at first bed contact) and by where they came to rest (final centre; with
// contacts they roll on), by count and by mass, of all stones.
OrderedJson design_json(const scene::Scene& sc, const coupling::RunView& view) {
  const auto& p = view.particles();
  std::size_t inside = 0, rest_inside = 0;
  double m_inside = 0.0, m_rest = 0.0, m_all = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& tr = view.tracks()[i];
    m_all += p.mass[i];
    if (tr.status != coupling::StoneStatus::landed) continue;
    if (analysis::inside(sc.design.area, tr.landing_point.x(), tr.landing_point.y())) {
      ++inside;
      m_inside += p.mass[i];
    }
    if (analysis::inside(sc.design.area, p.x[i].x(), p.x[i].y())) {
      ++rest_inside;
      m_rest += p.mass[i];
    }
  }
  const double n = static_cast<double>(p.size());
  return {{"landed_inside", inside},
          {"stones", p.size()},
          {"share_inside", n > 0 ? static_cast<double>(inside) / n : 0.0},
          {"mass_share_inside", m_all > 0.0 ? m_inside / m_all : 0.0},
          {"rest_inside", rest_inside},
          {"rest_mass_share_inside", m_all > 0.0 ? m_rest / m_all : 0.0}};
}

// Placement quality against the design (analysis/placement.hpp): accurate, sufficient, uniform.
// Stones rest where the run left them (final centre of every landed stone).
OrderedJson placement_json(const scene::Scene& sc, const coupling::RunView& view) {
  const auto& p = view.particles();
  std::vector<analysis::DepositStone> st(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    st[i] = {p.x[i].x(), p.x[i].y(), 2.0 * p.radius[i],
             p.mass[i],  p.cls[i],   view.tracks()[i].status == coupling::StoneStatus::landed};
  }
  const analysis::Placement r = analysis::evaluate_placement(placement_spec(sc), st);
  OrderedJson classes = OrderedJson::array();
  for (const analysis::ClassPlacement& c : r.classes) {
    classes.push_back({{"class", c.cls},
                       {"stones", c.stones},
                       {"resting", c.resting},
                       {"inside", c.inside},
                       {"mass_share_inside", c.mass > 0.0 ? c.mass_inside / c.mass : 0.0},
                       {"centroid_offset", point_json(c.centroid_offset)},
                       {"along_current", c.along},
                       {"cross_current", c.cross}});
  }
  const double n = static_cast<double>(r.stones);
  OrderedJson out;
  out["accurate"] = {{"share_inside", n > 0 ? static_cast<double>(r.inside) / n : 0.0},
                     {"mass_share_inside", r.mass > 0.0 ? r.mass_inside / r.mass : 0.0},
                     {"area_centroid", point_json(r.area_centroid)},
                     {"centroid_offset", point_json(r.centroid_offset)},
                     {"along_current", r.along_bias},
                     {"cross_current", r.cross_bias},
                     {"classes", classes}};
  out["sufficient"] = {
      {"design_thickness",
       sc.design.thickness > 0.0 ? OrderedJson(sc.design.thickness) : OrderedJson(nullptr)},
      {"porosity", sc.design.porosity},
      {"coverage", r.coverage ? OrderedJson(*r.coverage) : OrderedJson(nullptr)},
      {"mean_thickness_inside", r.mean_thickness_inside},
      {"design_area", r.design_area},
      {"rock_volume", r.rock_volume},
      {"rock_volume_inside", r.rock_volume_inside},
      {"rock_volume_wasted", r.rock_volume_wasted}};
  OrderedJson patch = nullptr;
  if (r.thin_patch) {
    patch = {{"area", r.thin_patch->area},
             {"cells", r.thin_patch->cells},
             {"centre", point_json(r.thin_patch->centre)}};
  }
  out["uniform"] = {{"thickness_cv", r.thickness_cv}, {"largest_thin_patch", patch}};
  out["map"] = {{"origin", {r.map.x0, r.map.y0}},
                {"cell_size", r.map.h},
                {"cells", {r.map.nx, r.map.ny}},
                {"cells_inside", r.cells_inside}};
  return out;
}

// The fidelity verdict (coupling/fidelity.hpp): the coupling that ran, the one the criterion
// recommends, and per class the numbers behind it.
OrderedJson fidelity_json(const coupling::FidelityChoice& f) {
  OrderedJson j{{"coupling", f.coupling},
                {"contacts", f.contacts},
                {"reason", f.reason},
                {"group_size", f.group_size},
                {"fallout_height", f.fallout_height},
                {"group_solid_fraction", f.group_solid_fraction},
                {"cloud_effects_ignored", f.cloud_effects_ignored},
                {"recommended", f.recommended},
                {"tolerance",
                 {{"drift_change", f.tolerance},
                  {"meaning",
                   "largest relative change of a class's mean drift (and fall time) that "
                   "collective settling may cause while one-way coupling counts as accurate"}}},
                {"release", release_kind_name(f.release)},
                {"release_duration", f.release_duration},
                {"fall_height", f.fall_height},
                {"fall_time", f.fall_time},
                {"max_drift_change", f.max_drift_change}};
  if (f.release == coupling::ReleaseKind::compact) {
    j["basis"] =
        "Bush, Thurber & Blanchette (2003) fall-out height per class, Z_f = 9 (N <a^3> / a_k)^1/2";
  } else if (f.release == coupling::ReleaseKind::sustained) {
    j["basis"] = std::string("Morton, Taylor & Turner (1956) entrainment, ") + f.plume_source +
                 " plume with the stones' slip";
    j["plume"] = {{"source", f.plume_source},
                  {"source_length", f.source_length},
                  {"source_width", f.source_width},
                  {"alpha", f.plume_source == "line" ? coupling::kAlphaLinePlume
                                                     : coupling::kAlphaRoundPlume}};
  }
  OrderedJson cls = OrderedJson::array();
  for (const auto& v : f.classes) {
    cls.push_back({{"class", v.cls},
                   {"count", v.count},
                   {"diameter", v.diameter},
                   {"terminal_speed", v.terminal_speed},
                   {"mode", f.release == coupling::ReleaseKind::compact     ? "cloud"
                            : f.release == coupling::ReleaseKind::sustained ? "plume"
                                                                            : "individual"},
                   {"fallout_height", v.fallout_height},
                   {"plume_speed", v.plume_speed},
                   {"plume_ratio", v.plume_ratio},
                   {"drift_change", v.drift_change},
                   {"exceeds_tolerance", v.exceeds_tolerance}});
  }
  j["classes"] = cls;
  return j;
}

OrderedJson scene_json(const scene::Scene& sc, const coupling::RunView& view) {
  OrderedJson s;
  s["name"] = sc.name;
  s["description"] = sc.description;
  s["seed"] = sc.seed;
  s["water"] = sc.water.present ? OrderedJson{{"depth", sc.water.depth},
                                              {"density", sc.water.density},
                                              {"kinematic_viscosity", sc.water.viscosity}}
                                : OrderedJson(nullptr);
  const char* profiles[] = {"uniform", "log", "power", "table"};
  s["current"] = {{"profile", profiles[static_cast<int>(sc.current.profile)]},
                  {"depth_mean_speed", sc.water.present ? view.model().current.depth_mean() : 0.0},
                  {"direction_deg", sc.current.direction_deg}};
  if (sc.water.present) {
    // The steady profile sampled bed to surface, so the report draws the flow behind the
    // stones from summary.json alone (41 points resolve the log law's near-bed bend).
    OrderedJson z = OrderedJson::array(), u = OrderedJson::array();
    const auto& current = view.model().current;
    constexpr int kSamples = 41;
    for (int k = 0; k < kSamples; ++k) {
      const double zk = sc.water.depth * k / (kSamples - 1.0);
      z.push_back(zk);
      // The field every stone feels: with a bed layer, uniform above the wall layer.
      const auto& model = view.model();
      const double outer = current.speed(zk);
      const double f =
          model.bed_layer && outer > 0.0
              ? std::clamp(model.bed_layer->speed(zk) / outer, 0.0, 1.0) / model.bed_layer_mean
              : 1.0;
      u.push_back(f * outer);
    }
    s["current"]["profile_samples"] = {{"z", z}, {"speed", u}};
  }
  s["stone_shape"] = {{"shape", sc.stones.rock ? "rock" : "sphere"},
                      {"sphericity", sc.stones.sphericity},
                      {"contact_radius", "volume-equivalent sphere"}};
  s["drag"] = std::string(coupling::drag_name(sc.fluid.drag));
  s["drag_default"] = !sc.fluid.drag_given;
  s["drag_reference"] = std::string(coupling::drag_reference(sc.fluid.drag));
  s["added_mass"] = sc.fluid.added_mass;
  const char* presets[] = {"point", "bag", "explicit", "grab", "side_dump", "barge"};
  s["release"] = {{"preset", presets[static_cast<int>(sc.release.preset)]},
                  {"position", vec(sc.release.position)}};
  s["domain"] = {{"x", {sc.domain.x0, sc.domain.x1}}, {"y", {sc.domain.y0, sc.domain.y1}}};
  if (sc.bed.kind == scene::BedKind::plane) {
    s["bed"] = {{"type", "plane"},
                {"slope_deg", sc.bed.slope_deg},
                {"dip_direction_deg", sc.bed.dip_direction_deg},
                {"origin", vec(sc.bed.origin)}};
  } else {
    const HeightGrid& g = *sc.bed.surface.grid();
    s["bed"] = {{"type", "heightmap"},
                {"file", sc.bed.file.string()},
                {"origin", {g.x0, g.y0}},
                {"spacing", {g.dx, g.dy}},
                {"nodes", {g.nx, g.ny}}};
  }
  s["bed"]["friction"] = sc.bed.friction >= 0.0 ? sc.bed.friction : sc.material.friction;
  if (sc.design.given) {  // porosity alone sets the report's deposit profile
    OrderedJson area = OrderedJson::array();
    for (const auto& v : sc.design.area) area.push_back({v[0], v[1]});
    s["design"] = {
        {"area", area},
        {"thickness",
         sc.design.thickness > 0.0 ? OrderedJson(sc.design.thickness) : OrderedJson(nullptr)},
        {"porosity", sc.design.porosity},
        {"map_cell_size", sc.design.map_cell_size > 0.0 ? OrderedJson(sc.design.map_cell_size)
                                                        : OrderedJson("auto")}};
  }
  return s;
}

}  // namespace

OrderedJson make_summary(const scene::Scene& sc, const coupling::RunView& view,
                         const RunFacts& facts) {
  const auto& p = view.particles();
  std::map<int, ClassAcc> classes;
  OrderedJson stones = OrderedJson::array();
  coupling::OneWayModel reference = view.model();
  reference.drag = coupling::SchillerNaumann{};
  for (std::size_t i = 0; i < p.size(); ++i) {
    ClassAcc& acc = classes[p.cls[i]];
    if (acc.count == 0) {
      acc.diameter = 2.0 * p.radius[i];
      acc.mass = p.mass[i];
      acc.density = p.mass[i] / sphere_volume(acc.diameter);
      if (view.model().water.present) {
        acc.w_s = view.terminal_speeds()[i];
        acc.w_ref = coupling::terminal_speed(reference, {acc.diameter, acc.mass});
      }
    }
    stones.push_back(stone_json(view, i, acc));
  }
  std::size_t landed = 0, exited = 0;
  OrderedJson cls = OrderedJson::array();
  for (const auto& [k, a] : classes) {
    cls.push_back(class_json(k, a,
                             view.model().water.present ? view.model().current.depth_mean() : 0.0,
                             sc.water.present ? sc.water.depth : 0.0));
    landed += a.landed;
    exited += a.exited;
  }
  OrderedJson run;
  run["version"] = RIPRAP_VERSION;
  run["fidelity"] = fidelity_json(facts.fidelity);
  if (const coupling::TwoWayCoupler* tw = view.two_way()) {  // what the coupled loop did
    const auto& g = tw->solver().grid();
    const auto& t = tw->totals();
    run["fidelity"]["two_way"] = {
        {"grid_cells", {g.n[0], g.n[1], g.n[2]}},
        {"cell_size", {g.h[0], g.h[1], g.h[2]}},
        {"grid_origin", {g.origin.x(), g.origin.y(), g.origin.z()}},
        {"model", tw->solver().spec().model == fluid::CouplingModel::A ? "A" : "B"},
        {"fluid_steps", t.fluid_steps},
        {"dt_min", t.dt_min},
        {"dt_max", t.dt_max},
        {"pressure_iterations", t.pressure_iterations},
        {"clamped_cell_steps", t.clamped_cell_steps},
        {"max_clamped_cells", t.max_clamped_cells},
        {"max_clamped_volume", t.clamped_volume_max},
        {"bed_solid_cells", t.bed_solid_cells},
        {"momentum_audit_max", t.audit_max},
        {"audited_steps", t.audited_steps}};
  }
  // The turbulence model that ran (io/turbulence_json.hpp).
  run["turbulence"] = turbulence_json(sc, view.two_way() != nullptr);
  if (view.contacts()) {
    const auto& c = view.contact_totals();
    run["time_stepping"] = {
        {"integrator",
         "velocity Verlet with exact drag half-kicks; contact steps only near contacts, per-stone "
         "drag-relaxation steps in free flight"},
        {"contact_substeps", c.contact_substeps},
        {"free_flight_substeps", c.free_substeps},
        {"dt_min", c.dt_min},
        {"dt_max", c.dt_max},
        {"max_contacts", c.max_contacts},
        {"fallbacks", c.fallbacks},
        {"outer_steps", c.outer_steps},
        {"outer_dt_min", c.outer_dt_min},
        {"outer_dt_max", c.outer_dt_max},
        {"particle_steps", c.particle_steps},
        {"contact_particle_steps", c.contact_particle_steps},
        {"max_contact_mode", c.max_contact_mode},
        {"crushed", view.crushed_stones()},
        {"sleep",
         {{"enabled", view.contact_sleep()},
          {"fell_asleep", c.sleeps},
          {"woken", c.wakes},
          {"max_asleep", c.max_sleeping},
          {"asleep_at_end", c.sleeping_at_end}}}};
  } else {
    run["time_stepping"] = {{"integrator", "rk4, per-stone step from the drag relaxation time"},
                            {"relaxation_fraction", sc.time.relaxation_fraction},
                            {"max_step", sc.time.max_step}};
  }
  // Which DEM and time settings were automatic, and why (io/auto_settings.hpp).
  run["time_stepping"]["auto"] = auto_settings_json(sc, view.contacts(), view.two_way() != nullptr);
  {
    const coupling::DragClamps& dc = *view.model().drag_clamps;
    run["drag_clamps"] = {
        {"fluid_fraction_below_floor", dc.below.load()},
        {"fluid_fraction_above_one", dc.above.load()},
        {"floor", coupling::drag_fluid_fraction_floor(view.model().drag)},
        {"meaning",
         "drag evaluations whose fluid fraction lay outside the law's range and was clamped"}};
  }
  run["steps"] = view.steps();
  run["frames"] = view.frames().size();
  run["simulated_time"] = view.time();
  run["end"] = sc.time.auto_end ? "auto" : "fixed";
  run["stones"] = p.size();
  run["landed"] = landed;
  run["exited"] = exited;
  run["in_flight"] = p.size() - landed - exited;
  run["warnings"] = facts.warnings;
  if (sc.design.area.size() >= 3) {
    run["design"] = design_json(sc, view);
    run["placement"] = placement_json(sc, view);
  }
  if (sc.campaign.enabled()) run["campaign"] = campaign_json(sc, view);

  OrderedJson out;
  out["riprap"] = {{"version", RIPRAP_VERSION}, {"summary_schema", 1}};
  out["scene"] = scene_json(sc, view);
  out["run"] = run;
  out["classes"] = cls;
  {
    std::vector<double> d(p.size()), m(p.size());
    std::vector<int> k(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      d[i] = 2.0 * p.radius[i];
      m[i] = p.mass[i];
      k[i] = p.cls[i];
    }
    out["gradation"] = scene::gradation_summary(sc, d, m, k);
  }
  out["stones"] = stones;
  out["wall_time"] = wall_time_json(view, facts);
  return out;
}

OrderedJson wall_time_json(const coupling::RunView& view, const RunFacts& facts) {
  OrderedJson w = {{"total_s", facts.wall.total},
                   {"simulation_s", facts.wall.simulation},
                   {"output_s", facts.wall.output}};
  if (facts.checkpoint_s >= 0.0) w["checkpoint_s"] = facts.checkpoint_s;
  if (const coupling::TwoWayCoupler* tw = view.two_way()) {
    w["fluid_s"] = tw->totals().wall_fluid;
    w["dem_s"] = tw->totals().wall_dem;
  }
  if (facts.one_way_companion_s >= 0.0) w["one_way_companion_s"] = facts.one_way_companion_s;
  return w;
}

}  // namespace riprap::io

#include "scene/sections.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "common/error.hpp"

namespace riprap::scene {

namespace {

GradationClass read_class(const Json& j, const std::string& ptr, double default_density) {
  const ObjectReader r(j, ptr, {"diameter", "mass", "count", "density"});
  GradationClass c;
  c.density = r.number("density", default_density, limits::stone_density());
  if (r.given("diameter") == r.given("mass")) {
    throw InputError(ptr, render(j), "exactly one of \"diameter\" [m] or \"mass\" [kg] per class");
  }
  c.diameter = r.given("diameter")
                   ? r.number("diameter", limits::diameter())
                   : sphere_diameter(r.number("mass", Range::positive("kg")) / c.density);
  if (!limits::diameter().contains(c.diameter)) {
    throw InputError(r.ptr("mass"), render(r.at("mass")),
                     "a mass whose sphere-equivalent diameter is " + limits::diameter().describe());
  }
  c.count = r.integer("count", 1, 1, 10'000'000);
  return c;
}

}  // namespace

namespace {

// A continuous gradation: d15/d50/d85, "rosin_rammler" or an EN 13383 "class" (gradation.hpp).
void read_curve(const ObjectReader& g, Scene& s) {
  GradationSpec& c = s.stones.gradation;
  c.density = s.stones.density;
  const bool by_d = g.given("d15") || g.given("d50") || g.given("d85");
  const int ways = int(by_d) + int(g.given("rosin_rammler")) + int(g.given("class"));
  if (ways != 1) {
    throw InputError(g.pointer(), ways == 0 ? "no gradation" : "more than one gradation",
                     "exactly one of \"table\", \"d15\"/\"d50\"/\"d85\", \"rosin_rammler\" or "
                     "\"class\" (an EN 13383 grading)");
  }
  if (by_d) {
    c.kind = GradationKind::curve;
    c.d15 = g.number("d15", limits::diameter());
    c.d50 = g.number("d50", limits::diameter());
    c.d85 = g.number("d85", limits::diameter());
    if (!(c.d15 < c.d50 && c.d50 < c.d85)) {
      throw InputError(g.ptr("d50"),
                       fmt::format("d15 {:g}, d50 {:g}, d85 {:g} m", c.d15, c.d50, c.d85),
                       "d15 < d50 < d85");
    }
  } else if (g.given("rosin_rammler")) {
    c.kind = GradationKind::rosin_rammler;
    const ObjectReader r(g.at("rosin_rammler"), g.ptr("rosin_rammler"), {"m50", "n", "m85_m15"});
    c.m50 = r.number("m50", Range{0.0, 1.0e6, true, false, "kg"});
    if (r.given("n") == r.given("m85_m15")) {
      throw InputError(r.pointer(), r.given("n") ? "both n and m85_m15" : "neither n nor m85_m15",
                       "exactly one of \"n\" (n_RRM) or \"m85_m15\" (grading width M85/M15)");
    }
    c.n_rrm = r.given("n")
                  ? r.number("n", Range{0.3, 30.0, false, false, ""})
                  : n_rrm_from_width(r.number("m85_m15", Range{1.0, 1e6, true, false, ""}));
    if (!(c.n_rrm >= 0.3 && c.n_rrm <= 30.0)) {
      throw InputError(r.ptr("m85_m15"), fmt::format("n_RRM = {:.3g}", c.n_rrm),
                       "a width M85/M15 giving n_RRM in [0.3, 30]");
    }
  } else {
    c.kind = GradationKind::standard;
    std::vector<std::string> class_names;
    for (const auto& k : en13383_classes()) class_names.emplace_back(k.name);
    schema_hint(g.ptr("class"), {{"enum", class_names}});
    c.standard = g.text("class", "");
    const En13383Class* std_class = find_en13383(c.standard);
    if (!std_class) {
      std::vector<std::string> names;
      for (const auto& k : en13383_classes()) names.emplace_back(k.name);
      const std::string near = nearest(c.standard, names);
      std::string all;
      for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
      throw InputError(g.ptr("class"), render(g.at("class")),
                       (near.empty() ? "" : "did you mean \"" + near + "\"? ") +
                           "one of the EN 13383-1 gradings " + all);
    }
    c.standard = std_class->name;
  }
  if (g.given("total_mass") && g.given("count")) {
    throw InputError(g.ptr("count"), "both total_mass and count", "one of them");
  }
  c.total_mass = g.number("total_mass", 0.0, Range{0.0, 1.0e9, true, false, "kg"});
  c.count = g.integer("count", 0, 1, 2'000'000);
  finish_gradation(c);
}

// /stones/shape: "sphere" or {"rock": {"sphericity": s}}; the older /stones/sphericity (s < 1:
// rock of that sphericity, 1: a sphere) is still read, but not together with "shape".
void read_shape(const ObjectReader& r, StonesSpec& st) {
  const Range psi{0.1, 1.0, true, false, ""};
  schema_alternative(r.ptr("shape"), {{"const", "sphere"}});
  if (r.given("sphericity")) {
    if (r.given("shape")) {
      throw InputError(
          r.ptr("sphericity"), render(r.at("sphericity")),
          "not with \"shape\": give the sphericity as {\"rock\": {\"sphericity\": s}}");
    }
    st.sphericity = r.number("sphericity", psi);
    st.rock = st.sphericity < 1.0;
    return;
  }
  if (!r.given("shape")) return;
  const Json& j = r.at("shape");
  const std::string allowed =
      "\"sphere\" or {\"rock\": {\"sphericity\": s}} with s in (0.1, 1] (Wadell sphericity; "
      "omitted: quarry rock, s = 0.8)";
  if (j.is_string()) {
    if (j.get<std::string>() != "sphere") {
      const std::string near = nearest(j.get<std::string>(), {"sphere", "rock"});
      throw InputError(r.ptr("shape"), render(j),
                       (near.empty() ? "" : "did you mean \"" + near + "\"? ") + allowed);
    }
    st.rock = false;
    st.sphericity = 1.0;
    return;
  }
  if (!j.is_object() || !j.contains("rock")) throw InputError(r.ptr("shape"), render(j), allowed);
  const ObjectReader shape(j, r.ptr("shape"), {"rock"});
  const ObjectReader rock(shape.at("rock"), shape.ptr("rock"), {"sphericity"});
  st.rock = true;
  st.sphericity = rock.number("sphericity", kQuarryRockSphericity, psi);
}

}  // namespace

void read_stones(const ObjectReader& top, Scene& s) {
  if (!top.given("stones")) return;
  const ObjectReader r(top.at("stones"), top.ptr("stones"),
                       {"density", "shape", "sphericity", "gradation"});
  s.stones.density = r.number("density", s.stones.density, limits::stone_density());
  read_shape(r, s.stones);
  if (!r.given("gradation")) return;
  const ObjectReader g(
      r.at("gradation"), r.ptr("gradation"),
      {"table", "d15", "d50", "d85", "rosin_rammler", "class", "total_mass", "count"});
  if (!g.given("table")) return read_curve(g, s);
  for (const char* k : {"d15", "d50", "d85", "rosin_rammler", "class", "total_mass", "count"}) {
    if (g.given(k)) {
      throw InputError(g.ptr(k), render(g.at(k)),
                       "not with a \"table\" (each class gives its count)");
    }
  }
  const Json& t = g.at("table");
  if (!t.is_array() || t.empty()) {
    throw InputError(g.ptr("table"), render(t),
                     "a non-empty array of {diameter|mass, count, density}");
  }
  for (std::size_t i = 0; i < t.size(); ++i) {
    s.stones.classes.push_back(
        read_class(t[i], g.ptr("table") + "/" + std::to_string(i), s.stones.density));
  }
}

void read_current(const ObjectReader& top, Scene& s) {
  if (!top.given("current")) return;
  const ObjectReader r(top.at("current"), top.ptr("current"),
                       {"profile", "mean_speed", "direction_deg", "bed_roughness", "exponent",
                        "table", "ramp_time", "bed_layer", "turbulence"});
  fluid::CurrentSpec& c = s.current;
  const std::string p = r.choice("profile", "uniform", {"uniform", "log", "power", "table"});
  c.profile = p == "log"     ? fluid::ProfileKind::log
              : p == "power" ? fluid::ProfileKind::power
              : p == "table" ? fluid::ProfileKind::table
                             : fluid::ProfileKind::uniform;
  c.mean_speed_given = r.given("mean_speed");
  c.mean_speed = r.number("mean_speed", 0.0, Range::closed(0.0, 20.0, "m/s"));
  c.direction_deg = r.number("direction_deg", 0.0, Range::closed(-360.0, 360.0, "deg"));
  c.bed_roughness = r.number("bed_roughness", 0.1, Range{0.0, 10.0, true, false, "m"});
  c.exponent = r.number("exponent", 7.0, Range::closed(1.0, 50.0));
  c.ramp_time = r.number("ramp_time", 0.0, limits::time());
  s.bed_layer = r.choice("bed_layer", "log", {"log", "none"}) == "log";
  read_turbulence(r, s);
  const bool log_law = c.profile == fluid::ProfileKind::log ||
                       (c.profile == fluid::ProfileKind::uniform && s.bed_layer);
  if (log_law && s.water.present && c.bed_roughness / 30.0 >= 0.5 * s.water.depth) {
    throw InputError(
        r.ptr("bed_roughness"), fmt::format("{:g}", c.bed_roughness),
        fmt::format("k_s/30 well below the depth: k_s < {:g} m", 15.0 * s.water.depth));
  }
  if (c.profile != fluid::ProfileKind::table) {
    if (r.given("table"))
      throw InputError(r.ptr("table"), "a table", "only with \"profile\": \"table\"");
    return;
  }
  if (!r.given("table")) r.missing("table");
  const Json& t = r.at("table");
  const std::string allowed = "an array of [z, u] pairs with z > 0 ascending [m, m/s]";
  if (!t.is_array() || t.empty()) throw InputError(r.ptr("table"), render(t), allowed);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const std::string ptr = r.ptr("table") + "/" + std::to_string(i);
    if (!t[i].is_array() || t[i].size() != 2) throw InputError(ptr, render(t[i]), allowed);
    const double z = read_number(t[i][0], ptr + "/0", Range::closed(0.0, limits::kDepth, "m"));
    const double u = read_number(t[i][1], ptr + "/1", Range::closed(-20.0, 20.0, "m/s"));
    if (!c.table.empty() && z <= c.table.back().first) throw InputError(ptr, render(t[i]), allowed);
    c.table.emplace_back(z, u);
  }
}

void read_bed(const ObjectReader& top, Scene& s) {
  BedSpec& b = s.bed;
  if (!top.given("bed")) return;
  const ObjectReader r(top.at("bed"), top.ptr("bed"),
                       {"type", "slope_deg", "dip_direction_deg", "origin", "file", "friction"});
  const bool plane = r.choice("type", "plane", {"plane", "heightmap"}) == "plane";
  b.kind = plane ? BedKind::plane : BedKind::heightmap;
  if (r.given("friction")) b.friction = r.number("friction", Range::closed(0.0, 3.0));
  for (const char* k : plane
                           ? std::vector<const char*>{"file"}
                           : std::vector<const char*>{"slope_deg", "dip_direction_deg", "origin"}) {
    if (r.given(k)) {
      throw InputError(r.ptr(k), render(r.at(k)),
                       plane ? "only with \"type\": \"heightmap\""
                             : "only with \"type\": \"plane\" (a heightmap gives its own heights)");
    }
  }
  if (plane) {
    b.slope_deg = r.number("slope_deg", 0.0, Range{0.0, 60.0, false, true, "deg"});
    b.dip_direction_deg = r.number("dip_direction_deg", 0.0, Range::closed(-360.0, 360.0, "deg"));
    b.origin = r.vec3("origin", Vec3::Zero(), limits::coordinate());
    s.bed_slope_deg = b.slope_deg;
    b.surface = sloped_plane(b.origin, b.slope_deg, b.dip_direction_deg);
    return;
  }
  if (!r.given("file")) r.missing("file");
  const std::filesystem::path f = r.text("file", "");
  b.file = f.is_absolute() ? f : s.base_dir / f;
  b.surface = BedSurface::heightmap(read_height_csv(b.file, r.ptr("file")));
}

void read_material(const ObjectReader& top, Scene& s) {
  if (!top.given("material")) return;
  const ObjectReader r(
      top.at("material"), top.ptr("material"),
      {"youngs_modulus", "poisson_ratio", "restitution", "friction", "rolling_friction"});
  MaterialSpec& m = s.material;
  // Soft rubber (1e5) to diamond (1.2e12); quarry rock is 1e10-1e11.
  m.youngs_modulus =
      r.number("youngs_modulus", m.youngs_modulus, Range::closed(1.0e5, 1.2e12, "Pa"));
  m.poisson_ratio = r.number("poisson_ratio", m.poisson_ratio, Range{-1.0, 0.5, true, true, ""});
  m.restitution = r.number("restitution", m.restitution, Range{0.0, 1.0, true, false, ""});
  m.friction = r.number("friction", m.friction, Range::closed(0.0, 3.0));
  m.rolling_friction = r.number("rolling_friction", m.rolling_friction, Range::closed(0.0, 1.0));
}

void read_contact(const ObjectReader& top, Scene& s) {
  dem::DemSpec& d = s.contact.dem;
  const MaterialSpec& m = s.material;
  d.stone = {m.youngs_modulus, m.poisson_ratio};
  d.bed_material = d.wall_material = d.stone;  // bed and walls of the same rock
  std::string rolling = "epsd";
  double rolling_damping = 0.5;
  bool limit_force = false, limit_total = false, sleep = true;
  if (top.given("contact")) {
    const ObjectReader r(
        top.at("contact"), top.ptr("contact"),
        {"model", "rolling", "rolling_damping", "limit_force", "limit_total", "sleep"});
    const std::string model = r.choice("model", "auto", {"auto", "none", "hertz_mindlin"});
    s.contact.enabled = model != "none";
    s.contact.automatic = model == "auto";
    sleep = r.boolean("sleep", sleep);
    if (r.given("sleep")) s.given_settings.push_back(r.ptr("sleep"));
    rolling = r.choice("rolling", rolling, {"epsd", "cdt", "none"});
    rolling_damping = r.number("rolling_damping", rolling_damping, Range::closed(0.0, 10.0));
    limit_force = r.boolean("limit_force", limit_force);
    limit_total = r.boolean("limit_total", limit_total);
  }
  dem::ContactSpec c;
  c.restitution = m.restitution;
  c.friction = m.friction;
  c.limit_force = limit_force;
  c.limit_total = limit_total;
  // Rolling resistance also resists spin about the contact normal (LIGGGHTS `torsionTorque on`):
  // without it a stone spinning about the bed normal never comes to rest.
  // Rock does not roll like a sphere: it has to tip over an edge, whichever of the surface's
  // rolling friction and its shape's pivot (dem::shape_rolling_resistance) is larger holds it.
  // Spheres keep the material's value.
  const double mu_r = s.stones.rock ? std::max(m.rolling_friction,
                                               dem::shape_rolling_resistance(s.stones.sphericity))
                                    : m.rolling_friction;
  if (rolling == "epsd") c.rolling = dem::RollingEpsd{mu_r, rolling_damping, true};
  if (rolling == "cdt") c.rolling = dem::RollingCdt{mu_r, true};
  d.stone_stone = d.stone_wall = c;
  d.stone_bed = c;
  if (s.bed.friction >= 0.0) d.stone_bed.friction = s.bed.friction;
  // The domain's sides are open (stones exit); the bed is the scene's plane or heightmap.
  if (s.bed.surface.is_plane()) {
    d.bed = dem::BedPlane{s.bed.surface.plane_point(), s.bed.surface.plane_normal()};
  } else {
    d.bed.reset();
    d.bed_surface = std::make_shared<const BedSurface>(s.bed.surface);
  }
  d.sleep.enabled = sleep;  // rest speeds per stone come from the run loop
}

void read_domain(const ObjectReader& top, Scene& s) {
  // Default: generous around the release point, so that drift is rarely cut off.
  const Vec3 c = s.release.preset == Preset::explicit_list && !s.release.stones.empty()
                     ? s.release.stones.front().position
                     : s.release.position;
  s.domain = {c.x() - 50.0, c.x() + 200.0, c.y() - 100.0, c.y() + 100.0};
  if (const HeightGrid* g = s.bed.surface.grid()) s.domain = {g->x0, g->x1(), g->y0, g->y1()};
  if (!top.given("domain")) return;
  const ObjectReader r(top.at("domain"), top.ptr("domain"), {"x", "y"});
  const auto x = r.interval("x", {s.domain.x0, s.domain.x1});
  const auto y = r.interval("y", {s.domain.y0, s.domain.y1});
  s.domain = {x.first, x.second, y.first, y.second};
}

void read_design(const ObjectReader& top, Scene& s) {
  if (!top.given("design")) return;
  s.design.given = true;
  const ObjectReader r(top.at("design"), top.ptr("design"),
                       {"area", "thickness", "porosity", "map_cell_size"});
  s.design.thickness = r.number("thickness", 0.0, Range{0.0, 100.0, true, true, "m"});
  s.design.porosity = r.number("porosity", 0.4, Range{0.0, 0.9, false, true, ""});
  s.design.map_cell_size = r.number("map_cell_size", 0.0, Range{0.0, 100.0, false, false, "m"});
  schema_hint(r.ptr("area"), point_list_schema(3, "a polygon of [x, y] points [m]"));
  if (!r.given("area")) return;
  const Json& a = r.at("area");
  const std::string ptr = r.ptr("area");
  if (!a.is_array() || a.size() < 3) {
    throw InputError(ptr, a.dump(), "a polygon: an array of at least 3 [x, y] points in metres");
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string pi = ptr + "/" + std::to_string(i);
    if (!a[i].is_array() || a[i].size() != 2 || !a[i][0].is_number() || !a[i][1].is_number()) {
      throw InputError(pi, a[i].dump(), "a point [x, y] of two numbers in metres");
    }
    // Checked here, not by read_number: its schema report would add a looser alternative for
    // the points beside the polygon hint above.
    const auto coordinate = [](const Json& v, const std::string& at) {
      if (!limits::coordinate().contains(v.get<double>()))
        throw InputError(at, render(v), limits::coordinate().describe());
      return v.get<double>();
    };
    const double x = coordinate(a[i][0], pi + "/0");
    const double y = coordinate(a[i][1], pi + "/1");
    s.design.area.push_back({x, y});
  }
  // Shoelace area: a polygon folded flat (collinear points) has none to land in.
  double twice_area = 0.0;
  for (std::size_t i = 0; i < s.design.area.size(); ++i) {
    const auto& p = s.design.area[i];
    const auto& q = s.design.area[(i + 1) % s.design.area.size()];
    twice_area += p[0] * q[1] - q[0] * p[1];
  }
  if (std::abs(twice_area) < 1e-6) {
    throw InputError(ptr, a.dump(),
                     "a polygon enclosing a non-zero area (points not all on a line)");
  }
}

}  // namespace riprap::scene

// The "release" section and the checks across sections.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/error.hpp"
#include "scene/sections.hpp"

namespace riprap::scene {

namespace {

coupling::StoneInit read_explicit_stone(const Json& j, const std::string& ptr, const Scene& s,
                                        std::int64_t id) {
  const ObjectReader r(
      j, ptr,
      {"position", "velocity", "angular_velocity", "diameter", "density", "release_time", "class"});
  coupling::StoneInit st;
  st.id = id;
  st.position = r.vec3("position", limits::coordinate());
  st.velocity = r.vec3("velocity", Vec3::Zero(), limits::velocity());
  st.angular_velocity = r.vec3("angular_velocity", Vec3::Zero(), limits::spin());
  st.diameter = r.number("diameter", limits::diameter());
  st.density = r.number("density", s.stones.density, limits::stone_density());
  st.release_time = r.number("release_time", 0.0, limits::time());
  st.cls = r.integer("class", -1, 0, 1000);
  return st;
}

// Explicit stones without a "class" are grouped by (diameter, density).
void assign_explicit_classes(std::vector<coupling::StoneInit>& stones) {
  std::vector<std::pair<double, double>> keys;
  for (const auto& st : stones) {
    if (st.cls >= 0) continue;
    const std::pair<double, double> k{st.diameter, st.density};
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  }
  std::sort(keys.begin(), keys.end());
  int first_free = 0;
  for (const auto& st : stones) first_free = std::max(first_free, st.cls + 1);
  for (auto& st : stones) {
    if (st.cls >= 0) continue;
    const auto it = std::find(keys.begin(), keys.end(), std::pair{st.diameter, st.density});
    st.cls = first_free + static_cast<int>(it - keys.begin());
  }
}

}  // namespace

namespace {

// Which preset reads which key; any other use is an error naming the key.
struct KeyUse {
  const char* key;
  std::vector<Preset> presets;
};
const std::vector<KeyUse>& key_uses() {
  using P = Preset;
  static const std::vector<KeyUse> uses = {
      {"position", {P::point, P::bag, P::grab, P::side_dump, P::barge}},
      {"velocity", {P::point, P::bag, P::grab}},
      {"start_time", {P::point, P::bag, P::grab, P::side_dump, P::barge}},
      {"interval", {P::point}},
      {"order", {P::point}},
      {"solid_fraction", {P::bag}},
      {"capacity", {P::grab}},
      {"porosity", {P::grab, P::barge}},
      {"opening_time", {P::grab, P::barge}},
      {"hold_length", {P::barge}},
      {"hold_width", {P::barge}},
      {"hold_height", {P::barge}},
      {"load_mass", {P::barge}},
      {"load_volume", {P::barge}},
      {"draft", {P::barge}},
      {"heading_deg", {P::side_dump, P::barge}},
      {"side", {P::side_dump}},
      {"edge_length", {P::side_dump}},
      {"push_speed", {P::side_dump}},
      {"vessel_speed", {P::side_dump, P::barge}},
      {"duration", {P::side_dump}},
      {"stones", {P::explicit_list}}};
  return uses;
}

const char* preset_name(Preset p) {
  switch (p) {
    case Preset::point:
      return "point";
    case Preset::bag:
      return "bag";
    case Preset::grab:
      return "grab";
    case Preset::side_dump:
      return "side_dump";
    case Preset::barge:
      return "barge";
    case Preset::explicit_list:
      return "explicit";
  }
  return "?";
}

void check_key_uses(const ObjectReader& r, Preset preset) {
  for (const KeyUse& u : key_uses()) {
    if (!r.given(u.key)) continue;
    if (std::find(u.presets.begin(), u.presets.end(), preset) != u.presets.end()) continue;
    std::string with;
    for (Preset p : u.presets)
      with += (with.empty() ? "\"" : ", \"") + std::string(preset_name(p)) + "\"";
    throw InputError(r.ptr(u.key), render(r.at(u.key)),
                     std::string("not with \"") + preset_name(preset) + "\"; only with " + with);
  }
}

}  // namespace

double barge_load_volume(const Scene& s, double mass) {
  double rho = 0.0, n = 0.0;  // volume-weighted rock density of the gradation
  for (const auto& c : s.stones.classes) {
    rho += c.count * c.density * sphere_volume(c.diameter);
    n += c.count * sphere_volume(c.diameter);
  }
  if (s.stones.continuous()) {
    rho = s.stones.gradation.density;
    n = 1.0;
  }
  if (n <= 0.0) throw InputError("/stones/gradation", "missing", "a gradation table for the load");
  return mass / (rho / n) / (1.0 - s.release.porosity);
}

namespace {

// Barge: "position" is the hold's plan centre [x, y]; the doors are at z = depth - draft.
void read_barge(const ObjectReader& r, Scene& s) {
  ReleaseSpec& rel = s.release;
  if (!r.given("position")) r.missing("position");
  const Json& p = r.at("position");
  if (!p.is_array() || p.size() != 2) {
    throw InputError(r.ptr("position"), render(p), "[x, y]: the hold's plan centre [m]");
  }
  const double x = read_number(p[0], r.ptr("position") + "/0", limits::coordinate());
  const double y = read_number(p[1], r.ptr("position") + "/1", limits::coordinate());
  rel.hold_length = r.number("hold_length", rel.hold_length, Range{0.0, 200.0, true, false, "m"});
  rel.hold_width = r.number("hold_width", rel.hold_width, Range{0.0, 50.0, true, false, "m"});
  rel.hold_height = r.number("hold_height", rel.hold_height, Range{0.0, 20.0, true, false, "m"});
  const double depth = s.water.present ? s.water.depth : 0.0;
  rel.draft = r.number("draft", rel.draft, Range{0.0, 30.0, true, false, "m"});
  if (s.water.present && rel.draft >= depth) {
    throw InputError(r.ptr("draft"), fmt::format("{:g} m", rel.draft),
                     fmt::format("a draft below the depth ({:g} m): the barge must float", depth));
  }
  rel.position = Vec3(x, y, depth - rel.draft);
  if (r.given("load_mass") == r.given("load_volume")) {
    throw InputError(r.ptr("load_mass"), r.given("load_mass") ? "both given" : "missing",
                     "exactly one of \"load_mass\" [kg] or \"load_volume\" (bulk) [m^3]");
  }
  if (r.given("load_volume")) {
    rel.load_volume = r.number("load_volume", Range::positive("m^3"));
  } else {
    rel.load_volume = barge_load_volume(s, r.number("load_mass", Range::positive("kg")));
  }
  const double hold = rel.hold_length * rel.hold_width * rel.hold_height;
  if (rel.load_volume > hold) {
    throw InputError(r.ptr(r.given("load_volume") ? "load_volume" : "load_mass"),
                     fmt::format("{:.4g} m^3 of bulk rock", rel.load_volume),
                     fmt::format("a load that fits the hold ({:g} x {:g} x {:g} m = {:.4g} m^3)",
                                 rel.hold_length, rel.hold_width, rel.hold_height, hold));
  }
}

// A continuous gradation needs an amount (total mass or count), except for the grab and the
// barge, whose capacity / load sets it.
void check_curve_amount(const Scene& s, const std::string& preset) {
  if (!s.stones.continuous()) return;
  const GradationSpec& g = s.stones.gradation;
  const bool loaded = s.release.preset == Preset::grab || s.release.preset == Preset::barge;
  const bool given = g.total_mass > 0.0 || g.count > 0;
  if (loaded && given) {
    throw InputError(g.count > 0 ? "/stones/gradation/count" : "/stones/gradation/total_mass",
                     g.count > 0 ? std::to_string(g.count) : fmt::format("{:g} kg", g.total_mass),
                     "no amount with the \"" + preset + "\" preset: its " +
                         (s.release.preset == Preset::grab ? "capacity" : "load") +
                         " sets how much rock is dumped");
  }
  if (!loaded && !given) {
    throw InputError("/stones/gradation/total_mass", "missing",
                     "a \"total_mass\" [kg] or a \"count\" of stones to sample from the grading "
                     "curve for the \"" +
                         preset + "\" preset");
  }
}

void read_explicit(const ObjectReader& r, Scene& s) {
  if (!r.given("stones")) r.missing("stones");
  const Json& list = r.at("stones");
  if (!list.is_array() || list.empty()) {
    throw InputError(r.ptr("stones"), render(list), "a non-empty array of stones");
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    s.release.stones.push_back(read_explicit_stone(
        list[i], r.ptr("stones") + "/" + std::to_string(i), s, static_cast<std::int64_t>(i)));
  }
  assign_explicit_classes(s.release.stones);
}

}  // namespace

void read_release(const ObjectReader& top, Scene& s) {
  if (!top.given("release")) top.missing("release");
  std::vector<std::string> keys = {"preset"};
  for (const KeyUse& u : key_uses()) keys.emplace_back(u.key);
  const ObjectReader r(top.at("release"), top.ptr("release"), keys);
  ReleaseSpec& rel = s.release;
  const std::string preset =
      r.choice("preset", "point", {"point", "bag", "grab", "side_dump", "barge", "explicit"});
  rel.preset = preset == "grab"        ? Preset::grab
               : preset == "barge"     ? Preset::barge
               : preset == "bag"       ? Preset::bag
               : preset == "side_dump" ? Preset::side_dump
               : preset == "explicit"  ? Preset::explicit_list
                                       : Preset::point;
  check_key_uses(r, rel.preset);
  if (rel.preset == Preset::explicit_list) return read_explicit(r, s);
  // Keys of other presets were refused above, so each is read once here with its default.
  rel.porosity = r.number("porosity", 0.4, Range{0.0, 0.9, true, true, ""});
  rel.opening_time = r.number("opening_time", 1.0, Range{0.0, 600.0, true, false, "s"});
  if (rel.preset == Preset::barge) {
    read_barge(r, s);
  } else {
    rel.position = r.vec3("position", limits::coordinate());
  }
  rel.velocity = r.vec3("velocity", Vec3::Zero(), limits::velocity());
  rel.start_time = r.number("start_time", 0.0, limits::time());
  rel.interval = r.number("interval", -1.0, Range::closed(0.0, 3600.0, "s"));
  const std::string order = r.choice("order", "random", {"random", "coarse_first", "fine_first"});
  rel.order = order == "coarse_first" ? ReleaseOrder::coarse_first
              : order == "fine_first" ? ReleaseOrder::fine_first
                                      : ReleaseOrder::random;
  rel.solid_fraction = r.number("solid_fraction", 0.35, Range{0.0, 0.4, true, false, ""});
  if (rel.preset == Preset::grab)
    rel.capacity = r.number("capacity", Range{0.0, 1000.0, true, false, "m^3"});
  rel.heading_deg = r.number("heading_deg", 0.0, Range::closed(-360.0, 360.0, "deg"));
  rel.starboard = r.choice("side", "starboard", {"starboard", "port"}) == "starboard";
  rel.edge_length = r.number("edge_length", 10.0, Range{0.0, 500.0, true, false, "m"});
  rel.push_speed = r.number("push_speed", 0.5, Range{0.0, 20.0, true, false, "m/s"});
  rel.vessel_speed = r.number("vessel_speed", 0.0, Range::closed(0.0, 20.0, "m/s"));
  rel.duration = r.number("duration", 30.0, Range{0.0, 3600.0, true, false, "s"});
  if (s.stones.classes.empty() && !s.stones.continuous()) {
    throw InputError(top.ptr("stones") + "/gradation", "missing",
                     "a gradation: the \"" + preset + "\" preset needs stone sizes");
  }
  check_curve_amount(s, preset);
}

namespace {

// d_ptr / rho_ptr: the keys that set the diameter and the density (the deepest at fault).
void check_size(const Scene& s, const std::string& d_ptr, const std::string& rho_ptr, double d,
                double rho) {
  if (s.water.present && d >= s.water.depth) {
    throw InputError(d_ptr, fmt::format("diameter {:g} m", d),
                     fmt::format("stones smaller than the depth ({:g} m)", s.water.depth));
  }
  if (s.water.present && rho <= s.water.density) {
    throw InputError(
        rho_ptr, fmt::format("density {:g} kg/m^3", rho),
        fmt::format("stones denser than the water ({:g} kg/m^3): they must sink", s.water.density));
  }
}

void check_place(const Scene& s, const std::string& ptr, const Vec3& x, double r) {
  if (s.bed.surface.nearest(x).distance - r <= 0.0) {
    const double zb = s.bed.surface.height(x.x(), x.y());
    throw InputError(ptr, fmt::format("z = {:g} m", x.z()),
                     fmt::format("a stone above the bed: z > bed {:g} m + radius {:g} m", zb, r));
  }
  if (s.water.present && x.z() > s.water.depth + 100.0) {
    throw InputError(ptr, fmt::format("z = {:g} m", x.z()),
                     fmt::format("a release at most 100 m above the surface (z <= {:g} m)",
                                 s.water.depth + 100.0));
  }
  if (!s.domain.contains(x)) {
    throw InputError(ptr, fmt::format("[{:g}, {:g}]", x.x(), x.y()),
                     fmt::format("a point inside the domain x in [{:g}, {:g}], y in [{:g}, {:g}]",
                                 s.domain.x0, s.domain.x1, s.domain.y0, s.domain.y1));
  }
}

}  // namespace

void cross_check(const ObjectReader& top, const Scene& s) {
  const std::string rel = top.ptr("release");
  if (s.water.present && !(s.gravity.z() < 0.0)) {
    throw InputError(top.ptr("gravity"), fmt::format("z = {:g}", s.gravity.z()),
                     "a negative z component with water: stones must sink toward the bed");
  }
  if (s.time.auto_end && !(s.gravity.z() < 0.0)) {
    throw InputError(top.ptr("time") + "/end", "\"auto\"",
                     "a fixed end time when gravity does not point at the bed");
  }
  // Every frame is kept (summary, results.h5, VTK): bound their number, not only the rate.
  constexpr double kMaxFrames = 1.0e6;
  if (!s.time.auto_end && s.output.frames_per_second * s.time.end > kMaxFrames) {
    throw InputError(
        top.ptr("output") + "/frames_per_second",
        fmt::format("{:g} frames per second for {:g} s", s.output.frames_per_second, s.time.end),
        fmt::format("at most {:g} frames in all (frames_per_second x time.end)", kMaxFrames));
  }
  // A density not given in a stone or class comes from /stones/density.
  const Json* stones = top.given("stones") ? &top.at("stones") : nullptr;
  const auto density_ptr = [&](const Json& j, const std::string& ptr) {
    return j.contains("density") ? ptr + "/density" : top.ptr("stones") + "/density";
  };
  if (s.release.preset == Preset::explicit_list) {
    const Json& list = top.at("release").at("stones");
    for (std::size_t i = 0; i < s.release.stones.size(); ++i) {
      const auto& st = s.release.stones[i];
      const std::string ptr = rel + "/stones/" + std::to_string(i);
      check_size(s, ptr + "/diameter", density_ptr(list[i], ptr), st.diameter, st.density);
      check_place(s, ptr + "/position", st.position, 0.5 * st.diameter);
    }
    return;
  }
  double d_max = 0.0;
  const std::string grad = top.ptr("stones") + "/gradation";
  if (s.stones.continuous()) {
    d_max = s.stones.gradation.curve.d_max();
    const GradationKind k = s.stones.gradation.kind;
    const std::string d_ptr = k == GradationKind::curve           ? grad + "/d85"
                              : k == GradationKind::rosin_rammler ? grad + "/rosin_rammler/m50"
                                                                  : grad + "/class";
    check_size(s, d_ptr, top.ptr("stones") + "/density", d_max, s.stones.gradation.density);
  }
  for (std::size_t i = 0; i < s.stones.classes.size(); ++i) {
    const auto& c = s.stones.classes[i];
    d_max = std::max(d_max, c.diameter);
    const std::string ptr = grad + "/table/" + std::to_string(i);
    const Json& cj = stones->at("gradation").at("table").at(i);
    check_size(s, ptr + (cj.contains("mass") ? "/mass" : "/diameter"), density_ptr(cj, ptr),
               c.diameter, c.density);
  }
  check_place(s, rel + "/position", s.release.position, 0.5 * d_max);
}

}  // namespace riprap::scene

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
  st.position = r.vec3("position");
  st.velocity = r.vec3("velocity", Vec3::Zero());
  st.angular_velocity = r.vec3("angular_velocity", Vec3::Zero());
  st.diameter = r.number("diameter", Range::positive("m"));
  st.density = r.number("density", s.stones.density, Range::positive("kg/m^3"));
  st.release_time = r.number("release_time", 0.0, Range::non_negative("s"));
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

void read_release(const ObjectReader& top, Scene& s) {
  if (!top.given("release")) top.missing("release");
  const ObjectReader r(top.at("release"), top.ptr("release"),
                       {"preset", "position", "velocity", "start_time", "interval", "order",
                        "solid_fraction", "capacity", "porosity", "opening_time", "stones"});
  ReleaseSpec& rel = s.release;
  const std::string preset = r.text("preset", "point");
  if (preset == "barge" || preset == "side_dump") {
    throw InputError(r.ptr("preset"), "\"" + preset + "\"",
                     "\"point\", \"bag\", \"grab\" or \"explicit\" in this version (the vessel "
                     "presets barge and side_dump come with the presets work)");
  }
  r.choice("preset", "point", {"point", "bag", "grab", "explicit"});
  rel.preset = preset == "grab"       ? Preset::grab
               : preset == "bag"      ? Preset::bag
               : preset == "explicit" ? Preset::explicit_list
                                      : Preset::point;
  const bool listed = rel.preset == Preset::explicit_list;
  for (const char* k :
       {"position", "velocity", "start_time", "interval", "order", "solid_fraction"}) {
    if (listed && r.given(k)) {
      throw InputError(r.ptr(k), render(r.at(k)),
                       "not with \"explicit\": each stone gives its own");
    }
  }
  if (!listed && r.given("stones")) {
    throw InputError(r.ptr("stones"), "a stone list", "only with \"preset\": \"explicit\"");
  }
  if (listed) {
    if (!r.given("stones")) r.missing("stones");
    const Json& list = r.at("stones");
    if (!list.is_array() || list.empty()) {
      throw InputError(r.ptr("stones"), render(list), "a non-empty array of stones");
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      rel.stones.push_back(read_explicit_stone(list[i], r.ptr("stones") + "/" + std::to_string(i),
                                               s, static_cast<std::int64_t>(i)));
    }
    assign_explicit_classes(rel.stones);
    return;
  }
  rel.position = r.vec3("position");
  rel.velocity = r.vec3("velocity", Vec3::Zero());
  rel.start_time = r.number("start_time", 0.0, Range::non_negative("s"));
  rel.interval = r.number("interval", -1.0, Range::non_negative("s"));
  const std::string order = r.choice("order", "random", {"random", "coarse_first", "fine_first"});
  rel.order = order == "coarse_first" ? ReleaseOrder::coarse_first
              : order == "fine_first" ? ReleaseOrder::fine_first
                                      : ReleaseOrder::random;
  rel.solid_fraction = r.number("solid_fraction", 0.35, Range{0.0, 0.4, true, false, ""});
  const bool grab = rel.preset == Preset::grab;
  for (const char* k : {"capacity", "porosity", "opening_time"}) {
    if (!grab && r.given(k))
      throw InputError(r.ptr(k), render(r.at(k)), "only with \"preset\": \"grab\"");
  }
  if (grab) {
    rel.capacity = r.number("capacity", Range::positive("m^3"));
    rel.porosity = r.number("porosity", 0.4, Range{0.0, 0.9, true, true, ""});
    rel.opening_time = r.number("opening_time", 1.0, Range{0.0, 600.0, true, false, "s"});
    for (const char* k : {"interval", "order", "solid_fraction"}) {
      if (r.given(k)) throw InputError(r.ptr(k), render(r.at(k)), "not with \"grab\"");
    }
  }
  if (rel.preset == Preset::bag && r.given("interval")) {
    throw InputError(r.ptr("interval"), render(r.at("interval")),
                     "not with \"bag\" (all stones leave at once)");
  }
  if (s.stones.classes.empty()) {
    throw InputError(top.ptr("stones") + "/gradation", "missing",
                     "a gradation table: the \"" + preset + "\" preset needs stone sizes");
  }
}

namespace {

void check_size(const Scene& s, const std::string& ptr, double d, double rho) {
  if (s.water.present && d >= s.water.depth) {
    throw InputError(ptr, fmt::format("diameter {:g} m", d),
                     fmt::format("stones smaller than the depth ({:g} m)", s.water.depth));
  }
  if (s.water.present && rho <= s.water.density) {
    throw InputError(
        ptr, fmt::format("density {:g} kg/m^3", rho),
        fmt::format("stones denser than the water ({:g} kg/m^3): they must sink", s.water.density));
  }
}

void check_place(const Scene& s, const std::string& ptr, const Vec3& x, double r) {
  if (x.z() - r <= 0.0) {
    throw InputError(ptr, fmt::format("z = {:g} m", x.z()),
                     fmt::format("a stone above the bed: z > radius = {:g} m", r));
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
  if (s.release.preset == Preset::explicit_list) {
    for (std::size_t i = 0; i < s.release.stones.size(); ++i) {
      const auto& st = s.release.stones[i];
      const std::string ptr = rel + "/stones/" + std::to_string(i);
      check_size(s, ptr, st.diameter, st.density);
      check_place(s, ptr, st.position, 0.5 * st.diameter);
    }
    return;
  }
  double d_max = 0.0;
  for (std::size_t i = 0; i < s.stones.classes.size(); ++i) {
    const auto& c = s.stones.classes[i];
    d_max = std::max(d_max, c.diameter);
    check_size(s, top.ptr("stones") + "/gradation/table/" + std::to_string(i), c.diameter,
               c.density);
  }
  check_place(s, rel + "/position", s.release.position, 0.5 * d_max);
}

}  // namespace riprap::scene

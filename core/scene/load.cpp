// Scene file -> Scene structs, with every key checked (SPEC.md "Scene file: the core keys").
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "common/error.hpp"
#include "scene/json_reader.hpp"
#include "scene/overrides.hpp"
#include "scene/scene.hpp"
#include "scene/sections.hpp"

namespace riprap::scene {

namespace {

void read_top(const ObjectReader& r, Scene& s) {
  s.name = r.text("name", s.name);
  s.description = r.text("description", "");
  schema_hint(r.ptr("seed"), {{"type", "integer"}, {"minimum", 0}});
  if (r.given("seed")) {
    const Json& v = r.at("seed");
    if (!v.is_number_integer() || v.get<std::int64_t>() < 0) {
      throw InputError(r.ptr("seed"), render(v), "a non-negative integer");
    }
    s.seed = v.get<std::uint64_t>();
  }
  s.gravity =
      r.vec3("gravity", s.gravity, Range::closed(-limits::kGravity, limits::kGravity, "m/s^2"));
  if (!s.gravity.allFinite()) throw InputError(r.ptr("gravity"), "non-finite", "finite numbers");
}

void read_water(const ObjectReader& top, Scene& s) {
  if (!top.has("water")) top.missing("water");
  if (top.at("water").is_null()) {
    s.water.present = false;
    return;
  }
  const ObjectReader r(top.at("water"), top.ptr("water"),
                       {"depth", "density", "kinematic_viscosity"});
  s.water.depth = r.number("depth", Range{0.0, limits::kDepth, true, false, "m"});
  // Fresh water (1000) to saturated brine (about 1200); viscosity from hot water (0.3e-6)
  // to a thick slurry.
  s.water.density = r.number("density", 1000.0, Range::closed(900.0, 1300.0, "kg/m^3"));
  s.water.viscosity =
      r.number("kinematic_viscosity", 1.0e-6, Range::closed(1.0e-7, 1.0e-3, "m^2/s"));
}

// The default drag follows the stones' shape (scene.hpp FluidSpec).
void default_drag(Scene& s) {
  if (s.stones.rock) {
    s.fluid.drag = coupling::Ganser{s.stones.sphericity};
  } else {
    s.fluid.drag = coupling::SchillerNaumann{};
  }
}

void read_fluid(const ObjectReader& top, Scene& s) {
  default_drag(s);
  if (!top.given("fluid")) return;
  const ObjectReader r(top.at("fluid"), top.ptr("fluid"),
                       {"coupling", "drag", "added_mass", "cell_size", "mapping", "kernel_width",
                        "model", "slip_correction", "alpha_min", "dt_max"});
  const std::string c = r.choice("coupling", "auto", {"auto", "one_way", "two_way"});
  s.fluid.coupling = c == "one_way"   ? coupling::CouplingRequest::one_way
                     : c == "two_way" ? coupling::CouplingRequest::two_way
                                      : coupling::CouplingRequest::automatic;
  if (r.given("drag")) {
    const std::string drag = r.choice("drag", "schiller_naumann", coupling::drag_names());
    coupling::make_drag_law(drag, s.stones.sphericity, s.fluid.drag);
    s.fluid.drag_given = true;
  }
  s.fluid.added_mass = r.number("added_mass", 0.5, Range::closed(0.0, 2.0));
  schema_alternative(r.ptr("cell_size"), {{"const", "auto"}});
  if (r.given("cell_size")) {
    const Json& v = r.at("cell_size");
    if (v.is_string()) {
      if (v.get<std::string>() != "auto")
        throw InputError(r.ptr("cell_size"), v.dump(), "\"auto\" or a cell size in metres > 0");
      s.fluid.cell_size = 0.0;
    } else {
      s.fluid.cell_size = read_number(v, r.ptr("cell_size"), Range::positive("m"));
    }
  }
  s.fluid.mapping = r.choice("mapping", "kernel", {"kernel", "centre"}) == "centre"
                        ? coupling::MapMode::centre
                        : coupling::MapMode::kernel;
  s.fluid.kernel_width = r.number("kernel_width", 1.0, Range::closed(0.25, 4.0));
  s.fluid.model =
      r.choice("model", "A", {"A", "B"}) == "B" ? fluid::CouplingModel::B : fluid::CouplingModel::A;
  s.fluid.slip_correction = r.choice("slip_correction", "none", {"none", "oseen"}) == "oseen"
                                ? coupling::SlipCorrection::oseen
                                : coupling::SlipCorrection::none;
  s.fluid.alpha_min = r.number("alpha_min", 0.1, Range::closed(0.01, 0.9));
  s.fluid.dt_max = r.number("dt_max", 0.025, Range::closed(1e-4, 0.1));
  for (const char* k : {"dt_max", "mapping", "slip_correction"})
    if (r.given(k)) s.given_settings.push_back(r.ptr(k));
}

void read_time(const ObjectReader& top, Scene& s) {
  if (!top.given("time")) return;
  const ObjectReader r(
      top.at("time"), top.ptr("time"),
      {"end", "relaxation_fraction", "max_step", "outer_step", "dem_step", "dem_load_tolerance"});
  // 0 = automatic; a fixed step above the Rayleigh time of the smallest stone is refused when
  // the stones are made (dem::make_dem_model), below 1 ns it could never finish.
  s.contact.dem.time.dem_step = r.number("dem_step", 0.0, Range::closed(0.0, 1.0, "s"));
  if (s.contact.dem.time.dem_step > 0.0 && s.contact.dem.time.dem_step < 1e-9) {
    throw InputError(r.ptr("dem_step"), render(r.at("dem_step")),
                     "0 (automatic) or a step in [1e-09, 1] [s]");
  }
  s.contact.dem.time.load_tolerance =
      r.number("dem_load_tolerance", s.contact.dem.time.load_tolerance, Range::closed(0.0, 0.5));
  schema_alternative(r.ptr("end"), {{"const", "auto"}});
  if (r.given("end")) {
    const Json& v = r.at("end");
    if (v.is_string() && v.get<std::string>() == "auto") {
      s.time.auto_end = true;
    } else if (v.is_number()) {
      s.time.end = read_number(v, r.ptr("end"), Range{0.0, 1e6, true, false, "s"});
      s.time.auto_end = false;
    } else {
      throw InputError(r.ptr("end"), render(v), "\"auto\" or a number of seconds in (0, 1e6]");
    }
  }
  s.time.relaxation_fraction =
      r.number("relaxation_fraction", s.time.relaxation_fraction, Range{0.0, 0.5, true, false, ""});
  s.time.max_step = r.number("max_step", s.time.max_step, Range{0.0, 1.0, true, false, "s"});
  s.time.outer_step = r.number("outer_step", s.time.outer_step, Range{0.0, 1.0, true, false, "s"});
  for (const char* k : {"dem_load_tolerance", "relaxation_fraction", "outer_step"})
    if (r.given(k)) s.given_settings.push_back(r.ptr(k));
}

void read_output(const ObjectReader& top, Scene& s) {
  if (!top.given("output")) return;
  const ObjectReader r(top.at("output"), top.ptr("output"),
                       {"frames_per_second", "vtk", "hdf5", "report"});
  s.output.frames_per_second = r.number("frames_per_second", s.output.frames_per_second,
                                        Range{0.0, 1000.0, true, false, "1/s"});
  s.output.vtk = r.boolean("vtk", s.output.vtk);
  s.output.hdf5 = r.boolean("hdf5", s.output.hdf5);
  s.output.report = r.boolean("report", s.output.report);
}

Scene parse(const Json& j, const std::filesystem::path& base_dir) {
  const ObjectReader top(j, "",
                         {"name", "description", "seed", "gravity", "water", "current", "domain",
                          "bed", "material", "stones", "release", "fluid", "contact", "time",
                          "output", "check", "design", "campaign", "uncertainty"});
  // "check": what the sample tests assert (tests/regression/samples_test.cpp); not read here.
  schema_hint(top.ptr("check"), {{"type", "object"}});
  Scene s;
  s.base_dir = base_dir;
  read_top(top, s);
  read_water(top, s);
  read_stones(top, s);  // before fluid: shape-aware drag laws take the sphericity
  read_current(top, s);
  read_fluid(top, s);
  read_bed(top, s);
  read_material(top, s);
  // Contact-mode loads are refreshed when the slip changes by 1 % (dem::StepSpec).
  s.contact.dem.time.load_tolerance = 0.01;
  read_time(top, s);
  read_contact(top, s);  // after material and time
  read_output(top, s);
  read_release(top, s);  // needs stones and water
  read_domain(top, s);   // default extent follows the release point
  read_design(top, s);
  read_uncertainty(top, s);  // after release (explicit stones have no release point)
  cross_check(top, s);
  read_campaign(top, s);  // after the checks of the release it repeats
  s.resolved_json = j.dump(2);
  return s;
}

}  // namespace

Scene load_scene_text(const std::string& text, const std::vector<std::string>& overrides,
                      const std::filesystem::path& base_dir) {
  check_nesting(text, "/");  // before the recursive parts of nlohmann-json see it
  Json j;
  try {
    j = Json::parse(text, nullptr, /*allow_exceptions=*/true, /*ignore_comments=*/true);
  } catch (const Json::parse_error& e) {
    throw InputError("/", fmt::format("invalid JSON (byte {})", e.byte),
                     std::string("well-formed JSON with optional // comments: ") + e.what());
  } catch (const Json::exception& e) {  // e.g. out_of_range 406: a number beyond double (1e400)
    throw InputError("/", "invalid JSON", std::string("numbers within double range: ") + e.what());
  }
  for (const auto& o : overrides) apply_override(j, o);
  try {  // strings are parsed as bytes; writing the scene back (resolved_json, messages) needs
         // UTF-8
    (void)j.dump();
  } catch (const Json::type_error& e) {
    throw InputError("/", "a string that is not UTF-8", std::string("UTF-8 text: ") + e.what());
  }
  return parse(j, base_dir);
}

Scene load_scene_file(const std::filesystem::path& path,
                      const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw InputError("/", path.string(), "a readable scene file");
  std::stringstream ss;
  ss << in.rdbuf();
  return load_scene_text(ss.str(), overrides,
                         path.parent_path().empty() ? "." : path.parent_path());
}

}  // namespace riprap::scene

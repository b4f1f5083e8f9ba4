// /uncertainty: the perturbations of a Monte Carlo ensemble (riprap montecarlo, docs/scene.md
// "uncertainty"). A single run ignores it.
#include "common/error.hpp"
#include "scene/sections.hpp"

namespace riprap::scene {

void read_uncertainty(const ObjectReader& top, Scene& s) {
  if (!top.given("uncertainty")) return;
  const ObjectReader r(
      top.at("uncertainty"), top.ptr("uncertainty"),
      {"members", "position_error", "heading_error_deg", "current_speed", "current_direction_deg"});
  UncertaintySpec& u = s.uncertainty;
  u.members = r.integer("members", u.members, 2, 100000);
  u.position_error = r.number("position_error", 0.0, Range::closed(0.0, 1000.0, "m"));
  u.heading_error_deg = r.number("heading_error_deg", 0.0, Range::closed(0.0, 180.0, "deg"));
  u.current_speed = r.number("current_speed", 0.0, Range::closed(0.0, 5.0, "m/s"));
  u.current_direction_deg =
      r.number("current_direction_deg", 0.0, Range::closed(0.0, 180.0, "deg"));
  if (u.position_error > 0.0 && s.release.preset == Preset::explicit_list) {
    throw InputError(r.ptr("position_error"), render(r.at("position_error")),
                     "0 with \"preset\": \"explicit\" (its stones have no common release point)");
  }
}

}  // namespace riprap::scene

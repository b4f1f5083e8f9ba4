// /current/turbulence: the stochastic dispersion model of the one-way tier
// (coupling/turbulence/statistics.hpp; docs/scene.md "current.turbulence").
#include <fmt/format.h>

#include <algorithm>

#include "common/error.hpp"
#include "scene/sections.hpp"

namespace riprap::scene {

void read_turbulence(const ObjectReader& cur, Scene& s) {
  using coupling::turbulence::TurbulenceModel;
  coupling::turbulence::TurbulenceSpec& t = s.turbulence;
  const std::vector<std::string> names{"none", "nezu_nakagawa", "homogeneous"};
  const std::string key = cur.ptr("turbulence");
  schema_alternative(key, {{"enum", names}});
  const auto model_of = [](const std::string& n) {
    return n == "nezu_nakagawa" ? TurbulenceModel::nezu_nakagawa
           : n == "homogeneous" ? TurbulenceModel::homogeneous
                                : TurbulenceModel::none;
  };
  const std::string allowed =
      "\"none\", \"nezu_nakagawa\" or an object {\"model\": \"nezu_nakagawa\" | \"homogeneous\", "
      "...} (docs/scene.md)";
  if (!cur.given("turbulence")) return;  // the schema probes give the object form
  const Json& j = cur.at("turbulence");
  if (j.is_string()) {
    const std::string n = j.get<std::string>();
    if (std::find(names.begin(), names.end(), n) == names.end()) {
      const std::string near = nearest(n, names);
      throw InputError(key, render(j),
                       (near.empty() ? "" : "did you mean \"" + near + "\"? ") + allowed);
    }
    if (n == "homogeneous") {
      throw InputError(key, render(j),
                       "{\"model\": \"homogeneous\", \"sigma\": [..], \"lagrangian_time\": T}: "
                       "homogeneous turbulence needs its intensities and time scale");
    }
    t.model = model_of(n);
    return;
  }
  if (!j.is_object()) throw InputError(key, render(j), allowed);
  const ObjectReader r(j, key,
                       {"model", "coefficients", "friction_velocity", "sigma", "lagrangian_time",
                        "eulerian_length", "time_step"});
  t.model = model_of(r.choice("model", "nezu_nakagawa", names));
  t.coefficients = r.vec3("coefficients", t.coefficients, Range::closed(0.0, 10.0));
  t.friction_velocity = r.number("friction_velocity", 0.0, Range::closed(0.0, 2.0, "m/s"));
  t.sigma = r.vec3("sigma", Vec3::Zero(), Range::closed(0.0, 5.0, "m/s"));
  t.lagrangian_time = r.number("lagrangian_time", 0.0, Range::closed(0.0, 1.0e4, "s"));
  t.eulerian_length = r.number("eulerian_length", 0.0, Range::closed(0.0, 1.0e4, "m"));
  t.time_step = r.number("time_step", 0.01, Range::closed(1.0e-4, 1.0, "s"));
  const bool homogeneous = t.model == TurbulenceModel::homogeneous;
  for (const char* k : {"coefficients", "friction_velocity"}) {
    if (homogeneous && r.given(k))
      throw InputError(r.ptr(k), render(r.at(k)), "only with \"model\": \"nezu_nakagawa\"");
  }
  for (const char* k : {"sigma", "lagrangian_time", "eulerian_length"}) {
    if (!homogeneous && r.given(k))
      throw InputError(r.ptr(k), render(r.at(k)), "only with \"model\": \"homogeneous\"");
  }
  if (!homogeneous) return;
  if (!r.given("sigma")) r.missing("sigma");
  if (!r.given("lagrangian_time")) r.missing("lagrangian_time");
  // The walk holds its value over a grid step: at most a tenth of the time scale keeps the
  // dispersion within 0.1 % of the continuous process (coupling/turbulence/langevin.hpp).
  if (t.lagrangian_time < 10.0 * t.time_step) {
    throw InputError(r.ptr("lagrangian_time"), fmt::format("{:g}", t.lagrangian_time),
                     fmt::format("at least 10 x time_step = {:g} s", 10.0 * t.time_step));
  }
}

}  // namespace riprap::scene

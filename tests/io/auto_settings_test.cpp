// summary.json run.time_stepping.auto (core/io/auto_settings.hpp): each setting with an
// automatic choice says whether the run took it. A key the scene (or a --set) gives is the
// user's, whatever its value, the default value included; a key it leaves out is automatic.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/auto_settings.hpp"
#include "scene/scene.hpp"

namespace riprap {
namespace {

const char* kScene = R"({"water": {"depth": 10.0},
  "stones": {"gradation": {"table": [{"diameter": 0.3, "count": 20}]}},
  "release": {"preset": "bag", "position": [0, 0, 9.0]}})";

/// automatic flag of `key` in the auto settings of the scene with the override `set` (none if
/// empty).
bool automatic(const std::string& key, const std::string& set) {
  std::vector<std::string> overrides;
  if (!set.empty()) overrides.push_back(set);
  const scene::Scene sc = scene::load_scene_text(kScene, overrides);
  const auto j = io::auto_settings_json(sc, true, true);
  for (const auto& s : j["settings"])
    if (s["key"].get<std::string>() == key) return s["automatic"].get<bool>();
  ADD_FAILURE() << key << " not in " << j.dump(1);
  return false;
}

TEST(AutoSettings, AKeyTheSceneGivesIsNotAutomatic) {
  for (const char* key : {"/fluid/dt_max", "/fluid/mapping", "/fluid/slip_correction",
                          "/time/dem_load_tolerance", "/time/outer_step", "/contact/sleep"})
    EXPECT_TRUE(automatic(key, "")) << key;
  // given at the default value: still the user's choice
  EXPECT_FALSE(automatic("/fluid/dt_max", "fluid.dt_max=0.025"));
  EXPECT_FALSE(automatic("/fluid/mapping", "fluid.mapping=centre"));
  EXPECT_FALSE(automatic("/fluid/slip_correction", "fluid.slip_correction=oseen"));
  EXPECT_FALSE(automatic("/time/dem_load_tolerance", "time.dem_load_tolerance=0.05"));
  EXPECT_FALSE(automatic("/time/outer_step", "time.outer_step=0.02"));
  EXPECT_FALSE(automatic("/contact/sleep", "contact.sleep=true"));
  // one given key leaves the others automatic
  EXPECT_TRUE(automatic("/fluid/mapping", "fluid.dt_max=0.01"));
}

}  // namespace
}  // namespace riprap

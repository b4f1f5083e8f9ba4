// `riprap schema` and `riprap init`: the scene file for editors and first-time users.
#include <cstdio>

#include "app/commands.hpp"
#include "scene/schema.hpp"
#include "scene/starters.hpp"

namespace riprap::app {

int schema_command() {
  const scene::SceneSchema s = scene::scene_schema();
  for (const auto& p : s.untyped) {
    std::fprintf(stderr,
                 "riprap: warning: schema: no probe in core/scene/schema.cpp reaches the reader "
                 "of %s; it is allowed with any value\n",
                 p.c_str());
  }
  std::printf("%s\n", s.schema.dump(2).c_str());
  return 0;
}

int init_command(const std::string& preset) {
  std::fputs(scene::starter_scene(preset).c_str(), stdout);
  return 0;
}

std::vector<std::string> init_presets() {
  return scene::starter_presets();
}

}  // namespace riprap::app

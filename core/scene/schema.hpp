#pragma once
// The JSON Schema (draft 2020-12) of a scene file, for editors (`riprap schema`, docs/scene.md).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace riprap::scene {

struct SceneSchema {
  nlohmann::json schema;
  /// JSON pointers (array elements as "*") of keys that no probe's reader typed: each is
  /// allowed with any value. Empty when scene/schema.cpp's probes reach every reader.
  std::vector<std::string> untyped;
};

/// Runs the scene readers over the probe scenes under a SchemaTrace and joins what they report.
SceneSchema scene_schema();

}  // namespace riprap::scene

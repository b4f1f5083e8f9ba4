#pragma once
// Command-line overrides "--set key.path=value" (SPEC.md): the value is parsed as JSON when it
// is valid JSON (numbers, true/false/null, arrays, objects) and taken as a string otherwise, then
// written at the path before validation, so an override is checked like the file itself.
#include <string>

#include "scene/json_reader.hpp"

namespace riprap::scene {

void apply_override(Json& scene, const std::string& assignment);

}  // namespace riprap::scene

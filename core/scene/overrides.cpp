#include "scene/overrides.hpp"

#include "common/error.hpp"

namespace riprap::scene {

void apply_override(Json& scene, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set", "\"" + assignment + "\"",
                     "key.path=value, e.g. fluid.drag=di_felice");
  }
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  check_nesting(text, "--set " + path);
  Json value = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (value.is_discarded()) value = text;

  Json* node = &scene;
  std::string pointer;
  std::size_t start = 0;
  while (true) {
    const auto dot = path.find('.', start);
    const std::string key =
        path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (key.empty())
      throw InputError("--set", "\"" + assignment + "\"", "a path without empty parts");
    pointer = child_pointer(pointer, key);
    if (node->is_null()) *node = Json::object();
    if (node->is_array()) {
      char* end = nullptr;
      const unsigned long idx = std::strtoul(key.c_str(), &end, 10);
      if (*end != '\0' || idx >= node->size()) {
        throw InputError(pointer, "\"" + key + "\"",
                         "an index below " + std::to_string(node->size()));
      }
      node = &(*node)[idx];
    } else if (node->is_object()) {
      node = &(*node)[key];
    } else {
      throw InputError(pointer, render(*node), "an object to set \"" + key + "\" in");
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  *node = value;
}

}  // namespace riprap::scene

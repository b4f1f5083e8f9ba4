// `riprap schema`: the JSON Schema (draft 2020-12) of a scene, learnt from the validator itself.
// The scene readers run under a SchemaTrace (json_reader.hpp) over a set of probe scenes (the
// `riprap init` starters and a few variants that reach the other branches: explicit stones,
// curves, heightmap, table profile, ...). Every ObjectReader reports its allowed keys and every
// getter the type and range it accepts, whether or not the probe gives the key, so a key added
// to a reader appears here without being listed twice. What the readers report at one pointer
// in different probes is joined with anyOf: the schema accepts every scene the validator
// accepts, and refuses the unknown keys, wrong types and out-of-range values it refuses (not
// the checks across keys, e.g. a release inside the domain: `riprap check` does those).
#include "scene/schema.hpp"

#include <algorithm>
#include <map>

#include "common/error.hpp"
#include "scene/json_reader.hpp"
#include "scene/scene.hpp"
#include "scene/starters.hpp"

namespace riprap::scene {

namespace {

// Merge patches (RFC 7386: null removes a key) onto a starter, each reaching branches the
// starters do not. A key whose reader no probe reaches is reported by scene_schema() as untyped.
struct Probe {
  const char* base;   ///< starter preset
  const char* patch;  ///< JSON merge patch
};
const Probe kProbes[] = {
    {"point", R"({"release": {"preset": "explicit", "position": null, "velocity": null,
      "start_time": null, "interval": null, "order": null,
      "stones": [{"position": [0, 0, 9], "velocity": [0, 0, 0], "angular_velocity": [0, 0, 0],
                  "diameter": 0.2, "density": 2650, "release_time": 0, "class": 0}]},
      "stones": {"gradation": null}})"},
    {"point", R"({"stones": {"gradation": {"table": null, "total_mass": 300,
      "rosin_rammler": {"m50": 20, "n": 2}}}})"},
    {"point", R"({"stones": {"gradation": {"table": null, "count": 10,
      "rosin_rammler": {"m50": 20, "m85_m15": 4}}}})"},
    {"point", R"({"current": {"profile": "table", "bed_roughness": null,
      "table": [[0.5, 1.0], [9.0, 1.5]]}, "time": {"end": 60}})"},
    {"point", R"({"bed": {"type": "heightmap", "slope_deg": null,
      "friction": 0.5, "file": "riprap-schema-probe-no-such-file.csv"}})"},
    {"barge", R"({"release": {"load_mass": null, "load_volume": 1.0}})"},
    {"point", R"({"stones": {"sphericity": 0.8}})"},
    {"point",
     R"({"stones": {"shape": {"rock": {"sphericity": 0.8}}}, "fluid": {"cell_size": 0.5}})"},
    // Campaigns (scene/campaign.cpp): each pattern once, loads as one number and per throw.
    {"barge", R"({"campaign": {"pattern": "transect", "from": [0, 0], "to": [8, 0], "throws": 3,
      "load_mass": [1500, 2000, 2500], "scatter": 0.2, "interval": 20}})"},
    {"barge", R"({"campaign": {"pattern": "grid", "origin": [0, -2], "spacing": [3, 2],
      "counts": [2, 2], "heading_deg": 0, "load_mass": 1500, "interval": "auto"}})"},
    {"point", R"({"campaign": {"pattern": "buoy", "buoy": [2, 0], "radius": 1, "throws": 3}})"},
    {"point", R"({"campaign": {"pattern": "list", "points": [[0, 0], [2, 0]]}})"},
    {"point", R"({"current": {"turbulence": {"model": "nezu_nakagawa",
      "coefficients": [2.30, 1.63, 1.27], "friction_velocity": 0.1, "time_step": 0.01}}})"},
    {"point", R"({"current": {"turbulence": {"model": "homogeneous", "sigma": [0.1, 0.1, 0.1],
      "lagrangian_time": 2.0, "eulerian_length": 1.0}}})"},
    {"point", R"({"uncertainty": {"members": 16, "position_error": 1.0, "heading_error_deg": 2.0,
      "current_speed": 0.1, "current_direction_deg": 3.0}})"},
};

struct Node {
  std::vector<Json> fragments;  ///< distinct schemas reported here (objects: type + x-keys)
  std::map<std::string, Node> children;
};

std::vector<std::string> segments(const std::string& pointer) {
  std::vector<std::string> out;
  std::string seg;
  const auto flush = [&] {
    // An array index: every element of one array shares the element schema.
    const bool index = !seg.empty() && seg.find_first_not_of("0123456789") == std::string::npos;
    out.push_back(index ? "*" : seg);
    seg.clear();
  };
  for (std::size_t i = 1; i <= pointer.size(); ++i) {  // pointer[0] is the first '/'
    if (i == pointer.size() || pointer[i] == '/') {
      flush();
    } else if (pointer[i] == '~' && i + 1 < pointer.size()) {  // RFC 6901: ~1 is '/', ~0 '~'
      seg += pointer[i + 1] == '1' ? '/' : '~';
      ++i;
    } else {
      seg += pointer[i];
    }
  }
  return out;
}

void add(Node& root, const SchemaTrace::Fragment& f) {
  Node* n = &root;
  for (const auto& s : segments(f.pointer)) n = &n->children[s];
  for (const auto& have : n->fragments)
    if (have == f.schema) return;
  n->fragments.push_back(f.schema);
}

// A key given as null takes its default (ObjectReader::given), so every member may be null.
Json allow_null(Json s) {
  if (s.contains("type")) {
    Json& t = s["type"];
    if (t.is_string()) t = Json::array({t, "null"});
    return s;
  }
  if (s.contains("enum")) {
    s["enum"].push_back(nullptr);
    return s;
  }
  if (s.contains("anyOf")) {
    s["anyOf"].push_back({{"type", "null"}});
    return s;
  }
  if (s.empty()) return s;
  return {{"anyOf", Json::array({s, {{"type", "null"}}})}};
}

Json generate(const Node& n, const std::string& pointer, std::vector<std::string>& untyped) {
  Json alts = Json::array();
  for (const auto& f : n.fragments) {
    if (!f.contains("x-keys")) {
      alts.push_back(f);
      continue;
    }
    Json props = Json::object();
    for (const auto& key : f["x-keys"]) {
      const std::string k = key.get<std::string>();
      const auto it = n.children.find(k);
      const Node empty;
      props[k] = allow_null(
          generate(it == n.children.end() ? empty : it->second, pointer + "/" + k, untyped));
    }
    alts.push_back({{"type", "object"}, {"properties", props}, {"additionalProperties", false}});
  }
  if (const auto it = n.children.find("*"); it != n.children.end())
    alts.push_back({{"type", "array"}, {"items", generate(it->second, pointer + "/*", untyped)}});
  if (alts.empty()) {
    untyped.push_back(pointer);
    return Json::object();
  }
  return alts.size() == 1 ? alts[0] : Json{{"anyOf", alts}};
}

}  // namespace

SceneSchema scene_schema() {
  Node root;
  const auto trace = [&root](const Json& scene) {
    SchemaTrace t;
    try {
      load_scene_text(scene.dump());
    } catch (const InputError&) {
      // A probe may stop early (the heightmap probe names a file that does not exist): what
      // the readers reported up to there still counts.
    }
    // Several getters at one pointer in one parse all apply to the value (allOf); an
    // alternative (schema_alternative) is what the value may be instead.
    std::vector<SchemaTrace::Fragment> joined;
    for (const auto& f : t.fragments()) {
      if (f.schema.contains("x-keys")) {
        add(root, f);
      } else if (f.schema.contains("x-alternative")) {
        add(root, {f.pointer, f.schema["x-alternative"]});
      } else {
        auto it = std::find_if(joined.begin(), joined.end(),
                               [&](const auto& g) { return g.pointer == f.pointer; });
        if (it == joined.end()) {
          joined.push_back({f.pointer, Json::array({f.schema})});
        } else if (std::find(it->schema.begin(), it->schema.end(), f.schema) == it->schema.end()) {
          it->schema.push_back(f.schema);
        }
      }
    }
    for (const auto& g : joined)
      add(root, {g.pointer, g.schema.size() == 1 ? g.schema[0] : Json{{"allOf", g.schema}}});
  };
  for (const auto& preset : starter_presets()) {
    trace(Json::parse(starter_scene(preset), nullptr, true, /*ignore_comments=*/true));
  }
  for (const Probe& p : kProbes) {
    Json scene = Json::parse(starter_scene(p.base), nullptr, true, true);
    scene.merge_patch(Json::parse(p.patch));
    trace(scene);
  }
  SceneSchema out;
  Json body = generate(root, "", out.untyped);
  out.schema = {
      {"$schema", "https://json-schema.org/draft/2020-12/schema"},
      {"$id", "urn:riprap:scene:" RIPRAP_VERSION},
      {"title", "riprap scene"},
      {"description", "A riprap scene (riprap " RIPRAP_VERSION
                      "), generated by `riprap schema` from the validator. Keys: docs/scene.md. "
                      "`riprap check` also checks what a schema cannot (values across keys)."}};
  for (auto& [k, v] : body.items()) out.schema[k] = v;
  return out;
}

}  // namespace riprap::scene

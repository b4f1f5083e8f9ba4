// Every scene key the documentation shows is a key the parser knows: the key tables of
// docs/scene.md (one section per top-level key) and the JSON pointers of docs/dem.md's "Scene
// keys" table. Each key is probed with a value no key accepts; the parser must either accept it
// (keys it ignores, like "check") or refuse it naming that key or one below it. An error at a
// parent ("rolling" is a string, so /contact/rolling/model cannot exist) or an unknown key fails.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "scene/scene.hpp"

namespace riprap::scene {
namespace {

const char* kBase = R"({"water": {"depth": 12.0},
  "stones": {"gradation": {"table": [{"diameter": 0.3, "count": 4}]}},
  "release": {"preset": "point", "position": [0, 0, 11.5]}})";

std::vector<std::string> lines_of(const std::string& file) {
  std::ifstream in(std::string(RIPRAP_SOURCE_DIR) + "/" + file);
  EXPECT_TRUE(in.good()) << file;
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<std::string> backticked(const std::string& text) {
  std::vector<std::string> out;
  static const std::regex tick("`([^`]+)`");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), tick); it != std::sregex_iterator();
       ++it) {
    out.push_back((*it)[1]);
  }
  return out;
}

// docs/scene.md: the first table cell of each row under "## `section`" (before the first
// section: top-level keys), as JSON pointers.
std::set<std::string> scene_md_keys() {
  std::set<std::string> keys;
  std::string section;
  bool in_key_section = true;  // the top-level table comes before any section
  static const std::regex header("^## `([a-z_]+)`");
  for (const auto& l : lines_of("docs/scene.md")) {
    std::smatch m;
    if (l.rfind("## ", 0) == 0) {
      in_key_section = std::regex_search(l, m, header);
      section.clear();
      if (in_key_section) section.append("/").append(m[1].str());
      continue;
    }
    if (l.rfind("### ", 0) == 0) in_key_section = false;  // sub-tables: gradings, CSV, ...
    if (!in_key_section || l.rfind("| `", 0) != 0) continue;
    const std::string first = l.substr(1, l.find('|', 1) - 1);
    for (const auto& k : backticked(first)) {
      if (!std::regex_match(k, std::regex("[a-z_0-9]+"))) continue;
      std::string key = section;
      key.append("/").append(k);
      keys.insert(key);
    }
  }
  return keys;
}

// docs/dem.md: the pointers in the "## Scene keys" table.
std::set<std::string> dem_md_keys() {
  std::set<std::string> keys;
  bool in = false;
  for (const auto& l : lines_of("docs/dem.md")) {
    if (l.rfind("## ", 0) == 0) in = l.find("Scene keys") != std::string::npos;
    if (!in || l.rfind("| `", 0) != 0) continue;
    const std::string first = l.substr(1, l.find('|', 1) - 1);
    for (const auto& k : backticked(first)) {
      if (!k.empty() && k[0] == '/') keys.insert(k);
    }
  }
  return keys;
}

// Every JSON pointer that a string literal in core/dem names (error messages: InputError keys,
// guard texts), outside comments: a token starting with '/' at the start of the literal or after
// a space ("/time/dem_step", "... below /time/min_step ..."). The DEM names the fixed parameters
// a scene cannot set by their struct field (dem::StepSpec::...), never by a made-up pointer.
std::set<std::string> dem_code_pointers() {
  std::set<std::string> keys;
  static const std::regex literal("\"([^\"\\\\]*)\"");
  static const std::regex pointer("(?:^|\\s)(/[a-z_]+(?:/[a-z_0-9]+)*)");
  const std::filesystem::path dir = std::filesystem::path(RIPRAP_SOURCE_DIR) / "core" / "dem";
  for (const auto& f : std::filesystem::directory_iterator(dir)) {
    const std::string ext = f.path().extension().string();
    if (ext != ".cpp" && ext != ".hpp") continue;
    for (auto l : lines_of("core/dem/" + f.path().filename().string())) {
      if (const auto c = l.find("//"); c != std::string::npos) l.erase(c);
      for (auto it = std::sregex_iterator(l.begin(), l.end(), literal);
           it != std::sregex_iterator(); ++it) {
        const std::string text = (*it)[1];
        for (auto p = std::sregex_iterator(text.begin(), text.end(), pointer);
             p != std::sregex_iterator(); ++p)
          keys.insert((*p)[1]);
      }
    }
  }
  return keys;
}

// "" when the parser knows the key; else what it said.
std::string probe(const std::string& pointer) {
  std::string path = pointer.substr(1);
  for (auto& c : path) c = c == '/' ? '.' : c;
  try {
    load_scene_text(kBase, {path + "={\"__probe__\": [1, \"x\"]}"});
  } catch (const InputError& e) {
    const std::string at = e.pointer();
    const bool at_or_below = at == pointer || at.rfind(pointer + "/", 0) == 0;
    const bool unknown = std::string(e.what()).find("unknown key") != std::string::npos;
    if (at_or_below && !(unknown && at == pointer)) return "";
    return e.what();
  }
  return "";
}

TEST(DocsKeys, EveryKeyTheDocsShowIsASceneKey) {
  const auto scene = scene_md_keys(), dem = dem_md_keys();
  EXPECT_GT(scene.size(), 60u);  // the tables were found
  EXPECT_GT(dem.size(), 10u);
  for (const auto& k : scene) EXPECT_EQ(probe(k), "") << "docs/scene.md shows " << k;
  for (const auto& k : dem) EXPECT_EQ(probe(k), "") << "docs/dem.md shows " << k;
  // The probe tells a key from a non-key.
  EXPECT_NE(probe("/contact/rolling/model"), "");
  EXPECT_NE(probe("/bed/material"), "");
  EXPECT_EQ(probe("/contact/rolling"), "");
}

TEST(DocsKeys, EveryPointerTheDemCodeNamesIsASceneKey) {
  const auto code = dem_code_pointers();
  EXPECT_GT(code.size(), 10u);  // the literals were found
  EXPECT_TRUE(code.count("/time/dem_load_tolerance")) << "the scan missed a known key";
  for (const auto& k : code) EXPECT_EQ(probe(k), "") << "core/dem names " << k;
}

}  // namespace
}  // namespace riprap::scene

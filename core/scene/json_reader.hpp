#pragma once
// Reading one JSON object of a scene with every mistake named (STYLE.md section 2.3-2.4): the
// object's keys are checked against the allowed list up front (unknown key -> error with the
// nearest valid name), and every getter checks type and range and reports the JSON pointer, the
// value and what is allowed. Only scene/ includes nlohmann-json.
#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/vec3.hpp"

namespace riprap::scene {

using Json = nlohmann::json;

/// Allowed range of a number. Describes itself for error messages.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  const char* unit = "";
  static Range positive(const char* unit = "") { return {0.0, kInf, true, false, unit}; }
  static Range non_negative(const char* unit = "") { return {0.0, kInf, false, false, unit}; }
  static Range closed(double a, double b, const char* unit = "") {
    return {a, b, false, false, unit};
  }
  static Range any(const char* unit = "") { return {-kInf, kInf, false, false, unit}; }
  bool contains(double x) const;
  std::string describe() const;
  static constexpr double kInf = std::numeric_limits<double>::infinity();
};

/// Plausible ranges shared by several keys (docs/scene.md "Ranges"): a value outside is an input
/// mistake (a unit slip, a typo in the exponent), refused before the run instead of run as given.
namespace limits {
inline constexpr double kCoordinate = 1.0e7;  ///< |x|, |y|, |z| [m]: UTM northings reach 1e7 m
inline constexpr double kDepth = 11000.0;     ///< [m]: the deepest ocean (Challenger Deep, 10.9 km)
inline constexpr double kDiameterMin = 1.0e-3;  ///< [m]: coarse sand; below, riprap is not rock
inline constexpr double kDiameterMax = 25.0;    ///< [m]: beyond the largest armour units
inline constexpr double kDensityMin = 500.0;    ///< stone [kg/m^3]: lighter than any rock or slag
inline constexpr double kDensityMax = 25000.0;  ///< stone [kg/m^3]: above osmium (22 590)
inline constexpr double kSpeed = 100.0;         ///< stone velocity component [m/s]
inline constexpr double kSpin = 1000.0;         ///< stone angular velocity component [rad/s]
inline constexpr double kGravity = 100.0;       ///< gravity component [m/s^2]
inline constexpr double kTime = 1.0e6;          ///< release and ramp times [s], as time.end
inline Range coordinate() {
  return Range::closed(-kCoordinate, kCoordinate, "m");
}
inline Range diameter() {
  return Range::closed(kDiameterMin, kDiameterMax, "m");
}
inline Range stone_density() {
  return Range::closed(kDensityMin, kDensityMax, "kg/m^3");
}
inline Range velocity() {
  return Range::closed(-kSpeed, kSpeed, "m/s");
}
inline Range spin() {
  return Range::closed(-kSpin, kSpin, "rad/s");
}
inline Range time() {
  return Range::closed(0.0, kTime, "s");
}
}  // namespace limits

/// Levenshtein distance, for "did you mean".
std::size_t edit_distance(const std::string& a, const std::string& b);
/// The nearest of `options` to `word`, or "" when none is close.
std::string nearest(const std::string& word, const std::vector<std::string>& options);
/// JSON pointer of child `key` under `parent` ("/a" + "b" -> "/a/b").
std::string child_pointer(const std::string& parent, const std::string& key);
/// Short rendering of a value for messages (strings quoted, long values cut).
std::string render(const Json& v);

class ObjectReader {
 public:
  /// Checks that `j` is an object with only `allowed` keys. `pointer` locates j in the scene.
  ObjectReader(const Json& j, std::string pointer, std::vector<std::string> allowed);

  bool has(const std::string& key) const;
  /// Present and not null.
  bool given(const std::string& key) const;
  const Json& at(const std::string& key) const { return j_.at(key); }
  std::string ptr(const std::string& key) const { return child_pointer(pointer_, key); }
  const std::string& pointer() const { return pointer_; }

  double number(const std::string& key, double fallback, const Range& range) const;
  double number(const std::string& key, const Range& range) const;  ///< required
  int integer(const std::string& key, int fallback, int lo, int hi) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& options) const;
  /// Three numbers, each in `range` (errors name the component, e.g. /gravity/2).
  Vec3 vec3(const std::string& key, const Vec3& fallback, const Range& range = Range::any()) const;
  Vec3 vec3(const std::string& key, const Range& range = Range::any()) const;  ///< required
  /// [lo, hi] pair with lo < hi, both within limits::kCoordinate.
  std::pair<double, double> interval(const std::string& key,
                                     std::pair<double, double> fallback) const;
  /// Throws the "missing key" error.
  [[noreturn]] void missing(const std::string& key) const;

 private:
  const Json& j_;
  std::string pointer_;
  std::vector<std::string> allowed_;
};

/// Deepest nesting of arrays and objects a scene (or a --set value) may have. Real scenes
/// nest 5 levels; the parser and the JSON value's copy, dump and destruction recurse once per
/// level, so an unbounded depth ends in a stack overflow instead of an error.
inline constexpr int kMaxNesting = 64;
/// Throws InputError at `pointer` when `text` nests arrays/objects deeper than kMaxNesting
/// (a scan of the text that skips strings and // and /* */ comments, before any parsing).
void check_nesting(const std::string& text, const std::string& pointer);

/// Number at pointer with range check (for values that are not object members).
double read_number(const Json& v, const std::string& pointer, const Range& range);
Vec3 read_vec3(const Json& v, const std::string& pointer, const Range& range = Range::any());

/// What the readers accept, as JSON Schema, for `riprap schema` (scene/schema.cpp). While a
/// SchemaTrace lives on this thread, every ObjectReader reports its allowed keys and every getter
/// (and read_number/read_vec3) the schema of the value it accepts at its JSON pointer, whether
/// or not the key is given: the validator describes itself, there is no second list of keys.
class SchemaTrace {
 public:
  struct Fragment {
    std::string pointer;
    Json schema;
  };
  SchemaTrace();
  ~SchemaTrace();
  SchemaTrace(const SchemaTrace&) = delete;
  SchemaTrace& operator=(const SchemaTrace&) = delete;
  const std::vector<Fragment>& fragments() const { return fragments_; }
  /// Reports to the active trace, if any (the getters call this).
  static void report(const std::string& pointer, Json schema);

 private:
  std::vector<Fragment> fragments_;
  SchemaTrace* outer_;
};

/// For a value read by hand-written code rather than a getter: a schema the value must also
/// satisfy (e.g. the EN 13383 class names). No-op unless a SchemaTrace is active.
inline void schema_hint(const std::string& pointer, Json schema) {
  SchemaTrace::report(pointer, std::move(schema));
}
/// JSON schema of a plan point [x, y] [m] within limits::kCoordinate (with a description when
/// one is given).
inline Json point_schema(const std::string& description = "") {
  Json j = {
      {"type", "array"},
      {"items",
       {{"type", "number"}, {"minimum", -limits::kCoordinate}, {"maximum", limits::kCoordinate}}},
      {"minItems", 2},
      {"maxItems", 2}};
  if (!description.empty()) j["description"] = description;
  return j;
}
/// JSON schema of a list of at least min_items plan points [x, y] [m].
inline Json point_list_schema(int min_items, const std::string& description) {
  return {{"type", "array"},
          {"minItems", min_items},
          {"items", point_schema()},
          {"description", description}};
}
/// A schema the value may satisfy instead of what the getters report (e.g. "auto" for
/// time.end). No-op unless a SchemaTrace is active.
inline void schema_alternative(const std::string& pointer, Json schema) {
  SchemaTrace::report(pointer, {{"x-alternative", std::move(schema)}});
}

}  // namespace riprap::scene

#include "scene/json_reader.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/error.hpp"

namespace riprap::scene {

bool Range::contains(double x) const {
  if (!std::isfinite(x)) return false;
  const bool above = lo_open ? x > lo : x >= lo;
  const bool below = hi_open ? x < hi : x <= hi;
  return above && below;
}

std::string Range::describe() const {
  std::string s;
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    s = fmt::format("a number in {}{:g}, {:g}{}", lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]");
  } else if (has_lo) {
    s = fmt::format("a number {} {:g}", lo_open ? ">" : ">=", lo);
  } else if (has_hi) {
    s = fmt::format("a number {} {:g}", hi_open ? "<" : "<=", hi);
  } else {
    s = "a finite number";
  }
  if (*unit) s += fmt::format(" [{}]", unit);
  return s;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string nearest(const std::string& word, const std::vector<std::string>& options) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(3, word.size() / 2) + 1;
  for (const auto& o : options) {
    const std::size_t d = edit_distance(word, o);
    if (d < best_d) {
      best_d = d;
      best = o;
    }
  }
  return best;
}

std::string child_pointer(const std::string& parent, const std::string& key) {
  std::string k;  // RFC 6901 escaping
  for (char c : key) {
    if (c == '~')
      k += "~0";
    else if (c == '/')
      k += "~1";
    else
      k += c;
  }
  return parent + "/" + k;
}

std::string render(const Json& v) {
  std::string s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

namespace {

thread_local SchemaTrace* g_trace = nullptr;

// The JSON Schema of a Range: bounds as (exclusive) minimum/maximum, the unit in the text.
Json range_schema(const Range& r) {
  Json j{{"type", "number"}};
  if (std::isfinite(r.lo)) j[r.lo_open ? "exclusiveMinimum" : "minimum"] = r.lo;
  if (std::isfinite(r.hi)) j[r.hi_open ? "exclusiveMaximum" : "maximum"] = r.hi;
  j["description"] = r.describe();
  return j;
}

Json vec3_schema(const Range& range) {
  return {{"type", "array"},
          {"items", range_schema(range)},
          {"minItems", 3},
          {"maxItems", 3},
          {"description", "[x, y, z]"}};
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + ("\"" + x + "\"");
  return s;
}
}  // namespace

SchemaTrace::SchemaTrace() : outer_(g_trace) {
  g_trace = this;
}
SchemaTrace::~SchemaTrace() {
  g_trace = outer_;
}
void SchemaTrace::report(const std::string& pointer, Json schema) {
  if (g_trace) g_trace->fragments_.push_back({pointer, std::move(schema)});
}

ObjectReader::ObjectReader(const Json& j, std::string pointer, std::vector<std::string> allowed)
    : j_(j), pointer_(std::move(pointer)), allowed_(std::move(allowed)) {
  if (g_trace) SchemaTrace::report(pointer_, {{"type", "object"}, {"x-keys", allowed_}});
  if (!j_.is_object()) {
    throw InputError(pointer_.empty() ? "/" : pointer_, render(j_), "expected a JSON object");
  }
  for (const auto& [key, value] : j_.items()) {
    if (std::find(allowed_.begin(), allowed_.end(), key) != allowed_.end()) continue;
    const std::string near = nearest(key, allowed_);
    throw InputError(child_pointer(pointer_, key), "unknown key \"" + key + "\"",
                     (near.empty() ? "" : "did you mean \"" + near + "\"? ") +
                         "valid keys here: " + join(allowed_));
  }
}

bool ObjectReader::has(const std::string& key) const {
  return j_.contains(key);
}
bool ObjectReader::given(const std::string& key) const {
  return j_.contains(key) && !j_.at(key).is_null();
}

void ObjectReader::missing(const std::string& key) const {
  throw InputError(ptr(key), "missing", "this key is required");
}

void check_nesting(const std::string& text, const std::string& pointer) {
  int depth = 0, line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const char next = i + 1 < text.size() ? text[i + 1] : '\0';
    if (c == '\n') {
      ++line;
    } else if (c == '"') {  // a string: skip to its closing quote, past escapes
      for (++i; i < text.size() && text[i] != '"'; ++i) {
        if (text[i] == '\\')
          ++i;
        else if (text[i] == '\n')
          ++line;
      }
    } else if (c == '/' && next == '/') {
      while (i < text.size() && text[i] != '\n') ++i;
      ++line;
    } else if (c == '/' && next == '*') {
      for (i += 2;
           i < text.size() && !(text[i] == '*' && i + 1 < text.size() && text[i + 1] == '/'); ++i) {
        if (text[i] == '\n') ++line;
      }
      ++i;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxNesting) {
        throw InputError(
            pointer,
            fmt::format("arrays/objects nested deeper than {} levels (byte {}, line {})",
                        kMaxNesting, i, line),
            fmt::format("at most {} levels of nesting (a scene needs 5)", kMaxNesting));
      }
    } else if (c == ']' || c == '}') {
      depth = std::max(0, depth - 1);
    }
  }
}

double read_number(const Json& v, const std::string& pointer, const Range& range) {
  if (g_trace) SchemaTrace::report(pointer, range_schema(range));
  if (!v.is_number()) throw InputError(pointer, render(v), range.describe());
  const double x = v.get<double>();
  if (!range.contains(x)) throw InputError(pointer, render(v), range.describe());
  return x;
}

Vec3 read_vec3(const Json& v, const std::string& pointer, const Range& range) {
  if (g_trace) SchemaTrace::report(pointer, vec3_schema(range));
  if (!v.is_array() || v.size() != 3) {
    throw InputError(pointer, render(v), "an array of 3 numbers [x, y, z]");
  }
  Vec3 r;
  for (int i = 0; i < 3; ++i) {
    const Json& x = v[static_cast<std::size_t>(i)];
    const std::string at = pointer + "/" + std::to_string(i);
    if (!x.is_number() || !range.contains(x.get<double>()))
      throw InputError(at, render(x), range.describe());
    r[i] = x.get<double>();
  }
  return r;
}

double ObjectReader::number(const std::string& key, double fallback, const Range& range) const {
  if (g_trace) SchemaTrace::report(ptr(key), range_schema(range));
  return given(key) ? read_number(j_.at(key), ptr(key), range) : fallback;
}

double ObjectReader::number(const std::string& key, const Range& range) const {
  if (g_trace) SchemaTrace::report(ptr(key), range_schema(range));
  if (!given(key)) missing(key);
  return read_number(j_.at(key), ptr(key), range);
}

int ObjectReader::integer(const std::string& key, int fallback, int lo, int hi) const {
  if (g_trace) {
    SchemaTrace::report(ptr(key), {{"type", "integer"},
                                   {"minimum", lo},
                                   {"maximum", hi},
                                   {"description", fmt::format("an integer in [{}, {}]", lo, hi)}});
  }
  if (!given(key)) return fallback;
  const Json& v = j_.at(key);
  const std::string allowed = fmt::format("an integer in [{}, {}]", lo, hi);
  if (!v.is_number_integer() &&
      !(v.is_number() && std::floor(v.get<double>()) == v.get<double>())) {
    throw InputError(ptr(key), render(v), allowed);
  }
  const double x = v.get<double>();
  if (x < lo || x > hi) throw InputError(ptr(key), render(v), allowed);
  return static_cast<int>(x);
}

bool ObjectReader::boolean(const std::string& key, bool fallback) const {
  if (g_trace) SchemaTrace::report(ptr(key), {{"type", "boolean"}});
  if (!given(key)) return fallback;
  if (!j_.at(key).is_boolean()) throw InputError(ptr(key), render(j_.at(key)), "true or false");
  return j_.at(key).get<bool>();
}

std::string ObjectReader::text(const std::string& key, const std::string& fallback) const {
  if (g_trace) SchemaTrace::report(ptr(key), {{"type", "string"}});
  if (!given(key)) return fallback;
  if (!j_.at(key).is_string()) throw InputError(ptr(key), render(j_.at(key)), "a string");
  return j_.at(key).get<std::string>();
}

std::string ObjectReader::choice(const std::string& key, const std::string& fallback,
                                 const std::vector<std::string>& options) const {
  if (g_trace) SchemaTrace::report(ptr(key), {{"enum", options}});
  if (!given(key)) return fallback;
  const Json& v = j_.at(key);
  const std::string s = v.is_string() ? v.get<std::string>() : "";
  if (!v.is_string() || std::find(options.begin(), options.end(), s) == options.end()) {
    const std::string near = v.is_string() ? nearest(s, options) : "";
    throw InputError(
        ptr(key), render(v),
        (near.empty() ? "" : "did you mean \"" + near + "\"? ") + "one of " + join(options));
  }
  return s;
}

Vec3 ObjectReader::vec3(const std::string& key, const Vec3& fallback, const Range& range) const {
  if (g_trace) SchemaTrace::report(ptr(key), vec3_schema(range));
  return given(key) ? read_vec3(j_.at(key), ptr(key), range) : fallback;
}

Vec3 ObjectReader::vec3(const std::string& key, const Range& range) const {
  if (g_trace) SchemaTrace::report(ptr(key), vec3_schema(range));
  if (!given(key)) missing(key);
  return read_vec3(j_.at(key), ptr(key), range);
}

std::pair<double, double> ObjectReader::interval(const std::string& key,
                                                 std::pair<double, double> fallback) const {
  const std::string allowed = fmt::format(
      "an array [min, max] of two numbers with min < max, within +-{:g} [m]", limits::kCoordinate);
  if (g_trace) {
    SchemaTrace::report(ptr(key), {{"type", "array"},
                                   {"items", {{"type", "number"}}},
                                   {"minItems", 2},
                                   {"maxItems", 2},
                                   {"description", allowed}});
  }
  if (!given(key)) return fallback;
  const Json& v = j_.at(key);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
    throw InputError(ptr(key), render(v), allowed);
  }
  const double a = v[0].get<double>(), b = v[1].get<double>();
  if (!limits::coordinate().contains(a) || !limits::coordinate().contains(b) || !(a < b))
    throw InputError(ptr(key), render(v), allowed);
  return {a, b};
}

}  // namespace riprap::scene

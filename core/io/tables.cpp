#include "io/tables.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "common/text_file.hpp"

namespace riprap::io {

namespace {

enum class Shape { scalar, vector, stats };

struct Field {
  const char* name;
  const char* unit;  ///< SI unit, "" for counts, ids and text
  Shape shape;
};

// The fields of summary.json's "stones" and "classes" with their units (docs/outputs.md). A
// field not listed here still gets its columns (shape from the data), without a unit.
const std::vector<Field>& known_fields() {
  static const std::vector<Field> f = {
      {"id", "", Shape::scalar},
      {"class", "", Shape::scalar},
      {"diameter", "m", Shape::scalar},
      {"mass", "kg", Shape::scalar},
      {"density", "kg/m^3", Shape::scalar},
      {"status", "", Shape::scalar},
      {"release_time", "s", Shape::scalar},
      {"release_point", "m", Shape::vector},
      {"water_entry_time", "s", Shape::scalar},
      {"water_entry_point", "m", Shape::vector},
      {"water_entry_velocity", "m/s", Shape::vector},
      {"landing_time", "s", Shape::scalar},
      {"landing_point", "m", Shape::vector},
      {"landing_velocity", "m/s", Shape::vector},
      {"settling_time", "s", Shape::scalar},
      {"rest_time", "s", Shape::scalar},
      {"drift_x", "m", Shape::scalar},
      {"drift", "m", Shape::scalar},
      {"exit_time", "s", Shape::scalar},
      {"exit_point", "m", Shape::vector},
      {"final_position", "m", Shape::vector},
      {"final_velocity", "m/s", Shape::vector},
      {"final_angular_velocity", "rad/s", Shape::vector},
      {"terminal_speed", "m/s", Shape::scalar},
      {"terminal_speed_schiller_naumann", "m/s", Shape::scalar},
      {"count", "", Shape::scalar},
      {"landed", "", Shape::scalar},
      {"exited", "", Shape::scalar},
      {"reached_bed", "", Shape::scalar},
      // coefficient of the practice formula L = k V H / W^(1/6), written as practice writes it
      // (W in kg): no SI unit of its own
      {"practice_k", "", Shape::scalar},
  };
  return f;
}

const Field* find_field(const std::string& name) {
  for (const auto& f : known_fields())
    if (name == f.name) return &f;
  return nullptr;
}

struct Column {
  std::string key;
  Shape shape = Shape::scalar;
  std::string unit;
};

const char* const kAxes[] = {"x", "y", "z"};
const char* const kStats[] = {"mean", "std", "min", "max"};

// RFC 4180: a cell with a comma, quote or line break is quoted, quotes doubled.
std::string cell(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// A scalar exactly as summary.json writes it; null is an empty cell.
std::string value_text(const OrderedJson& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return cell(v.get<std::string>());
  if (v.is_primitive()) return v.dump();
  return cell(v.dump());  // a nested value this table does not know: its JSON text
}

// In the unit of "diameter [m]"; a stats column of drift_x is "drift_x_mean [m]".
std::string header(const std::string& name, const std::string& unit) {
  return cell(unit.empty() ? name : name + " [" + unit + "]");
}

// In "classes" these are statistics over the class's stones (four columns even when null).
bool class_stats(const std::string& key) {
  return key == "drift_x" || key == "drift" || key == "settling_time" || key == "rest_time";
}

std::vector<Column> columns_of(const OrderedJson& rows, Table table) {
  std::vector<Column> cols;
  for (const auto& row : rows) {
    for (const auto& [key, v] : row.items()) {
      auto it = std::find_if(cols.begin(), cols.end(),
                             [&k = key](const Column& c) { return c.key == k; });
      if (it == cols.end()) {
        const Field* f = find_field(key);
        Shape shape = f ? f->shape : Shape::scalar;
        if (table == Table::classes && class_stats(key)) shape = Shape::stats;
        cols.push_back({key, shape, f ? f->unit : ""});
        it = cols.end() - 1;
      }
      if (v.is_array() && v.size() == 3) it->shape = Shape::vector;
      if (v.is_object() && v.contains("mean")) it->shape = Shape::stats;
    }
  }
  return cols;
}

}  // namespace

std::string csv_table(const OrderedJson& rows, Table table) {
  if (!rows.is_array()) throw std::runtime_error("csv_table: not an array of rows");
  const std::vector<Column> cols = columns_of(rows, table);
  std::string out;
  const auto add = [&out](const std::string& s, bool first) { out += (first ? "" : ",") + s; };
  for (std::size_t c = 0; c < cols.size(); ++c) {
    const Column& col = cols[c];
    if (col.shape == Shape::vector) {
      for (int i = 0; i < 3; ++i) add(header(col.key + "_" + kAxes[i], col.unit), c == 0 && i == 0);
    } else if (col.shape == Shape::stats) {
      for (int i = 0; i < 4; ++i)
        add(header(col.key + "_" + kStats[i], col.unit), c == 0 && i == 0);
    } else {
      add(header(col.key, col.unit), c == 0);
    }
  }
  out += "\r\n";
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < cols.size(); ++c) {
      const Column& col = cols[c];
      const OrderedJson v = row.contains(col.key) ? row.at(col.key) : OrderedJson(nullptr);
      if (col.shape == Shape::vector) {
        for (std::size_t i = 0; i < 3; ++i)
          add(v.is_array() && v.size() == 3 ? value_text(v[i]) : "", c == 0 && i == 0);
      } else if (col.shape == Shape::stats) {
        for (int i = 0; i < 4; ++i)
          add(v.is_object() && v.contains(kStats[i]) ? value_text(v[kStats[i]]) : "",
              c == 0 && i == 0);
      } else {
        add(value_text(v), c == 0);
      }
    }
    out += "\r\n";
  }
  return out;
}

void write_tables(const std::filesystem::path& dir, const OrderedJson& summary) {
  write_text_atomic(dir / "stones.csv", csv_table(summary.at("stones"), Table::stones));
  write_text_atomic(dir / "classes.csv", csv_table(summary.at("classes"), Table::classes));
}

}  // namespace riprap::io

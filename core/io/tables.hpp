#pragma once
// Spreadsheet copies of summary.json (docs/outputs.md): DIR/stones.csv, one row per stone with
// every per-stone field, and DIR/classes.csv, one row per size class with the class aggregates.
// Vectors become three columns (_x, _y, _z), statistics four (_mean, _std, _min, _max); the
// header names the SI unit of each column ("diameter [m]"); a value that does not exist (null in
// summary.json) is an empty cell. Numbers are written exactly as summary.json writes them, so a
// spreadsheet and the JSON agree to the last digit.
#include <filesystem>
#include <string>

#include "io/summary.hpp"

namespace riprap::io {

enum class Table { stones, classes };

/// The CSV text of one array of objects of summary.json ("stones" or "classes").
std::string csv_table(const OrderedJson& rows, Table table);

/// Writes DIR/stones.csv and DIR/classes.csv from the summary (atomically, like summary.json).
void write_tables(const std::filesystem::path& dir, const OrderedJson& summary);

}  // namespace riprap::io

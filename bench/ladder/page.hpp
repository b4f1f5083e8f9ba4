#pragma once
// The run-time-against-error page of a ladder: DIR/ladder.html (self-contained, the report's
// style sheet, figures embedded), DIR/figures/pareto_*.png (log-log, time against error, with
// the setting `auto` picks marked) and DIR/ladder.json (every number of the table).
#include <filesystem>
#include <string>
#include <vector>

#include "bench/ladder/ladder.hpp"

namespace riprap::ladder {

/// templates/ladder.html as built into the program (bench/ladder/CMakeLists.txt).
const std::string& ladder_html_template();

/// The machine-readable ladder: scene facts, target, and per rung its settings, times and
/// errors (per class and the maxima); `auto_verdict` says whether auto is within target.
Json ladder_json(const SceneFacts& f, const std::vector<Result>& results);

/// Writes out_dir/ladder.html, out_dir/ladder.json and the figures (atomically, file by file).
void write_page(const SceneFacts& f, const std::vector<Result>& results,
                const std::filesystem::path& out_dir);

}  // namespace riprap::ladder

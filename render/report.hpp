#pragma once
// The HTML throw-accuracy report, rendered from summary.json alone (so `riprap report DIR`
// rebuilds it without re-running) through the Mustache template templates/report.html.
#include <string>

#include <nlohmann/json.hpp>

namespace riprap::render {

/// The report template as built into the binary.
const std::string& report_template();
/// Renders the report of a run from its summary (the summary.json document). Throws
/// std::runtime_error when the template is malformed or the summary lacks a required field.
std::string render_report(const nlohmann::ordered_json& summary,
                          const std::string& tmpl = report_template());

}  // namespace riprap::render

#pragma once
// `riprap report DIR --pdf`: DIR/report.html printed to DIR/report.pdf by headless Chromium
// (Debian package chromium), A4, with the report's print style (templates/report.css: @page
// A4, figures and tables not split across pages).
#include <filesystem>

namespace riprap::render {

/// Prints dir/report.html to dir/report.pdf (through a temporary name and a rename, so a
/// report.pdf on disk is always complete). The browser: $RIPRAP_CHROMIUM, else chromium on
/// PATH. Throws std::runtime_error naming what is missing or what the browser said.
std::filesystem::path write_report_pdf(const std::filesystem::path& dir);

}  // namespace riprap::render

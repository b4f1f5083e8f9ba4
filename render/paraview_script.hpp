#pragma once
// DIR/paraview.py: the run in ParaView in one click (`paraview --script=DIR/paraview.py`), from
// templates/paraview.py (compiled into the binary like the report templates).
#include <filesystem>

namespace riprap::render {

/// Writes dir/paraview.py (atomically). The script finds the files next to itself; the absolute
/// folder is written in as a fallback for ParaView versions that run it without __file__.
std::filesystem::path write_paraview_script(const std::filesystem::path& dir);

}  // namespace riprap::render

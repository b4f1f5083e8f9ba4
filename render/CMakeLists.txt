# Report: the HTML throw-accuracy report from summary.json through the Mustache template in
# templates/ (embedded into the binary at configure time, so the tool runs from anywhere).
# Off-screen VTK figures join this folder with the rendering work; they draw into an OSMesa
# context (../shared/TOOLCHAIN.md), found here so a machine without it fails at configure time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
set(RIPRAP_TEMPLATE ${PROJECT_SOURCE_DIR}/templates/report.html)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${RIPRAP_TEMPLATE})
file(READ ${RIPRAP_TEMPLATE} RIPRAP_TEMPLATE_TEXT)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/report_template.cpp
     CONTENT "// Generated from templates/report.html by render/CMakeLists.txt; do not edit.\n#include <string>\nnamespace riprap::render {\nconst std::string& report_template() {\n  static const std::string t = R\"riprap_tmpl(@RIPRAP_TEMPLATE_TEXT@)riprap_tmpl\";\n  return t;\n}\n}  // namespace riprap::render\n"
     @ONLY)
add_library(riprap_report STATIC report.cpp ${CMAKE_CURRENT_BINARY_DIR}/report_template.cpp)
target_include_directories(riprap_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(riprap_report PUBLIC nlohmann_json::nlohmann_json PRIVATE fmt::fmt riprap_warnings)

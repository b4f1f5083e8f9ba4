# Report: the HTML throw-accuracy report (and the comparison of several runs) from summary.json
# and results.h5 through the Mustache templates in templates/ (embedded into the binary at
# configure time, so the tool runs from anywhere), with figures rendered off-screen by VTK into
# an OSMesa context (docs/report.md).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
set(RIPRAP_TEMPLATES_CPP ${CMAKE_CURRENT_BINARY_DIR}/report_templates.cpp)
set(RIPRAP_TEMPLATES_TEXT "// Generated from templates/*.html by render/CMakeLists.txt; do not edit.\n#include <string>\nnamespace riprap::render {\n")
foreach(t report.html comparison.html report.css paraview.py)
  set(file ${PROJECT_SOURCE_DIR}/templates/${t})
  string(REPLACE "." "_" t ${t})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  file(READ ${file} text)
  string(APPEND RIPRAP_TEMPLATES_TEXT "const std::string& ${t}_template() {\n  static const std::string t = R\"riprap_tmpl(${text})riprap_tmpl\";\n  return t;\n}\n")
endforeach()
string(APPEND RIPRAP_TEMPLATES_TEXT "}  // namespace riprap::render\n")
file(CONFIGURE OUTPUT ${RIPRAP_TEMPLATES_CPP} CONTENT "${RIPRAP_TEMPLATES_TEXT}" @ONLY)
add_library(riprap_report STATIC report.cpp report_files.cpp report_pdf.cpp paraview_script.cpp ${RIPRAP_TEMPLATES_CPP})
target_include_directories(riprap_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(riprap_report PUBLIC riprap_render riprap_common nlohmann_json::nlohmann_json
                      PRIVATE fmt::fmt riprap_warnings)

# Off-screen figures (PNG) with VTK drawing into OSMesa; its own library so that nothing else
# pays VTK rendering's start-up. vtk_module_autoinit is what makes the OpenGL2 and FreeType
# overrides load: without it the images come out blank, silently (docs/report.md).
add_library(riprap_render STATIC offscreen.cpp chart_style.cpp plot_util.cpp figure_views.cpp
            figure_charts.cpp figure_placement.cpp figure_campaign.cpp figures.cpp run_data.cpp flow_field.cpp)
target_include_directories(riprap_render PUBLIC ${PROJECT_SOURCE_DIR})
find_package(HDF5 REQUIRED COMPONENTS C)
target_link_libraries(riprap_render PUBLIC riprap_common riprap_analysis PkgConfig::OSMESA ${RIPRAP_VTK_RENDER_MODULES}
                      nlohmann_json::nlohmann_json PRIVATE fmt::fmt HDF5::HDF5 riprap_warnings)
vtk_module_autoinit(TARGETS riprap_render MODULES ${RIPRAP_VTK_RENDER_MODULES})
# The GLX stubs in offscreen.cpp must be in the program's dynamic symbol table for GLEW to bind.
foreach(sym glXGetProcAddressARB glXGetProcAddress glXGetCurrentDisplay glXQueryVersion glXGetClientString)
  target_link_options(riprap_render INTERFACE "LINKER:--export-dynamic-symbol=${sym}")
endforeach()

# Figures and report (issue 6): snapshot tests of every figure against committed reference PNGs
# (per-block mean colour within a tolerance), and the report of a real run opened in headless
# Chromium. All of it runs with DISPLAY unset: rendering needs no X server.
# Update the references on purpose after a deliberate change of a figure:
#   RIPRAP_UPDATE_REFERENCE=1 ctest --test-dir build -L images
riprap_add_test(test_images images
  SOURCES snapshot_test.cpp synthetic_run.cpp image_compare.cpp report_browser_test.cpp
          flow_report_test.cpp
  LIBS riprap_report riprap_render riprap_io_files riprap_scene)
target_compile_definitions(test_images PRIVATE
  RIPRAP_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference"
  RIPRAP_ARTIFACT_DIR="${PROJECT_BINARY_DIR}/test-artifacts")
vtk_module_autoinit(TARGETS test_images MODULES ${RIPRAP_VTK_RENDER_MODULES})

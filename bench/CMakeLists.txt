# Benchmarks: timing only, never under ctest. Each prints what it ran, the figures, and the
# ratio against the baseline it names. `scripts/bench` runs them all.
foreach(area IN ITEMS one_way dem fluid io ladder)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt AND NOT area IN_LIST RIPRAP_SKIP_AREAS)
    add_subdirectory(${area})
  endif()
endforeach()

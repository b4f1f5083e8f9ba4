find_package(GTest REQUIRED)
include(GoogleTest)

# One binary per area, each linking only the libraries it exercises (STYLE.md section 4).
# riprap_add_test(NAME LABEL SOURCES... LIBS ...)
# riprap_add_test(name label SOURCES ... LIBS ... [NO_CLI]): a GoogleTest binary; NO_CLI for
# tests that never run the riprap program (they then build without it: the sanitizer short form
# of scripts/fuzz builds only the core libraries for the unit label).
function(riprap_add_test name label)
  cmake_parse_arguments(T "NO_CLI" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main riprap_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support)
  target_compile_definitions(${name} PRIVATE RIPRAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(NOT T_NO_CLI)
    target_compile_definitions(${name} PRIVATE RIPRAP_BINARY="$<TARGET_FILE:riprap>")
    add_dependencies(${name} riprap)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

# RIPRAP_SKIP_AREAS (a ;-list) leaves areas out of a developer build while they are in flux.
set(RIPRAP_SKIP_AREAS "" CACHE STRING "Test/bench areas to leave out of this build")
foreach(area IN ITEMS unit verification regression dem fluid twoway images io desk fuzz stress
                     analysis turbulence)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt AND NOT area IN_LIST RIPRAP_SKIP_AREAS)
    add_subdirectory(${area})
  endif()
endforeach()

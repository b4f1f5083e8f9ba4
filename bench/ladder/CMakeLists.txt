# Run time against error (bench/ladder/ladder.hpp): the ladder's metrics and page as a library
# (its test runs with the unit label), and the bench_ladder program that runs the rungs through
# the riprap CLI. templates/ladder.html is compiled into the program like the report's templates
# (render/CMakeLists.txt).
set(LADDER_TEMPLATE ${PROJECT_SOURCE_DIR}/templates/ladder.html)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${LADDER_TEMPLATE})
file(READ ${LADDER_TEMPLATE} LADDER_TEXT)
set(LADDER_TEMPLATE_CPP ${CMAKE_CURRENT_BINARY_DIR}/ladder_template.cpp)
file(CONFIGURE OUTPUT ${LADDER_TEMPLATE_CPP} CONTENT "// Generated from templates/ladder.html by bench/ladder/CMakeLists.txt; do not edit.
#include \"bench/ladder/page.hpp\"
namespace riprap::ladder {
const std::string& ladder_html_template() {
  static const std::string t = R\"riprap_tmpl(${LADDER_TEXT})riprap_tmpl\";
  return t;
}
}  // namespace riprap::ladder
" @ONLY)

add_library(riprap_ladder STATIC ladder.cpp page.cpp ${LADDER_TEMPLATE_CPP})
target_include_directories(riprap_ladder PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(riprap_ladder PUBLIC riprap_report riprap_render riprap_common
                      nlohmann_json::nlohmann_json PRIVATE fmt::fmt riprap_warnings)

add_executable(bench_ladder main.cpp)
target_link_libraries(bench_ladder PRIVATE riprap_ladder riprap_scene CLI11::CLI11 fmt::fmt
                      riprap_warnings)
target_compile_definitions(bench_ladder PRIVATE RIPRAP_BINARY="$<TARGET_FILE:riprap>")
add_dependencies(bench_ladder riprap)

if(COMMAND riprap_add_test)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  riprap_add_test(test_ladder unit SOURCES ladder_test.cpp LIBS riprap_ladder)
  target_compile_definitions(test_ladder PRIVATE RIPRAP_BENCH_LADDER="$<TARGET_FILE:bench_ladder>")
  add_dependencies(test_ladder bench_ladder)
endif()

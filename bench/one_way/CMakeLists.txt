add_executable(bench_one_way bench_one_way.cpp)
target_link_libraries(bench_one_way PRIVATE riprap_scene fmt::fmt riprap_warnings)
target_compile_definitions(bench_one_way PRIVATE RIPRAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

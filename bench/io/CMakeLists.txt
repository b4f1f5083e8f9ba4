add_executable(bench_io bench_io.cpp)
target_link_libraries(bench_io PRIVATE riprap_io_files riprap_scene fmt::fmt riprap_warnings)
target_compile_definitions(bench_io PRIVATE RIPRAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_dem bench_dem.cpp)
target_link_libraries(bench_dem PRIVATE riprap_dem riprap_warnings)
target_compile_options(bench_dem PRIVATE -fno-math-errno)

# Fluid benchmark against OpenFOAM pisoFoam (bench/fluid/run.sh runs both, interleaved).
add_executable(bench_fluid bench_fluid.cpp)
target_link_libraries(bench_fluid PRIVATE riprap_fluid riprap_warnings)

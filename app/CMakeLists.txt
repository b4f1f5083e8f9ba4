add_executable(riprap main.cpp commands.cpp companion.cpp plan.cpp progress.cpp scene_tools.cpp ensemble.cpp
                      montecarlo.cpp sweep.cpp)
target_include_directories(riprap PRIVATE ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)  # the one-way companion thread (companion.hpp)
target_link_libraries(riprap PRIVATE Threads::Threads riprap_io_files riprap_analysis riprap_report CLI11::CLI11 fmt::fmt riprap_warnings)

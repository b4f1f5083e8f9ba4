# I/O: summary.json now; VTK, HDF5 and checkpoints with the outputs work. Reads state, never
# mutates it.
add_library(riprap_io STATIC summary.cpp)
target_link_libraries(riprap_io PUBLIC riprap_scene nlohmann_json::nlohmann_json PRIVATE riprap_warnings)

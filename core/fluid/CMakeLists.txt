# Fluid: prescribed currents (one-way coupling) and, with the fluid-solver work, the grid solver.
add_library(riprap_fluid STATIC current.cpp)
target_link_libraries(riprap_fluid PUBLIC riprap_common PRIVATE riprap_warnings)

# DEM: particle state, contact laws, neighbour search, integrator (the DEM issue fills this).
add_library(riprap_dem STATIC particles.cpp)
target_link_libraries(riprap_dem PUBLIC riprap_common PRIVATE riprap_warnings)

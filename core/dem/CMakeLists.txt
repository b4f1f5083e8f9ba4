# DEM: particle state, Hertz-Mindlin contact law, neighbour search, sub-cycled integrator.
add_library(riprap_dem STATIC particles.cpp contact_law.cpp neighbor.cpp dem_model.cpp forces.cpp
                              classify.cpp advance.cpp)
target_link_libraries(riprap_dem PUBLIC riprap_common PRIVATE riprap_warnings)
# sqrt without errno handling: no code here reads errno, and the pair kernel is sqrt-bound.
target_compile_options(riprap_dem PRIVATE -fno-math-errno)

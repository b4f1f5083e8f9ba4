# Coupling: drag laws, fluid forces on stones, the run loop. The only library that sees both the
# DEM and the fluid side (STYLE.md section 1).
add_library(riprap_coupling STATIC drag_laws.cpp one_way.cpp run_state.cpp simulation.cpp contact_run.cpp joins.cpp
                                   fidelity.cpp solid_map.cpp
                                   fluid_load.cpp flow_source.cpp grid_flow.cpp events.cpp
                                   two_way.cpp two_way_run.cpp two_way_state.cpp
                                   turbulence/homogeneous.cpp turbulence/nezu_nakagawa.cpp
                                   turbulence/langevin.cpp turbulence/dispersion.cpp
                                   turbulence/subgrid.cpp)
target_link_libraries(riprap_coupling PUBLIC riprap_dem riprap_fluid OpenMP::OpenMP_CXX fmt::fmt
                      PRIVATE riprap_warnings)

# Fluid: prescribed currents (one-way coupling) and the grid solver (volume-averaged
# Navier-Stokes, PISO on a staggered Cartesian grid, multigrid-preconditioned CG pressure).
add_library(riprap_fluid STATIC current.cpp grid.cpp stencil.cpp pressure_solver.cpp
            boundary.cpp momentum.cpp piso.cpp pressure_step.cpp sampling.cpp flow_snapshot.cpp
            solver_state.cpp thread_team.cpp)
target_link_libraries(riprap_fluid PUBLIC riprap_common OpenMP::OpenMP_CXX PRIVATE riprap_warnings)

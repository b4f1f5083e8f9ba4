# Analysis of a run's result against the engineer's design: placement quality (accurate,
# sufficient, uniform). Above the physics, below io: it reads resting stones, never the solvers.
add_library(riprap_analysis STATIC polygon.cpp placement.cpp campaign.cpp)
target_link_libraries(riprap_analysis PUBLIC riprap_common PRIVATE riprap_warnings)

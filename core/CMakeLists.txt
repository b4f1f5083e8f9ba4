# One CMake target per folder; dependencies go one way (STYLE.md section 1):
#   common <- dem, fluid <- coupling <- scene <- io <- (app, render)
# A cycle between these fails to link, which is the point.
add_subdirectory(common)
add_subdirectory(dem)
add_subdirectory(fluid)
add_subdirectory(coupling)
add_subdirectory(scene)
add_subdirectory(io)

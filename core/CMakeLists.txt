# One CMake target per folder; dependencies go one way (STYLE.md section 1):
#   common <- dem, fluid <- coupling <- scene <- io <- (app, render); analysis (placement
#   metrics) needs only common and sits below io
# A cycle between these fails to link, which is the point.
add_subdirectory(common)
add_subdirectory(dem)
add_subdirectory(fluid)
add_subdirectory(coupling)
add_subdirectory(scene)
add_subdirectory(analysis)
add_subdirectory(io)

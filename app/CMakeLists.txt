add_executable(riprap main.cpp)
target_link_libraries(riprap PRIVATE riprap_common CLI11::CLI11 riprap_warnings)

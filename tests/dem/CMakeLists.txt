# Same as riprap_add_test(test_dem dem ...) but without the dependency on the `riprap` app:
# the DEM tests link riprap_dem only, so they build while other folders are mid-change.
add_executable(test_dem test_chung_ooi_normal.cpp test_chung_ooi_oblique.cpp test_dem_physics.cpp
                        test_dem_system.cpp test_dem_sleep.cpp test_dem_pair_history.cpp
                        test_dem_wet_restitution.cpp test_dem_support.cpp test_dem_crush.cpp)
target_link_libraries(test_dem PRIVATE riprap_dem GTest::gtest_main riprap_warnings)
target_compile_definitions(test_dem PRIVATE RIPRAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_dem PROPERTIES LABELS dem DISCOVERY_TIMEOUT 60)

# Heightmap bed (issue 4): its own binary so the DEM test list above stays untouched.
add_executable(test_dem_bed test_heightmap_bed.cpp)
target_link_libraries(test_dem_bed PRIVATE riprap_dem GTest::gtest_main riprap_warnings)
gtest_discover_tests(test_dem_bed PROPERTIES LABELS dem DISCOVERY_TIMEOUT 60)

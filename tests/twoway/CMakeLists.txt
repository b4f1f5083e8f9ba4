riprap_add_test(test_twoway twoway
  SOURCES test_solid_map.cpp test_coupled.cpp test_packed_bed.cpp test_current_direction.cpp test_cloud.cpp test_auto_coupling.cpp test_join.cpp
  LIBS riprap_coupling riprap_scene)

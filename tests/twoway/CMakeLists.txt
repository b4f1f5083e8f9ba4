riprap_add_test(test_twoway twoway
  SOURCES test_solid_map.cpp test_coupled.cpp test_packed_bed.cpp
  LIBS riprap_coupling)

riprap_add_test(test_twoway twoway
  SOURCES test_solid_map.cpp test_coupled.cpp
  LIBS riprap_coupling)

riprap_add_test(test_verification verification
  SOURCES one_way_test.cpp landing_velocity_test.cpp
  LIBS riprap_coupling)

riprap_add_test(test_turbulence turbulence
  SOURCES dispersion_test.cpp run_test.cpp ensemble_test.cpp two_way_test.cpp
  LIBS riprap_scene riprap_io)

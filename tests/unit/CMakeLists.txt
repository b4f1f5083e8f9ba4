riprap_add_test(test_unit unit
  SOURCES drag_laws_test.cpp current_test.cpp scene_test.cpp stats_rng_test.cpp fidelity_test.cpp
          gradation_test.cpp bed_test.cpp docs_keys_test.cpp placement_test.cpp
  LIBS riprap_scene riprap_analysis NO_CLI)

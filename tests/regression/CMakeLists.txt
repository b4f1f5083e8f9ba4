riprap_add_test(test_regression regression
  SOURCES cli_test.cpp contact_cli_test.cpp samples_test.cpp placement_cli_test.cpp plan_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json)

# The paper sample run in-process (issue 11): output cadence and landing on the deposit.
riprap_add_test(test_regression_landing regression
  SOURCES landing_cadence_test.cpp
  LIBS riprap_scene)

# The two-way run loop: frame rate and checkpoint+resume change no result (issue 12).
riprap_add_test(test_regression_twoway twoway
  SOURCES two_way_run_test.cpp
  LIBS riprap_scene)

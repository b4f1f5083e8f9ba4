# Campaigns of throws (issue 14 item 3) and planning: core/analysis and the CLI around it.
riprap_add_test(riprap_analysis_tests analysis
  SOURCES campaign_test.cpp campaign_cli_test.cpp plan_share_test.cpp
  LIBS riprap_analysis nlohmann_json::nlohmann_json)

# Scene: JSON -> typed structs, validation, presets, model tables. JSON stops here.
add_library(riprap_scene STATIC json_reader.cpp load.cpp overrides.cpp sections.cpp release.cpp
                                presets.cpp models.cpp gradation.cpp en13383.cpp bed.cpp
                                gradation_report.cpp starters.cpp schema.cpp campaign.cpp
                                turbulence_section.cpp uncertainty_section.cpp)
target_link_libraries(riprap_scene PUBLIC riprap_coupling nlohmann_json::nlohmann_json
                      PRIVATE riprap_warnings fmt::fmt)

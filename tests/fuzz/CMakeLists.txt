# Scene fuzzing (issue 15). fuzz_scene.cpp is one libFuzzer target over core/scene parsing and
# validation; seeds: samples/ and tests/data/broken/ (plus tests/fuzz/corpus/ for inputs that
# once failed), dictionary scene.dict.
#  - every build: fuzz_scene_replay replays the seed corpus through the same function (labels
#    unit and fuzz)
#  - -DRIPRAP_FUZZ=ON (clang; scripts/fuzz): the libFuzzer binary fuzz_scene, and a bounded run
#    of it under ctest (label fuzz): the seeds, then 20 s of fuzzing.
set(FUZZ_SEEDS ${PROJECT_SOURCE_DIR}/samples ${PROJECT_SOURCE_DIR}/tests/data/broken
    ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
add_executable(fuzz_scene_replay fuzz_scene.cpp fuzz_replay_main.cpp)
target_link_libraries(fuzz_scene_replay PRIVATE riprap_scene riprap_warnings)
add_test(NAME FuzzScene.ReplaySeedCorpus COMMAND fuzz_scene_replay ${FUZZ_SEEDS})
set_tests_properties(FuzzScene.ReplaySeedCorpus PROPERTIES LABELS "unit;fuzz")

if(RIPRAP_FUZZ)
  add_executable(fuzz_scene fuzz_scene.cpp)
  target_link_libraries(fuzz_scene PRIVATE riprap_scene riprap_warnings)
  target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer)
  set(FUZZ_WORK ${CMAKE_CURRENT_BINARY_DIR}/corpus)
  file(MAKE_DIRECTORY ${FUZZ_WORK})
  add_test(NAME FuzzScene.Bounded
           COMMAND fuzz_scene -max_total_time=20 -timeout=10 -rss_limit_mb=2048
                   -dict=${CMAKE_CURRENT_SOURCE_DIR}/scene.dict -print_final_stats=1
                   ${FUZZ_WORK} ${FUZZ_SEEDS})
  set_tests_properties(FuzzScene.Bounded PROPERTIES LABELS fuzz TIMEOUT 300)
endif()

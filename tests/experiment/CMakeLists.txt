# escort-experiment end to end: one ctest test per case of test_experiment.sh, a few seconds each.
foreach(case run resume shards plot determinism bad_spec)
  add_test(NAME test_experiment_${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_experiment.sh ${case})
  set_tests_properties(test_experiment_${case} PROPERTIES
    ENVIRONMENT "ESCORT_BIN=${CMAKE_BINARY_DIR}/bin" TIMEOUT 120 LABELS experiment)
endforeach()

# Process tests: real programs, real Fast DDS. Each test has its own DDS domain id (and the next
# one, for cross-talk checks), given here so that tests can run in parallel.
function(escort_add_process_test name domain)
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh)
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "ESCORT_BIN=${CMAKE_BINARY_DIR}/bin;ESCORT_DOMAIN=${domain};ESCORT_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    TIMEOUT 300 LABELS integration)
endfunction()

escort_add_process_test(test_pose_smoke 40)
escort_add_process_test(test_cli_errors 42)

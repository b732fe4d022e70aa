# escort-spy against live missions the tests start (domains 170-179, each test its own pair).
function(escort_add_spy_test name domain)
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh)
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "ESCORT_BIN=${CMAKE_BINARY_DIR}/bin;ESCORT_DOMAIN=${domain};ESCORT_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    TIMEOUT 300 LABELS "integration;spy" RUN_SERIAL TRUE)
endfunction()

escort_add_spy_test(test_spy_list_echo 170)
escort_add_spy_test(test_spy_rate 172)
escort_add_spy_test(test_spy_robots 174)
escort_add_spy_test(test_spy_map 176)
escort_add_spy_test(test_spy_errors 178)
escort_add_spy_test(test_spy_profile 177)
# The one topic table against a live mission, record and play of every topic (issue 16).
escort_add_spy_test(test_spy_record_topics 171)
# escort-view: the mission's sensor ranges, the keys (headless --keys).
escort_add_spy_test(test_spy_view 173)

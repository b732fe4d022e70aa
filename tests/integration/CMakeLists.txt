# Process tests: real programs, real Fast DDS. Each test has its own DDS domain id (and the next
# one, for cross-talk checks), given here so that tests can run in parallel. The mission tests run
# one at a time: on a 2-core machine, two DDS missions side by side slow each other down.
function(escort_add_process_test name domain)
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh)
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "ESCORT_BIN=${CMAKE_BINARY_DIR}/bin;ESCORT_DOMAIN=${domain};ESCORT_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    TIMEOUT 400 LABELS integration)
  if(ARGN)
    set_tests_properties(${name} PROPERTIES ${ARGN})
  endif()
endfunction()

escort_add_process_test(test_pose_smoke 40 RUN_SERIAL TRUE)
escort_add_process_test(test_cli_errors 42)
escort_add_process_test(test_equivalence 44 RUN_SERIAL TRUE)
escort_add_process_test(test_late_join_restart 46 RUN_SERIAL TRUE)
escort_add_process_test(test_shutdown_world_death 48 RUN_SERIAL TRUE)
escort_add_process_test(test_two_domains 50 RUN_SERIAL TRUE)
escort_add_process_test(test_launch_kill 52 RUN_SERIAL TRUE)
escort_add_process_test(test_lossy_link 54 RUN_SERIAL TRUE)
escort_add_process_test(test_params 58 RUN_SERIAL TRUE)
escort_add_process_test(test_lockstep_stall_rejoin 60 RUN_SERIAL TRUE)
escort_add_process_test(test_pause_all 192 RUN_SERIAL TRUE LABELS known_defect)
escort_add_process_test(test_discovery_server 62 RUN_SERIAL TRUE)
escort_add_process_test(test_status_rate 64 RUN_SERIAL TRUE)
escort_add_process_test(test_exit_codes 66 RUN_SERIAL TRUE)
escort_add_process_test(test_mission_config 130 RUN_SERIAL TRUE)
escort_add_process_test(test_convoy_restart 132 RUN_SERIAL TRUE)
escort_add_process_test(test_shm_spy 156 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
escort_add_process_test(test_launch_discovery 154 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
# Record, replay and the viewer (issue 16): domains 180-189.
escort_add_process_test(test_record_replay 180 RUN_SERIAL TRUE)
escort_add_process_test(test_view 182 RUN_SERIAL TRUE)

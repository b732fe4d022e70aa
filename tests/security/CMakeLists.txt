# tests/security: DDS Security (issue 17). escort-outsider is a participant that does not belong
# to the mission; test_security runs secure missions beside outsiders and against a plain one.
add_executable(escort-outsider escort_outsider.cpp)
target_link_libraries(escort-outsider PRIVATE escort::wire escort::app)
# Beside the mission's programs (build/bin), where the tests look for it.
set_target_properties(escort-outsider PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

set(env "ESCORT_BIN=${CMAKE_BINARY_DIR}/bin;ESCORT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
add_test(NAME test_security_keys COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_keys.sh)
set_tests_properties(test_security_keys PROPERTIES ENVIRONMENT "${env};ESCORT_DOMAIN=160"
  TIMEOUT 300 LABELS security)
add_test(NAME test_security_mission COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_secure_mission.sh)
set_tests_properties(test_security_mission PROPERTIES ENVIRONMENT "${env};ESCORT_DOMAIN=161"
  TIMEOUT 600 LABELS security RUN_SERIAL TRUE)
add_test(NAME test_security_outsiders COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_outsiders.sh)
set_tests_properties(test_security_outsiders PROPERTIES ENVIRONMENT "${env};ESCORT_DOMAIN=163"
  TIMEOUT 900 LABELS security RUN_SERIAL TRUE)

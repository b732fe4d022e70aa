# tests/chaos: hostile input and failures (issue 14). escort-rogue is an outsider participant that
# sends one named attack; test_rogue runs a mission beside each attack and compares its report.
add_executable(escort-rogue escort_rogue.cpp)
target_include_directories(escort-rogue PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(escort-rogue PRIVATE escort::wire escort::app)
# Beside the mission's programs (build/bin), where the tests look for it.
set_target_properties(escort-rogue PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Every attack of escort-rogue (about 40 s); a cache variable narrows it for a quick run.
set(ESCORT_ROGUE_CI_ATTACKS "" CACHE STRING "escort-rogue attacks test_rogue runs (empty: all)")
add_test(NAME test_rogue COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_rogue.sh)
set_tests_properties(test_rogue PROPERTIES
  ENVIRONMENT "ESCORT_BIN=${CMAKE_BINARY_DIR}/bin;ESCORT_DOMAIN=120;ESCORT_SOURCE_DIR=${PROJECT_SOURCE_DIR};ESCORT_ROGUE_ATTACKS=${ESCORT_ROGUE_CI_ATTACKS}"
  TIMEOUT 900 LABELS chaos RUN_SERIAL TRUE)

# A SIGKILLed escort-launch leaves no child running (issue 14).
add_test(NAME test_orphans COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_orphans.sh)
set_tests_properties(test_orphans PROPERTIES
  ENVIRONMENT "ESCORT_BIN=${CMAKE_BINARY_DIR}/bin;ESCORT_DOMAIN=76;ESCORT_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  TIMEOUT 300 LABELS chaos RUN_SERIAL TRUE)

# The chaos loop (issue 14), CI-sized: 3 free-running missions with random outside SIGKILLs and
# SIGSTOPs (about 60 s); `make chaos` runs the full loop of 20.
add_test(NAME test_chaos COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_chaos.sh)
set_tests_properties(test_chaos PROPERTIES
  ENVIRONMENT "ESCORT_BIN=${CMAKE_BINARY_DIR}/bin;ESCORT_DOMAIN=140;ESCORT_SOURCE_DIR=${PROJECT_SOURCE_DIR};ESCORT_CHAOS_MISSIONS=3;ESCORT_CHAOS_HEIGHT=400"
  TIMEOUT 600 LABELS chaos RUN_SERIAL TRUE)

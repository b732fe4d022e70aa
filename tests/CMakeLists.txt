find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
include(GoogleTest)

# escort_add_unit_test(<name> <source>...): one GoogleTest binary, registered test by test.
function(escort_add_unit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE escort::core escort_options GTest::gtest_main GTest::gmock rapidcheck)
  target_compile_definitions(${name} PRIVATE ESCORT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(unit)
add_subdirectory(render)
add_subdirectory(integration)
add_subdirectory(bench)
add_subdirectory(chaos)
add_subdirectory(fuzz)  # test_fuzz: the libFuzzer targets in their own clang tree (build/fuzz)
add_subdirectory(security)
add_subdirectory(spy)

# Multi-host: the docker/ topology in network namespaces (needs root; skipped otherwise).
add_test(NAME test_netns COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/multihost/test_netns.sh)
set_tests_properties(test_netns PROPERTIES
  ENVIRONMENT "ESCORT_BIN=${CMAKE_BINARY_DIR}/bin;ESCORT_DOMAIN=56"
  TIMEOUT 600 LABELS multihost RUN_SERIAL TRUE SKIP_RETURN_CODE 77)

# The install tree runs on its own (cmake --install into a temporary prefix).
add_test(NAME test_install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh)
set_tests_properties(test_install PROPERTIES
  ENVIRONMENT "ESCORT_BIN=${CMAKE_BINARY_DIR}/bin;ESCORT_BUILD_DIR=${CMAKE_BINARY_DIR};ESCORT_DOMAIN=68;ESCORT_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  TIMEOUT 300 LABELS integration RUN_SERIAL TRUE)
add_subdirectory(experiment)

# The Fast DDS 2.9 lease check without its teardown race is linked into every DDS program.
add_test(NAME test_pdp_interposed COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scale/test_pdp_interposed.sh)
set_tests_properties(test_pdp_interposed PROPERTIES ENVIRONMENT "ESCORT_BIN=${CMAKE_BINARY_DIR}/bin" SKIP_RETURN_CODE 77)

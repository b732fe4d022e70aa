# tests/fuzz: libFuzzer targets for every topic's deserialise-and-validate path, the config loader
# and the map loader (issue 14). Two roles:
#  - in the fuzz tree (ESCORT_FUZZ=ON, clang, ASan + UBSan; tests/fuzz/run.sh configures it in
#    build/fuzz): builds fuzz_<target> from only the sources those paths run;
#  - in the main tree: registers test_fuzz, which runs run.sh (builds that tree, fuzzes each target
#    for ESCORT_FUZZ_CI_TIME seconds over its seeds).
set(ESCORT_FUZZ_TARGETS pose clock intruders terrain report team plan params status mission belief rejections
  config map_png)

if(NOT ESCORT_FUZZ)
  if(NOT ESCORT_SANITIZE)  # the sanitizer suite (make test-asan) fuzzes nothing itself
    set(ESCORT_FUZZ_CI_TIME 10 CACHE STRING "Seconds test_fuzz fuzzes each target")
    add_test(NAME test_fuzz COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run.sh)
    set_tests_properties(test_fuzz PROPERTIES
      ENVIRONMENT "ESCORT_SOURCE_DIR=${PROJECT_SOURCE_DIR};ESCORT_FUZZ_BUILD=${CMAKE_BINARY_DIR}/fuzz;FUZZ_TIME=${ESCORT_FUZZ_CI_TIME}"
      TIMEOUT 900 LABELS fuzz RUN_SERIAL TRUE)  # serial: it takes both cores
  endif()
  return()
endif()

# The code under test, compiled here with the fuzz tree's instrumentation. An explicit subset of
# core, app, wire and robots (what the targets' paths call), to keep the clang build short: a new
# source those paths need shows up as a link error here.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # security.cpp: the robot-id binding the validators call
set(src ${PROJECT_SOURCE_DIR})
add_library(escort_fuzz_sut STATIC
  ${src}/core/src/belief_map.cpp
  ${src}/core/src/config.cpp
  ${src}/core/src/convoy.cpp
  ${src}/core/src/cost_grid.cpp
  ${src}/core/src/data_dir.cpp
  ${src}/core/src/dstar_lite.cpp
  ${src}/core/src/fuzzy.cpp
  ${src}/core/src/intruder_layer.cpp
  ${src}/core/src/mission_params.cpp
  ${src}/core/src/planner.cpp
  ${src}/core/src/scout.cpp
  ${src}/core/src/terrain.cpp
  ${src}/core/src/visibility.cpp
  ${src}/core/app/src/config_file.cpp
  ${src}/core/app/src/map_png.cpp
  ${src}/idl/wire/src/convert.cpp
  ${src}/idl/wire/src/mission.cpp
  ${src}/idl/wire/src/security.cpp
  ${src}/idl/wire/src/validate.cpp
  ${src}/robots/src/report_inbox.cpp)
target_include_directories(escort_fuzz_sut PUBLIC
  ${src}/core/include ${src}/core/app/include ${src}/idl/wire/include ${src}/robots/src)
target_link_libraries(escort_fuzz_sut
  PUBLIC escort_options escort_idl_types Eigen3::Eigen fastrtps fastcdr
  PRIVATE escort::opencv_imgcodecs escort::fuzzylite yaml-cpp nlohmann_json::nlohmann_json OpenSSL::Crypto)

foreach(target ${ESCORT_FUZZ_TARGETS})
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE escort_fuzz_sut)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()

find_package(ZLIB REQUIRED)  # the map target's mutator keeps PNG chunks' CRCs right
target_link_libraries(fuzz_map_png PRIVATE ZLIB::ZLIB)
target_link_libraries(fuzz_rejections PRIVATE nlohmann_json::nlohmann_json)

# The seed corpora's generator (run.sh --seeds writes tests/fuzz/corpus/).
add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE escort_fuzz_sut)

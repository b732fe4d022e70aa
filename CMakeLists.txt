cmake_minimum_required(VERSION 3.22)
project(escort VERSION 0.1.0 LANGUAGES CXX)

# Every binary lands in build/bin so that the README, the tests and the launcher find it.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

# One INTERFACE target carries the language level and the warnings (STYLE.md rule 7).
add_library(escort_options INTERFACE)
target_compile_features(escort_options INTERFACE cxx_std_20)
target_compile_options(escort_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
# A program loads only the shared libraries it calls (no OpenCV imgcodecs start-up in a scout).
target_link_options(escort_options INTERFACE LINKER:--as-needed)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(Threads REQUIRED)
include(EscortOpenCV)   # escort::opencv_core (core, imgproc), escort::opencv_imgcodecs
include(EscortFuzzylite)
include(EscortIdl)      # add_idl_library()
include(EscortSanitize) # ESCORT_SANITIZE, ESCORT_FUZZ

set(ESCORT_CONFIG_DIR ${CMAKE_CURRENT_SOURCE_DIR}/config)
# Programs find their data at <bin>/../share/escort (core/data_dir.hpp): the install tree's layout,
# mirrored in the build tree by a link to config/, so that no source path is compiled in.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share)
file(CREATE_LINK ${ESCORT_CONFIG_DIR} ${CMAKE_BINARY_DIR}/share/escort SYMBOLIC)
include(GNUInstallDirs)
install(DIRECTORY config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/escort)

if(ESCORT_FUZZ)  # a clang tree of the fuzz targets alone (tests/fuzz/run.sh)
  add_subdirectory(idl/types)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(idl)
add_subdirectory(core)
add_subdirectory(world)
add_subdirectory(robots)
add_subdirectory(tools)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

# escort_core: the pure model of the mission. No DDS header, no generated IDL type (DESIGN.md).
add_library(escort_core STATIC
  src/belief_map.cpp
  src/cli.cpp
  src/config.cpp
  src/convoy.cpp
  src/cost_grid.cpp
  src/dstar_lite.cpp
  src/fuzzy.cpp
  src/intruder_layer.cpp
  src/intruder.cpp
  src/map_generator.cpp
  src/map_io.cpp
  src/mission.cpp
  src/mission_params.cpp
  src/planner.cpp
  src/scout.cpp
  src/terrain.cpp
  src/visibility.cpp
  src/world.cpp
)
target_include_directories(escort_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(escort_core
  PUBLIC escort_options Eigen3::Eigen CLI11::CLI11
  PRIVATE escort::opencv escort::fuzzylite yaml-cpp nlohmann_json::nlohmann_json)
target_compile_definitions(escort_core PRIVATE ESCORT_FUZZY_DIR_DEFAULT="${ESCORT_CONFIG_DIR}/fuzzy")
add_library(escort::core ALIAS escort_core)

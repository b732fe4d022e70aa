# escort_core: the pure model of the mission. No DDS header, no generated IDL type (DESIGN.md).
add_library(escort_core STATIC
  src/belief_map.cpp
  src/cli.cpp
  src/config.cpp
  src/cost_grid.cpp
  src/dstar_lite.cpp
  src/intruder_layer.cpp
  src/map_generator.cpp
  src/map_io.cpp
  src/planner.cpp
  src/terrain.cpp
  src/visibility.cpp
)
target_include_directories(escort_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(escort_core
  PUBLIC escort_options Eigen3::Eigen CLI11::CLI11
  PRIVATE escort::opencv yaml-cpp nlohmann_json::nlohmann_json)
add_library(escort::core ALIAS escort_core)

# escort_core: the pure model of the mission (the paper's algorithms). No DDS header, no generated
# IDL type, no command line, no JSON, no image files (DESIGN.md): Eigen, OpenCV core/imgproc and
# fuzzylite only.
add_library(escort_core STATIC
  src/belief_map.cpp
  src/config.cpp
  src/convoy.cpp
  src/cost_grid.cpp
  src/data_dir.cpp
  src/dstar_lite.cpp
  src/fuzzy.cpp
  src/intruder_layer.cpp
  src/intruder.cpp
  src/map_generator.cpp
  src/mission.cpp
  src/mission_params.cpp
  src/planner.cpp
  src/render.cpp
  src/scout.cpp
  src/terrain.cpp
  src/visibility.cpp
  src/world.cpp
)
target_include_directories(escort_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(escort_core
  PUBLIC escort_options Eigen3::Eigen
  PRIVATE escort::opencv_core escort::fuzzylite)
add_library(escort::core ALIAS escort_core)

add_subdirectory(app)

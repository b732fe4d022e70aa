# escort_app: what every program shares around the pure core: the command line and the exit-code
# contract, configuration files, the JSON report and PNG files.
add_library(escort_app STATIC src/cli.cpp src/config_file.cpp src/map_png.cpp src/outcome.cpp src/report.cpp)
target_include_directories(escort_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(escort_app
  PUBLIC escort::core escort_options CLI11::CLI11
  PRIVATE escort::opencv_imgcodecs yaml-cpp nlohmann_json::nlohmann_json)
add_library(escort::app ALIAS escort_app)

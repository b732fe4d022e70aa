# escort_app: what every program shares around the pure core: the command line and the exit-code
# contract, configuration files, the JSON report and PNG files.
add_library(escort_app STATIC src/cli.cpp src/config_file.cpp src/map_png.cpp src/outcome.cpp src/report.cpp)
target_include_directories(escort_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(escort_app
  PUBLIC escort::core escort_options CLI11::CLI11
  PRIVATE escort::opencv_imgcodecs yaml-cpp nlohmann_json::nlohmann_json)
add_library(escort::app ALIAS escort_app)

# escort_video: video files (OpenCV videoio), apart from escort_app so that only the programs that
# write videos (escort-sim) load libopencv_videoio and its FFmpeg stack.
add_library(escort_video STATIC src/video.cpp)
target_include_directories(escort_video PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(escort_video PUBLIC escort::core escort_options PRIVATE escort::opencv_videoio)
add_library(escort::video ALIAS escort_video)

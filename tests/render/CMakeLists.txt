# Pictures and videos of a known mission, made by escort-sim and checked from outside: the PNG's
# size and the colours at the robots' final poses from the report; the video's frames and size.
escort_add_unit_test(test_pictures test_pictures.cpp)
target_link_libraries(test_pictures PRIVATE escort::opencv_imgcodecs escort::opencv_videoio nlohmann_json::nlohmann_json)
target_compile_definitions(test_pictures PRIVATE ESCORT_BIN="${CMAKE_BINARY_DIR}/bin")
add_dependencies(test_pictures escort-sim)

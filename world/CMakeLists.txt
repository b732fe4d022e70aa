# escort-world: the world-authority process (WorldApp, a DDS adapter around core's World).
add_executable(escort-world src/main.cpp src/world_app.cpp src/belief_record.cpp src/robot_rejections.cpp)
target_link_libraries(escort-world PRIVATE escort::wire escort::app)
install(TARGETS escort-world)

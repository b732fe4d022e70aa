# robots: one process per robot (ConvoyApp, ScoutApp: DDS adapters around core's brains).
add_library(escort_robot_link STATIC src/robot_link.cpp)
target_link_libraries(escort_robot_link PUBLIC escort::wire escort::app)

add_executable(escort-convoy src/convoy_main.cpp src/convoy_app.cpp src/belief_share.cpp src/report_inbox.cpp src/team_listener.cpp)
target_link_libraries(escort-convoy PRIVATE escort_robot_link)

add_executable(escort-scout src/scout_main.cpp src/scout_app.cpp)
target_link_libraries(escort-scout PRIVATE escort_robot_link)
install(TARGETS escort-convoy escort-scout)

# tools: the user-facing programs around the mission.
add_executable(escort-map src/escort_map.cpp)
target_link_libraries(escort-map PRIVATE escort::core nlohmann_json::nlohmann_json)

escort_add_unit_test(test_core
  core/test_belief_map.cpp
  core/test_config.cpp
  core/test_convoy.cpp
  core/test_dstar_lite.cpp
  core/test_intruder.cpp
  core/test_intruder_layer.cpp
  core/test_map_generator.cpp
  core/test_map_io.cpp
  core/test_mission.cpp
  core/test_scout.cpp
  core/test_terrain.cpp
  core/test_visibility.cpp
)
target_link_libraries(test_core PRIVATE escort::opencv)
target_link_libraries(test_core PRIVATE nlohmann_json::nlohmann_json)

# The DDS binding's own pieces (no participant needed).
escort_add_unit_test(test_dds dds/test_tid_cache.cpp dds/test_participant_id.cpp dds/test_qos_profiles.cpp)
target_link_libraries(test_dds PRIVATE escort::dds)
target_compile_definitions(test_dds PRIVATE ESCORT_QOS_FILE_FOR_TESTS="${ESCORT_CONFIG_DIR}/escort_qos.xml")

escort_add_unit_test(test_core
  core/test_belief_map.cpp
  core/test_convoy.cpp
  core/test_dstar_lite.cpp
  core/test_intruder.cpp
  core/test_intruder_layer.cpp
  core/test_map_generator.cpp
  core/test_mission.cpp
  core/test_render.cpp
  core/test_scout.cpp
  core/test_terrain.cpp
  core/test_visibility.cpp
  core/test_world.cpp
)

# escort_app: configuration files, PNG files, the report.
escort_add_unit_test(test_app app/test_config.cpp app/test_map_png.cpp app/test_report.cpp)
target_link_libraries(test_app PRIVATE escort::app escort::opencv_imgcodecs nlohmann_json::nlohmann_json)

# The wire runtime's own pieces (no participant needed).
set(wire_tests wire/test_convert.cpp wire/test_participant_id.cpp wire/test_qos_profiles.cpp wire/test_teardown.cpp
    wire/test_timing.cpp)
if(ESCORT_TID_CACHE)
  list(APPEND wire_tests wire/test_tid_cache.cpp)
endif()
escort_add_unit_test(test_wire ${wire_tests})
target_link_libraries(test_wire PRIVATE escort::wire)
target_compile_definitions(test_wire PRIVATE ESCORT_QOS_FILE_FOR_TESTS="${ESCORT_CONFIG_DIR}/escort_qos.xml")

# escort_wire's validators, rejection counters and safe take (issue 14); raw CDR from tests/chaos.
escort_add_unit_test(test_validate wire/test_validate.cpp)
target_link_libraries(test_validate PRIVATE escort::wire)
target_include_directories(test_validate PRIVATE ${PROJECT_SOURCE_DIR}/tests/chaos)

# DDS Security's robot-id binding (issue 17): one secure participant on domain 166.
escort_add_unit_test(test_security wire/test_security.cpp)
target_link_libraries(test_security PRIVATE escort::wire)
target_compile_definitions(test_security PRIVATE ESCORT_QOS_FILE_FOR_TESTS="${ESCORT_CONFIG_DIR}/escort_qos.xml")
target_include_directories(test_validate PRIVATE ${PROJECT_SOURCE_DIR}/tests/chaos)

# escort-spy's pieces that need no participant: the --filter expressions, the map's rendering.
escort_add_unit_test(test_tools tools/test_spy_filter.cpp tools/test_spy_map_render.cpp)
target_link_libraries(test_tools PRIVATE escort_spy_filter)

# escort-spy's recordings (tools/src/spy_record*): SQLite layout, raw CDR type.
# The one table of topics (tools/src/topic_table.hpp) against escort::wire::topic, the IDL, the QoS file.
escort_add_unit_test(test_spy_record tools/test_spy_record.cpp tools/test_topic_table.cpp)
target_link_libraries(test_spy_record PRIVATE escort_spy_record)
target_compile_definitions(test_spy_record PRIVATE ESCORT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

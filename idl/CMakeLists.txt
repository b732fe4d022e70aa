# escort_idl: the type support fastddsgen generates from the wire contract (build tree only).
add_idl_library(escort_idl IDL escort.idl)
add_library(escort::idl ALIAS escort_idl)

# escort_dds: the contract's binding to Fast DDS (topic names, QoS profile file, RAII participant).
# Only world/, robots/ and tools/ link these; core/ never does.
add_library(escort_dds STATIC src/convert.cpp src/dds.cpp src/tid_cache.cpp src/watch.cpp)
target_include_directories(escort_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(escort_dds PRIVATE ESCORT_QOS_DEFAULT="${ESCORT_CONFIG_DIR}/escort_qos.xml")
target_link_libraries(escort_dds PUBLIC escort_idl escort::core escort_options fastrtps fastcdr)
add_library(escort::dds ALIAS escort_dds)

# idl/: the wire. escort.idl is the contract; types/ is what fastddsgen generates from it;
# wire/ is the Fast DDS runtime that speaks it. Only world/, robots/ and tools/ link these.
add_subdirectory(types)
add_subdirectory(wire)

# escort_idl_types: the C++ types and type support fastddsgen generates from ../escort.idl
# (headers escort/msg/*.h, namespace escort::msg; build tree only, nothing generated is committed).
add_idl_library(escort_idl_types IDL ${CMAKE_CURRENT_SOURCE_DIR}/../escort.idl)
add_library(escort::idl_types ALIAS escort_idl_types)

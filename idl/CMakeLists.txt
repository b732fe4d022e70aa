# escort_idl: the type support fastddsgen generates from the wire contract.
# Only world/, robots/ and tools/ link it; core/ never does.
add_idl_library(escort_idl IDL escort.idl)
add_library(escort::idl ALIAS escort_idl)

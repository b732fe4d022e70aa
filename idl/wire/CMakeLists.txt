# escort_wire: the DDS runtime that speaks the contract (headers escort/wire/*, namespace
# escort::wire): participant and QoS profile loading, peer watch, IDL <-> core conversion.
option(ESCORT_TID_CACHE "Interpose a per-thread cache of syscall(SYS_gettid) in every program that links escort_wire (docs/performance.md)" ON)

# pdp_liveliness.cpp: Fast DDS 2.9's remote-participant lease check without its teardown race.
set(sources src/convert.cpp src/dds.cpp src/mission.cpp src/pdp_liveliness.cpp src/security.cpp src/validate.cpp src/watch.cpp)
if(ESCORT_TID_CACHE)
  # Linked here, into every DDS program: libfastrtps 2.9 (built with assertions) asks the kernel
  # for the thread id several times per received sample; tid_cache.cpp answers from a cache.
  list(APPEND sources src/tid_cache.cpp)
endif()
add_library(escort_wire STATIC ${sources})
target_include_directories(escort_wire PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(escort_wire PUBLIC escort_idl_types escort::core escort_options fastrtps fastcdr)
# libcrypto checks the DDS Security key material before a participant joins (security.cpp).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
target_link_libraries(escort_wire PRIVATE OpenSSL::Crypto)
if(ESCORT_TID_CACHE)
  target_compile_definitions(escort_wire PUBLIC ESCORT_TID_CACHE=1)
  target_link_libraries(escort_wire PUBLIC ${CMAKE_DL_LIBS})
endif()
add_library(escort::wire ALIAS escort_wire)

# add_idl_library(<target> IDL <file.idl>...)
#
# Runs fastddsgen at build time into the build tree (nothing generated is committed) and
# builds the generated type support as a static library <target>, the way Cyclone DDS's
# idlc_generate() does. -typeobject is deliberately NOT passed: Fast DDS 2.9 then puts
# type information into discovery that other DDS implementations reject.
find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)

function(add_idl_library target)
  cmake_parse_arguments(ARG "" "" "IDL" ${ARGN})
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
  set(gen_dir ${out_dir}/escort/msg)
  file(MAKE_DIRECTORY ${gen_dir})
  set(sources)
  foreach(idl ${ARG_IDL})
    get_filename_component(abs ${idl} ABSOLUTE)
    get_filename_component(name ${idl} NAME_WE)
    set(outputs ${gen_dir}/${name}.h ${gen_dir}/${name}.cxx
                ${gen_dir}/${name}PubSubTypes.h ${gen_dir}/${name}PubSubTypes.cxx)
    add_custom_command(
      OUTPUT ${outputs}
      COMMAND ${FASTDDSGEN_EXECUTABLE} -replace -cs -d ${gen_dir} ${abs}
      DEPENDS ${abs}
      COMMENT "fastddsgen ${name}.idl"
      VERBATIM)
    list(APPEND sources ${gen_dir}/${name}.cxx ${gen_dir}/${name}PubSubTypes.cxx)
  endforeach()
  add_library(${target} STATIC ${sources})
  # Generated code is not ours: compile it without our warning set, and expose it as SYSTEM.
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} SYSTEM PUBLIC ${out_dir} ${gen_dir})
  target_link_libraries(${target} PUBLIC fastrtps fastcdr)
endfunction()

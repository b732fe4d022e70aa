# Sanitizer builds, each in its own build tree (never the default one):
#   ESCORT_SANITIZE=address,undefined  every target instrumented (make test-asan: the whole suite, gcc)
#   ESCORT_FUZZ=ON                     only tests/fuzz: libFuzzer targets (clang, ASan + UBSan), run by tests/fuzz/run.sh
set(ESCORT_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (make test-asan)")
option(ESCORT_FUZZ "Build only the libFuzzer targets of tests/fuzz (needs clang)" OFF)

if(ESCORT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ESCORT_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(ESCORT_SANITIZE address,undefined)
  # Coverage for libFuzzer in every object; the fuzzer's main() only where the targets link.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(ESCORT_SANITIZE)
  # A UBSan report ends the process (a test fails) instead of scrolling by.
  add_compile_options(-fsanitize=${ESCORT_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${ESCORT_SANITIZE})
endif()

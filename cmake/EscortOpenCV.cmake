# Debian ships OpenCVConfig.cmake only with the catch-all libopencv-dev, which drags in the GUI
# and video stacks. escort needs three modules, so it finds them directly from their -dev packages.
find_path(ESCORT_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
add_library(escort_opencv INTERFACE)
foreach(module core imgproc imgcodecs)
  find_library(ESCORT_OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
  target_link_libraries(escort_opencv INTERFACE ${ESCORT_OPENCV_${module}_LIBRARY})
endforeach()
target_include_directories(escort_opencv SYSTEM INTERFACE ${ESCORT_OPENCV_INCLUDE_DIR})
add_library(escort::opencv ALIAS escort_opencv)

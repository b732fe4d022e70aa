# Debian ships OpenCVConfig.cmake only with the catch-all libopencv-dev, which drags in the GUI
# and video stacks. escort needs three modules, so it finds them directly from their -dev packages:
# escort::opencv_core (core, imgproc: the pure core's) and escort::opencv_imgcodecs (PNG files:
# escort_app's; its start-up costs every program that links it).
find_path(ESCORT_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(module core imgproc imgcodecs)
  find_library(ESCORT_OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
endforeach()
add_library(escort_opencv_core INTERFACE)
target_link_libraries(escort_opencv_core INTERFACE ${ESCORT_OPENCV_imgproc_LIBRARY} ${ESCORT_OPENCV_core_LIBRARY})
target_include_directories(escort_opencv_core SYSTEM INTERFACE ${ESCORT_OPENCV_INCLUDE_DIR})
add_library(escort::opencv_core ALIAS escort_opencv_core)
add_library(escort_opencv_imgcodecs INTERFACE)
target_link_libraries(escort_opencv_imgcodecs INTERFACE ${ESCORT_OPENCV_imgcodecs_LIBRARY} escort_opencv_core)
add_library(escort::opencv_imgcodecs ALIAS escort_opencv_imgcodecs)
# escort::opencv_videoio (video files: escort-sim's --video only, libopencv-videoio-dev).
find_library(ESCORT_OPENCV_videoio_LIBRARY opencv_videoio REQUIRED)
add_library(escort_opencv_videoio INTERFACE)
target_link_libraries(escort_opencv_videoio INTERFACE ${ESCORT_OPENCV_videoio_LIBRARY} escort_opencv_core)
add_library(escort::opencv_videoio ALIAS escort_opencv_videoio)

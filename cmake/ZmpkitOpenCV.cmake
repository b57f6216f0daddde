# zmpkit::opencv: OpenCV's core and imgproc from Debian's libopencv-core-dev and
# libopencv-imgproc-dev. Their CMake package (OpenCVConfig.cmake) comes only with libopencv-dev,
# which pulls in all of OpenCV (VTK, GStreamer, ...); these two libraries are all zmpkit uses.
if(TARGET zmpkit::opencv)
  return()
endif()
find_path(ZMPKIT_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
find_library(ZMPKIT_OPENCV_CORE_LIBRARY opencv_core REQUIRED)
find_library(ZMPKIT_OPENCV_IMGPROC_LIBRARY opencv_imgproc REQUIRED)
add_library(zmpkit_opencv INTERFACE IMPORTED GLOBAL)
add_library(zmpkit::opencv ALIAS zmpkit_opencv)
target_include_directories(zmpkit_opencv SYSTEM INTERFACE ${ZMPKIT_OPENCV_INCLUDE_DIR})
target_link_libraries(zmpkit_opencv INTERFACE ${ZMPKIT_OPENCV_IMGPROC_LIBRARY} ${ZMPKIT_OPENCV_CORE_LIBRARY})

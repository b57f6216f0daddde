# The parts of zmpkit that need more than the core's packages, each built when its packages are
# installed (issue #24: the README's first command installs only what `zmpkit analyze` needs, so a
# newcomer's first result does not wait for FFmpeg, Mesa and OpenCV).
#   graphics:  the figures, the video, the viewer and batch reports (zmpkit figures|video|view|report)
#              cairo, libpng, OSMesa, FFmpeg's libraries, OpenCV core/imgproc, Xlib
#   simulator: the sample simulator (zmpkit simulate), MuJoCo
# ZMPKIT_WITH_GRAPHICS / ZMPKIT_WITH_SIMULATOR: AUTO (default: built when found), ON (an error when
# not found), OFF (not built even when found). A build without a part has its verbs, which say how
# to get them (cli/not_built.cpp, exit code 7). The tests, the benchmarks and the Python module need
# every part: they are configured only in a full build (scripts/setup.sh --tests installs it all).
set(ZMPKIT_WITH_GRAPHICS AUTO CACHE STRING "Build the figures, video, viewer and reports: AUTO, ON or OFF")
set(ZMPKIT_WITH_SIMULATOR AUTO CACHE STRING "Build the sample simulator (MuJoCo): AUTO, ON or OFF")
set_property(CACHE ZMPKIT_WITH_GRAPHICS PROPERTY STRINGS AUTO ON OFF)
set_property(CACHE ZMPKIT_WITH_SIMULATOR PROPERTY STRINGS AUTO ON OFF)

find_package(PkgConfig REQUIRED)

# zmpkit_feature(NAME WITH FOUND MISSING): sets ZMPKIT_HAVE_<NAME> from the ZMPKIT_WITH_<NAME>
# setting and whether its packages were found; MISSING names the Debian packages not found.
function(zmpkit_feature name with found missing)
  string(TOLOWER ${name} part)
  if(with STREQUAL "OFF")
    set(have OFF)
    message(STATUS "zmpkit ${part}: off (ZMPKIT_WITH_${name}=OFF)")
  elseif(found)
    set(have ON)
    message(STATUS "zmpkit ${part}: built")
  elseif(with STREQUAL "ON")
    message(FATAL_ERROR "zmpkit ${part}: ZMPKIT_WITH_${name}=ON, but these packages are missing: ${missing} "
                        "(bash scripts/setup.sh --tests installs them)")
  else()
    set(have OFF)
    message(STATUS "zmpkit ${part}: not built, missing ${missing} (bash scripts/setup.sh --tests installs them)")
  endif()
  set(ZMPKIT_HAVE_${name} ${have} PARENT_SCOPE)
endfunction()

# Probing only (QUIET, own prefixes): the parts' CMakeLists find their libraries as targets.
set(missing "")
if(NOT ZMPKIT_WITH_GRAPHICS STREQUAL "OFF")
  foreach(probe IN ITEMS "cairo|libcairo2-dev" "libpng|libpng-dev" "osmesa|libosmesa6-dev"
                         "libavcodec|libavcodec-dev" "libavformat|libavformat-dev" "libavutil|libavutil-dev")
    string(REPLACE "|" ";" probe "${probe}")
    list(GET probe 0 module)
    list(GET probe 1 package)
    pkg_check_modules(zmpkit_probe_${module} QUIET ${module})
    if(NOT zmpkit_probe_${module}_FOUND)
      list(APPEND missing ${package})
    endif()
  endforeach()
  find_path(ZMPKIT_PROBE_OPENCV_IMGPROC opencv2/imgproc.hpp PATH_SUFFIXES opencv4)
  if(NOT ZMPKIT_PROBE_OPENCV_IMGPROC)
    list(APPEND missing libopencv-imgproc-dev)
  endif()
  find_package(X11 QUIET)
  if(NOT X11_FOUND)
    list(APPEND missing libx11-dev)
  endif()
  if(NOT EXISTS /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf)
    list(APPEND missing fonts-dejavu-core)
  endif()
endif()
list(LENGTH missing missing_count)
if(missing_count EQUAL 0)
  zmpkit_feature(GRAPHICS "${ZMPKIT_WITH_GRAPHICS}" ON "")
else()
  zmpkit_feature(GRAPHICS "${ZMPKIT_WITH_GRAPHICS}" OFF "${missing}")
endif()

set(mujoco_found OFF)
if(NOT ZMPKIT_WITH_SIMULATOR STREQUAL "OFF")
  find_package(mujoco QUIET)
  set(mujoco_found ${mujoco_FOUND})
endif()
zmpkit_feature(SIMULATOR "${ZMPKIT_WITH_SIMULATOR}" "${mujoco_found}" "libmujoco-dev")

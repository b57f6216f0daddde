cmake_minimum_required(VERSION 3.25)
project(zmpkit VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "ZMP analysis of biped walking experiments")

# Options default to on only when zmpkit is the top-level project, so a parent project that
# vendors zmpkit does not build our tests and benchmarks.
option(ZMPKIT_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(ZMPKIT_BUILD_BENCH "Build the benchmarks under bench/" ${PROJECT_IS_TOP_LEVEL})
option(ZMPKIT_SANITIZE "Build everything with AddressSanitizer and UBSan" OFF)
option(ZMPKIT_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)
option(BUILD_SHARED_LIBS "Build zmpkit's libraries as shared libraries" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(cmake/ZmpkitTargets.cmake)

# Every dependency is a Debian package installed by scripts/setup.sh: nothing is downloaded here.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(urdfdom REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

# The graphics (figures, video, viewer, reports) and the sample simulator are built when their
# packages are installed (cmake/ZmpkitFeatures.cmake): the README's first command installs the core only.
include(cmake/ZmpkitFeatures.cmake)
# The tests, the benchmarks and the Python module exercise every part: a build without one skips them.
set(ZMPKIT_FULL_BUILD OFF)
if(ZMPKIT_HAVE_GRAPHICS AND ZMPKIT_HAVE_SIMULATOR)
  set(ZMPKIT_FULL_BUILD ON)
endif()

add_subdirectory(lib)
if(ZMPKIT_HAVE_GRAPHICS)
  add_subdirectory(viewer)  # zmpkit view (issue #7): linked by the cli
  add_subdirectory(reports)  # zmpkit_reports: batch reports (zmpkit report)
endif()
add_subdirectory(cli)
add_subdirectory(samples)

if(ZMPKIT_BUILD_TESTS AND NOT ZMPKIT_FULL_BUILD)
  message(STATUS "zmpkit tests: not configured, they need the graphics and the simulator (bash scripts/setup.sh --tests)")
elseif(ZMPKIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ZMPKIT_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
# After enable_testing(): python/tests adds the module's pytest tests to ctest.
if(ZMPKIT_FULL_BUILD)
  add_subdirectory(python)  # import zmpkit (issue #22): when pybind11 and the Python headers are found
endif()
if(ZMPKIT_BUILD_BENCH AND ZMPKIT_FULL_BUILD)
  add_subdirectory(bench)
endif()

include(cmake/ZmpkitInstall.cmake)

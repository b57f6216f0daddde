#!/usr/bin/env bash
# Installs what zmpkit needs from Debian 12's packages, and nothing else.
#   scripts/setup.sh           what building and running zmpkit's core needs (the README's first command)
#   scripts/setup.sh --tests   everything: that, the graphics and the simulator, and what only the tests,
#                              benchmarks, fuzzers and the Python module use (the second)
# Safe to run again: it installs only what is missing. Needs root (or sudo) for apt-get.
set -euo pipefail

# The core (the README's first command): the libraries of `zmpkit` without its graphics and its
# simulator, enough for models, importers, info, export and analyze (cmake/ZmpkitFeatures.cmake).
# A first result in minutes, not after FFmpeg's, Mesa's and OpenCV's 200 packages. Add a new build
# dependency of the core here, one line, with what it is for.
build_packages=(
  build-essential cmake ninja-build pkg-config  # toolchain: GCC 12, CMake 3.25, Ninja
  libeigen3-dev                                 # linear algebra
  libfmt-dev                                    # formatting (GCC 12 has no std::format)
  libcli11-dev                                  # the command line
  nlohmann-json3-dev                            # JSON output
  liburdfdom-dev                                # URDF models
  libtinyxml2-dev                               # line numbers for URDF diagnostics
  liblua5.4-dev                                 # RBDL Lua models, run in a sandboxed Lua state
  libsdformat-dev                               # SDF models (libsdformat 12: parsing, pose resolution)
  libyaml-cpp-dev                               # trial manifests
  libfast-float-dev                             # fast number parsing in the importers
  libzstd-dev liblz4-dev                        # ROS 2 bags: MCAP chunks compressed with zstd or lz4
  libhdf5-dev                                   # MATLAB v7.3 MAT-files (HDF5; its C library; libmatio-dev would add matio on top of it)
)

# The second command: the parts built only when their packages are installed, then the tools the
# tests, benchmarks and fuzzers run, and the Python module's build (none of them needed by the core).
test_packages=(
  # The graphics (zmpkit figures, video, view, report):
  libcairo2-dev fonts-dejavu-core               # figures: 2-D vector graphics with real fonts (PNG, PDF, SVG)
  libpng-dev                                    # PNGs written fast (zlib level 3, one filter)
  libosmesa6-dev                                # the robot in 3D, rendered offscreen (OSMesa)
  libavcodec-dev libavformat-dev libavutil-dev  # H.264 MP4 video (FFmpeg's libraries, libx264)
  libopencv-core-dev libopencv-imgproc-dev      # compositing video frames; PSNR/SSIM of golden images
  libx11-dev                                    # zmpkit view's window (Xlib; viewer/x11_window.cpp only)
  # The simulator (zmpkit simulate), also the MJCF reader's oracle in the tests:
  libmujoco-dev                                 # the sample simulator, MuJoCo 2.2
  libqhull-dev libgl-dev libopengl-dev libglx-dev  # what MuJoCo's CMake config asks for (qhull headers, OpenGL)
  # The tests and benchmarks:
  libgtest-dev libgmock-dev libbenchmark-dev    # GoogleTest and Google Benchmark (headers + static libs)
  poppler-utils                                 # tests: pdffonts checks the figures' PDFs embed no Type 3 font
  ffmpeg                                        # tests: ffprobe checks the videos' frame count and duration
  clang libclang-rt-14-dev                      # libFuzzer targets of the importers (scripts/run-fuzzers.sh)
  xvfb xdotool x11-apps                         # tests: the viewer under a virtual X server, keys typed by xdotool, xwd screenshots
  chromium chromium-driver python3              # tests: the report's site checked in headless Chromium (WebDriver, tests/reports/browser_check.py)
  bc time                                       # bench/report_bench.sh: timing the report runs
  python3-pytest python3-matplotlib             # tests: the Python module's pytest tests; docs/python.md's example plots with matplotlib
  # The Python module (import zmpkit), built by the second command's full build: pybind11, the Python
  # headers, numpy arrays. Without them `cmake --preset release` skips the module with a message.
  pybind11-dev python3-dev python3-numpy
)

packages=("${build_packages[@]}")
case "${1:-}" in
  "") ;;
  --tests) packages+=("${test_packages[@]}") ;;
  *) echo "usage: scripts/setup.sh [--tests]   (--tests: everything: the graphics, the simulator, and what the tests, benchmarks, fuzzers and the Python module use)" >&2; exit 2 ;;
esac

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages are installed"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup: run as root (apt-get needs it): missing ${missing[*]}" >&2; exit 1; }
  sudo=sudo
fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
# --force-unsafe-io: dpkg skips its fsync after every unpacked file (as Docker's Debian images set it);
# unpacking 120 packages on a fresh machine is then bounded by the disk's throughput, not its syncs.
# A crash during the install may leave a package to reinstall; the packages themselves are unchanged.
$sudo apt-get install -y -qq --no-install-recommends -o Dpkg::Options::=--force-unsafe-io "${missing[@]}"
echo "setup: done"

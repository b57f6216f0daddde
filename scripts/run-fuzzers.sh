#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan, zmpkit_core instrumented for coverage)
# and runs each for a bounded time, seeded with tests/fuzz/seeds/<format> and tests/data/io/broken.
# Exits non-zero when any target crashes, leaks, trips a sanitizer or times out; the input that
# did it is kept as <build>/artifacts/<target>-crash-* (add it to the broken corpus once fixed).
#
# Usage: scripts/run-fuzzers.sh [seconds per target, default 25]
#   ZMPKIT_FUZZ_BUILD=dir   the build directory (default build-fuzz)
# Needs clang and libclang-rt-14-dev (libFuzzer and the sanitizer runtimes), from scripts/setup.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-25}
build=${ZMPKIT_FUZZ_BUILD:-build-fuzz}
formats=(hrpsys_seqplay hrpsys_datalogger delimited zmpkit_csv openhrp_log grxui_csv c3d eurobench)
# model-file targets (tests/fuzz/fuzz_model.cpp), seeded with tests/fuzz/seeds/model_<format>
# and that format's hand-written models in tests/data/models/<folder>
declare -A model_fixtures=([body]=body [lua]=rbdl_lua [mjcf]=mjcf [vrml]=vrml [urdf]=urdf)
model_formats=(body lua mjcf vrml urdf)

command -v clang++ >/dev/null || { echo "fuzz: clang++ not found (scripts/setup.sh installs clang)" >&2; exit 1; }
CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DZMPKIT_BUILD_FUZZERS=ON -DZMPKIT_SANITIZE=ON -DZMPKIT_BUILD_TESTS=OFF -DZMPKIT_BUILD_BENCH=OFF \
  -DBUILD_SHARED_LIBS=OFF >/dev/null
cmake --build "$build" -j2 --target fuzzers

mkdir -p "$build/artifacts"
failed=()
run_target() {  # target, then its seed directories
  local target=$1
  shift
  local corpus="$build/corpus/$target"  # grows across runs; the first directory is where libFuzzer writes
  mkdir -p "$corpus"
  local seeds=()  # the seed folders that exist (a format's fixtures may be its only seeds)
  for dir in "$@"; do [ -d "$dir" ] && seeds+=("$dir"); done
  local log="$build/$target.log"
  echo "fuzz: $target for ${seconds}s"
  local status=0
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=0${asan_extra:-} UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 LSAN_OPTIONS="${lsan_options:-}" \
    "$build/tests/fuzz/$target" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$build/artifacts/$target-" \
    "$corpus" "${seeds[@]}" >"$log" 2>&1 || status=$?
  grep -E '^(#[0-9]+ *DONE|stat::number_of_executed_units|stat::peak_rss_mb)' "$log" | tr '\n' ' ' || true
  echo
  if [ "$status" -ne 0 ]; then
    echo "fuzz: $target FAILED (exit $status); log $log:" >&2
    grep -m1 -A30 -E 'ERROR: |runtime error|==ERROR|deadly signal|Timeout|terminate called' "$log" >&2 || tail -30 "$log" >&2
    failed+=("$target")
  fi
}
for format in "${formats[@]}"; do
  run_target "fuzz_$format" "tests/fuzz/seeds/$format" tests/data/io/broken
done
# MATLAB v7.3 (HDF5, binary): seeded with the h5py fixtures of tests/data/matlab. libhdf5 parses
# the container (not instrumented: coverage comes from zmpkit's layer once a file opens).
# libhdf5's own leaks on damaged files are suppressed (tests/lsan.supp says why); zmpkit's are not.
# libhdf5's metadata cache mallocs sizes read from a damaged header (16 EiB, found at once): with
# allocator_may_return_null malloc returns NULL there, as glibc's does in a release build, and libhdf5
# fails the open cleanly; without it ASan aborts on the request itself.
asan_extra=":allocator_may_return_null=1" lsan_options="suppressions=$PWD/tests/lsan.supp:print_suppressions=0" run_target fuzz_matlab_v73 tests/fuzz/seeds/matlab_v73 tests/data/matlab
for format in "${model_formats[@]}"; do
  run_target "fuzz_model_$format" "tests/fuzz/seeds/model_$format" "tests/data/models/${model_fixtures[$format]}"
done
# ROS bags: the MCAP reader seeded with the conformance files and rosbag2's sample bags (where
# ../shared/data is beside the checkout), the CDR decoder with tests/fuzz/seeds/bag_cdr
run_target fuzz_bag_mcap tests/fuzz/seeds/bag_mcap ../shared/data/mcap-conformance ../shared/data/rosbag2-samples/mcap
run_target fuzz_bag_cdr tests/fuzz/seeds/bag_cdr
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: ${#failed[@]} target(s) failed: ${failed[*]}" >&2
  exit 1
fi
echo "fuzz: all $((${#formats[@]} + ${#model_formats[@]} + 3)) targets ran ${seconds}s each without a crash or sanitizer report"

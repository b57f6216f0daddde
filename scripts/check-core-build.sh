#!/usr/bin/env bash
# Builds zmpkit's core alone, as the README's first command does on a machine without the graphics'
# and the simulator's packages (cmake/ZmpkitFeatures.cmake), here by turning both parts off, and
# checks it: the main job runs on the sample trial, and the verbs of the missing parts say how to
# get them with exit code 7. CI runs it; so can anyone: scripts/check-core-build.sh [BUILD_DIR].
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/core}

cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" \
  -DZMPKIT_WITH_GRAPHICS=OFF -DZMPKIT_WITH_SIMULATOR=OFF >"$build.configure.log" 2>&1 \
  || { cat "$build.configure.log"; exit 1; }
grep -q "zmpkit graphics: off" "$build.configure.log" || { echo "check-core-build: graphics not off" >&2; exit 1; }
cmake --build "$build" --target zmpkit_cli
zmpkit="$build/cli/zmpkit"
[ ! -e "$build/lib/render" ] || { echo "check-core-build: lib/render was configured" >&2; exit 1; }

fail() { echo "check-core-build: $*" >&2; exit 1; }
out=$("$zmpkit" analyze samples/trials/walk4-stabilized --out "$build/walk4-analysis")
grep -q "^  actual ZMP vs truth:" <<<"$out" || fail "analyze printed no summary: $out"
[ -s "$build/walk4-analysis/series.csv" ] && [ -s "$build/walk4-analysis/metrics.json" ] || fail "analyze wrote no outputs"

for verb in figures video view report simulate; do
  set +e
  message=$("$zmpkit" $verb samples/trials/walk4-stabilized --out "$build/x" 2>&1)
  code=$?
  set -e
  [ $code -eq 7 ] || fail "zmpkit $verb exited $code, expected 7: $message"
  grep -q "not in this build" <<<"$message" && grep -q "scripts/setup.sh --tests" <<<"$message" \
    || fail "zmpkit $verb did not say how to get it: $message"
done
set +e
overview=$("$zmpkit")
set -e
grep -q "figures .*not in this build" <<<"$overview" || fail "zmpkit alone does not mark figures as not built: $overview"
grep -q "^  7 " <<<"$overview" || fail "zmpkit alone does not list exit code 7"
echo "check-core-build: the core build analyses the sample; its missing verbs exit 7 and say how to get them"

#!/usr/bin/env bash
# Timed end-to-end run of `zmpkit report` (issue #8): 100 sample-size trials (the four sample
# trials' manifests, 25 times each under their own names, reading the samples' own CSVs) through
# a whole report at -j1 and at -j2, every trial recomputed (--force) each time. Prints wall and
# CPU time per run and the speed-up; bench/RESULTS.md has the figures and the machine.
#
#   bash bench/report_bench.sh build/release/cli/zmpkit [WORKDIR]
set -euo pipefail

zmpkit=$(realpath "$1")
work=${2:-$(mktemp -d /tmp/zmpkit-report-bench.XXXXXX)}
root=$(cd "$(dirname "$0")/.." && pwd)
samples=(walk4-stabilized walk4-open sway walk8-push)
mkdir -p "$work/trials"
batch="$work/batch.yaml"
printf 'zmpkit_batch: 1\ntrials:\n' > "$batch"
for k in $(seq 0 99); do
  sample=${samples[$((k % 4))]}
  dir="$work/trials/$sample-$k"
  mkdir -p "$dir"
  # The manifest with its robot and CSV by absolute path and a name of its own.
  sed -e "s|^robot: .*|robot: $root/samples/robot/zmpbot.wrl|" \
      -e "s|^  - path: trial.csv|  - path: $root/samples/trials/$sample/trial.csv|" \
      -e "s|^name: .*|name: $sample-$k|" \
      "$root/samples/trials/$sample/trial.yaml" > "$dir/trial.yaml"
  printf '  - %s\n' "$dir" >> "$batch"
done

run() {  # run JOBS: one whole report, every trial recomputed
  local jobs=$1 out="$work/report-j$1"
  /usr/bin/time -f "%e %U %S" -o "$work/time-j$jobs" \
    "$zmpkit" report --batch "$batch" --out "$out" -j "$jobs" --force --quiet > /dev/null
  read -r wall user sys < "$work/time-j$jobs"
  echo "-j$jobs: wall $wall s, CPU $(echo "$user + $sys" | bc) s (user $user, sys $sys)"
}

echo "zmpkit report, 100 trials, $(date -u '+%Y-%m-%d %H:%M UTC'), load before: $(cut -d' ' -f1-3 /proc/loadavg)"
run 1
run 2
w1=$(cut -d' ' -f1 "$work/time-j1")
w2=$(cut -d' ' -f1 "$work/time-j2")
echo "speed-up -j1 -> -j2 (wall): $(echo "scale=2; $w1 / $w2" | bc)x; load after: $(cut -d' ' -f1-3 /proc/loadavg)"
# The same report either way (the pages and tables are made from the results alone).
cmp "$work/report-j1/metrics.csv" "$work/report-j2/metrics.csv" && echo "metrics.csv identical at -j1 and -j2"
# A re-run with nothing changed recomputes nothing.
/usr/bin/time -f "%e" -o "$work/time-rerun" "$zmpkit" report --batch "$batch" --out "$work/report-j2" -j 2 --quiet > /dev/null
echo "re-run, nothing changed: wall $(cat "$work/time-rerun") s"

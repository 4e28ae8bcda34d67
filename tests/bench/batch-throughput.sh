#!/usr/bin/env bash
# Throughput of `trestle-cli batch --engine local`: a batch of generated UAV bridges (VLP-16
# flights cut to --max-seconds, 5 cm voxels) run with --jobs 1 and --jobs 2 on this machine.
# Prints per run the wall time, bridges per hour, the median and largest per-bridge time and the
# largest peak RSS of a bridge process (from each bridge's result.json), and the points per bridge.
# Usage: tests/bench/batch-throughput.sh TRESTLE_CLI [WORKDIR] [COUNT] [FLIGHT_SECONDS]
# WORKDIR keeps the generated clouds between runs (default /tmp/trestle-batch-bench).
set -euo pipefail
cli=$(readlink -f "$1")
work=${2:-/tmp/trestle-batch-bench}
count=${3:-10}
flight=${4:-60}
mkdir -p "$work/clouds"
: > "$work/manifest.txt"
for i in $(seq 1 "$count"); do
  cloud="$work/clouds/bridge$i-${flight}s.ply"
  [ -s "$cloud" ] || "$cli" simulate "seed:$((5000 + i))" --max-seconds "$flight" --voxel 0.05 \
    --seed "$i" --out "$cloud" -q > /dev/null
  echo "$cloud" >> "$work/manifest.txt"
done

median() { sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
field() { grep -h "\"$1\":" "$2"/bridges/*/result.json | sed 's/.*: //; s/,$//'; }

for jobs in 1 2; do
  out="$work/out-jobs$jobs"
  rm -rf "$out"
  start=$(date +%s.%N)
  "$cli" batch "$work/manifest.txt" --out "$out" --jobs "$jobs" -q > "$work/jobs$jobs.log"
  end=$(date +%s.%N)
  wall=$(awk "BEGIN {print $end - $start}")
  echo "batch.jobs$jobs.bridges: $count"
  printf 'batch.jobs%s.wall: %.1f s\n' "$jobs" "$wall"
  printf 'batch.jobs%s.bridges_per_hour: %.0f\n' "$jobs" "$(awk "BEGIN {print 3600 * $count / $wall}")"
  printf 'batch.jobs%s.bridge_seconds_median: %.2f s\n' "$jobs" "$(field seconds "$out" | median)"
  printf 'batch.jobs%s.bridge_seconds_max: %.2f s\n' "$jobs" "$(field seconds "$out" | sort -g | tail -1)"
  printf 'batch.jobs%s.peak_rss_max: %.0f MB\n' "$jobs" "$(field peak_rss_bytes "$out" | sort -g | tail -1 | awk '{print $1 / 1048576}')"
done
printf 'batch.points_per_bridge_mean: %.0f\n' "$(field points "$work/out-jobs1" | awk '{s += $1} END {print s / NR}')"
cmp -s <(cat "$work"/out-jobs1/bridges/*/*.pred.ply | md5sum) <(cat "$work"/out-jobs2/bridges/*/*.pred.ply | md5sum) \
  && echo "batch.jobs1_vs_jobs2_predictions: identical" || echo "batch.jobs1_vs_jobs2_predictions: DIFFERENT"

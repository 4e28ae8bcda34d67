#!/usr/bin/env bash
# trestle-cli batch on a real one-node Slurm cluster started here (slurm-cluster.sh):
#  1. a 6-bridge manifest (small generated bridges, three with a truth column) runs as a job
#     array while one running task is killed with scancel: the batch exits 1 and its report
#     names that bridge and its Slurm state;
#  2. the same manifest with --engine local gives byte-identical predictions;
#  3. --retry-failed submits only the killed bridge (--array=N) and leaves the others untouched.
# Usage: slurm-test.sh TRESTLE_CLI. Exit 77 (skipped) without root or without Slurm and munge.
set -euo pipefail
cli=$(readlink -f "$1")
here=$(cd "$(dirname "$0")" && pwd)

if [ "$(id -u)" -ne 0 ]; then echo "skipped: needs root to run slurmd"; exit 77; fi
for tool in munged mungekey slurmctld slurmd sbatch squeue scancel scontrol sinfo; do
  command -v "$tool" >/dev/null 2>&1 || { echo "skipped: $tool not installed (packaging/install-deps.sh)"; exit 77; }
done

work=$(mktemp -d /tmp/trestle-slurm-test.XXXXXX)
source "$here/slurm-cluster.sh"
cleanup() {
  local rc=$?
  stop_slurm "$work/cluster"
  if [ $rc -ne 0 ]; then
    echo "--- failed; logs:" >&2
    for f in "$work"/slurm.out "$work"/slurm-out/logs/*.log "$work/cluster/slurmctld.log"; do
      [ -f "$f" ] && { echo "== $f" >&2; tail -15 "$f" >&2; }
    done
  fi
  rm -rf "$work"
  exit $rc
}
trap cleanup EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }

# Six small bridges of different seeds; b1-b3 are evaluated against their own class column.
mkdir -p "$work/clouds"
echo "name,path,truth" > "$work/manifest.csv"
# b2, the one cancelled, is larger so that it is still running when scancel reaches it.
for i in 0 1 2 3 4 5; do
  points=30000; [ "$i" -eq 2 ] && points=400000
  "$cli" simulate "seed:$((i + 40))" --mode sampling --points "$points" --seed "$i" \
    --out "$work/clouds/b$i.ply" -q >/dev/null
  truth=""; [ "$i" -ge 1 ] && [ "$i" -le 3 ] && truth=class
  echo "b$i,clouds/b$i.ply,$truth" >> "$work/manifest.csv"
done

mkdir -p "$work/cluster"
start_slurm "$work/cluster"

# 1. Slurm, one task killed while it runs.
set +e
"$cli" batch "$work/manifest.csv" --out "$work/slurm-out" --engine slurm --cpus-per-task 1 \
  --poll 0.3 > "$work/slurm.out" 2>&1 &
batch_pid=$!
set -e
# Cancel task 2 once its bridge process has started (its log exists), so it dies mid-run.
victim=""
for _ in $(seq 1 600); do
  victim=$(squeue -h -o '%i %T' 2>/dev/null | awk '$1 ~ /_2$/ && $2 == "RUNNING" {print $1}')
  [ -n "$victim" ] && [ -e "$work/slurm-out/logs/b2.log" ] && break
  victim=""
  sleep 0.1
done
[ -n "$victim" ] || fail "array task 2 never ran"
scancel "$victim"
set +e
wait "$batch_pid"
rc=$?
set -e
cat "$work/slurm.out"
[ "$rc" -eq 1 ] || fail "the batch with a cancelled task exited $rc, expected 1"
grep -q "submitted Slurm job" "$work/slurm.out" || fail "no submission message"
grep -q "^#SBATCH --array=0-5$" "$work/slurm-out/slurm/batch-1.sbatch" || fail "array spec"
grep -Eq "b2 +FAILED: Slurm task ${victim} ended CANCELLED" "$work/slurm.out" \
  || fail "the summary does not name the cancelled bridge b2 and its state"
csv="$work/slurm-out/inventory.csv"
grep -q '"bridges_failed": 1,' "$work/slurm-out/inventory.json" || fail "inventory.json: failed count"
grep -Eq '^b2,failed,.*CANCELLED' "$csv" || fail "inventory.csv does not name b2 as cancelled"
for n in b0 b1 b3 b4 b5; do grep -q "^$n,ok," "$csv" || fail "inventory.csv: $n not ok"; done
grep -q '^all bridges with a truth,pooled' "$csv" || fail "inventory.csv: no pooled IoU"
grep -q "href='logs/b2.log'" "$work/slurm-out/inventory.html" || fail "inventory.html: no log link for b2"
[ -f "$work/slurm-out/logs/b2.log" ] || fail "no log of the cancelled bridge"
grep -q "b2" "$work/slurm-out/inventory.html"
for n in b0 b1 b3 b4 b5; do
  [ -s "$work/slurm-out/bridges/$n/$n.trestle" ] || fail "no project for $n"
done

# 2. The local engine writes the same predictions, byte for byte.
"$cli" batch "$work/manifest.csv" --out "$work/local-out" --jobs 2 -q > "$work/local.out" 2>&1 \
  || { cat "$work/local.out"; fail "the local batch failed"; }
for n in b0 b1 b3 b4 b5; do
  cmp "$work/slurm-out/bridges/$n/$n.pred.ply" "$work/local-out/bridges/$n/$n.pred.ply" \
    || fail "$n: Slurm and local predictions differ"
  cmp "$work/slurm-out/bridges/$n/$n.iou.json" "$work/local-out/bridges/$n/$n.iou.json" 2>/dev/null \
    || [ ! -e "$work/local-out/bridges/$n/$n.iou.json" ] || fail "$n: IoU reports differ"
done

# 3. Without --retry-failed nothing runs; with it only b2, as a one-task array.
"$cli" batch "$work/manifest.csv" --out "$work/slurm-out" --engine slurm --poll 0.3 \
  > "$work/again.out" 2>&1 && fail "a batch with a failed bridge exited 0"
grep -q "0 to run, 5 complete (skipped), 1 failed before" "$work/again.out" || { cat "$work/again.out"; fail "plan without --retry-failed"; }
[ ! -e "$work/slurm-out/slurm/batch-2.sbatch" ] || fail "a script was written with nothing to run"
mkdir -p "$work/before"
for n in b0 b1 b3 b4 b5; do cp -p "$work/slurm-out/bridges/$n/result.json" "$work/before/$n.json"; done
"$cli" batch "$work/manifest.csv" --out "$work/slurm-out" --engine slurm --cpus-per-task 1 \
  --poll 0.3 --retry-failed > "$work/retry.out" 2>&1 || { cat "$work/retry.out"; fail "--retry-failed failed"; }
cat "$work/retry.out"
grep -q "1 to run, 5 complete (skipped)" "$work/retry.out" || fail "retry plan"
grep -q "^#SBATCH --array=2$" "$work/slurm-out/slurm/batch-2.sbatch" || fail "the retry array is not task 2 alone"
cmp "$work/slurm-out/bridges/b2/b2.pred.ply" "$work/local-out/bridges/b2/b2.pred.ply" \
  || fail "b2 after the retry differs from the local engine"
for n in b0 b1 b3 b4 b5; do
  cmp "$work/before/$n.json" "$work/slurm-out/bridges/$n/result.json" || fail "$n was recomputed"
done
grep -q '"bridges_failed": 0' "$work/slurm-out/inventory.json" || fail "inventory after the retry"
echo "slurm batch test passed"

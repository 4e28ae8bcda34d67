#!/usr/bin/env bash
# trestle-cli batch --engine local end to end on small generated bridges:
#  - bad input: a missing cloud, a duplicate name and a cloud that is not a point cloud are each
#    named with the reason, the other bridges still run, the exit code is 1;
#  - the outputs: prediction, project, IoU report for the bridge with a truth, the inventory;
#  - resumption: a second run recomputes nothing, a changed cloud alone is recomputed, a failed
#    bridge waits for --retry-failed;
#  - --engine slurm without sbatch names every bridge and exits 1; --dry-run writes the script.
# Usage: local-test.sh TRESTLE_CLI
set -euo pipefail
cli=$(readlink -f "$1")
work=$(mktemp -d /tmp/trestle-batch-test.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; for f in "$work"/*.out; do echo "== $f" >&2; cat "$f" >&2; done; exit 1; }

mkdir -p "$work/clouds"
for i in 1 2; do
  "$cli" simulate "seed:$((i + 60))" --mode sampling --points 20000 --seed "$i" \
    --out "$work/clouds/bridge$i.ply" -q >/dev/null
done
echo "not a point cloud" > "$work/clouds/broken.ply"
cat > "$work/manifest.json" <<JSON
{"bridges": [
  {"name": "one", "path": "clouds/bridge1.ply", "truth": "class"},
  {"name": "two", "path": "clouds/bridge2.ply"},
  {"name": "ghost", "path": "clouds/nowhere.laz"},
  {"name": "one", "path": "clouds/bridge2.ply"},
  {"name": "broken", "path": "clouds/broken.ply"}
]}
JSON

set +e
"$cli" batch "$work/manifest.json" --out "$work/out" --jobs 2 > "$work/first.out" 2>&1
rc=$?
set -e
[ "$rc" -eq 1 ] || fail "exit code $rc with bad bridges, expected 1"
grep -q "5 bridges: 3 to run, 0 complete (skipped), 0 failed before, 2 cannot run" "$work/first.out" || fail "plan"
grep -q "ghost: cannot run: the cloud .*nowhere.laz does not exist" "$work/first.out" || fail "missing cloud not named"
grep -q "one: cannot run: duplicate bridge name 'one' (also on line 1" "$work/first.out" || fail "duplicate not named"
grep -Eq "broken +FAILED: .*broken.ply: is not a PLY file" "$work/first.out" || fail "unreadable cloud not named"
grep -Eq "^  one +FAILED: manifest line 4: duplicate bridge name 'one' \(also on line 1 of the manifest\)$" "$work/first.out" || fail "duplicate row"
grep -q "3 of 5 bridges failed" "$work/first.out" || fail "failure count"
for f in bridges/one/one.pred.ply bridges/one/one.trestle bridges/one/one.iou.json bridges/one/one.iou.html \
  bridges/two/two.pred.ply bridges/two/two.trestle inventory.html inventory.json inventory.csv logs/broken.log; do
  [ -s "$work/out/$f" ] || fail "missing output $f"
done
[ ! -e "$work/out/bridges/two/two.iou.json" ] || fail "an IoU report without a truth"
grep -q "pooled mIoU over the bridges with a truth" "$work/first.out" || fail "no pooled IoU"
grep -q "href='bridges/one/one.trestle'" "$work/out/inventory.html" || fail "no project link"
"$cli" info "$work/out/bridges/one/one.pred.ply" > "$work/info.out" 2>&1 || fail "info on the prediction"
grep -q "confidence" "$work/info.out" || fail "the prediction has no confidence column"

# Resumption: nothing to recompute; the broken bridge waits for --retry-failed.
cp -p "$work/out/bridges/one/result.json" "$work/one-result.json"
set +e
"$cli" batch "$work/manifest.json" --out "$work/out" -q > "$work/second.out" 2>&1
set -e
grep -q "5 bridges: 0 to run, 2 complete (skipped), 1 failed before (--retry-failed runs them again), 2 cannot run" \
  "$work/second.out" || fail "second run plan"
cmp -s "$work/one-result.json" "$work/out/bridges/one/result.json" || fail "a complete bridge was recomputed"
"$cli" simulate "seed:70" --mode sampling --points 20000 --seed 9 --out "$work/clouds/bridge2.ply" -q >/dev/null
set +e
"$cli" batch "$work/manifest.json" --out "$work/out" -q --retry-failed > "$work/third.out" 2>&1
set -e
grep -q "5 bridges: 2 to run, 1 complete (skipped), 0 failed before, 2 cannot run" "$work/third.out" \
  || fail "a changed cloud and a retried failure should run, the rest not"
cmp -s "$work/one-result.json" "$work/out/bridges/one/result.json" || fail "bridge one was recomputed"

# Slurm without sbatch: every bridge to run is named, exit 1; --dry-run writes the script only.
printf 'clouds/bridge1.ply\nclouds/bridge2.ply\n' > "$work/list.txt"
set +e
PATH=/nonexistent "$cli" batch "$work/list.txt" --out "$work/slurm" --engine slurm > "$work/nosbatch.out" 2>&1
rc=$?
set -e
[ "$rc" -eq 1 ] || fail "missing sbatch exited $rc"
for n in bridge1 bridge2; do
  grep -Eq "^  $n +FAILED: sbatch not found" "$work/nosbatch.out" || fail "missing sbatch not reported for $n"
done
PATH=/nonexistent "$cli" batch "$work/list.txt" --out "$work/dry" --engine slurm --dry-run \
  --partition survey --time 2:00:00 --mem 6G > "$work/dry.out" 2>&1 || fail "dry run"
script="$work/dry/slurm/batch-1.sbatch"
grep -q "^#SBATCH --array=0-1$" "$script" || fail "dry-run array"
grep -q "^#SBATCH --partition=survey$" "$script" || fail "dry-run partition"
grep -q "^#SBATCH --time=2:00:00$" "$script" || fail "dry-run time"
grep -q "^#SBATCH --mem=6144M$" "$script" || fail "dry-run mem"
[ ! -d "$work/dry/bridges" ] || fail "a dry run computed bridges"
echo "local batch test passed"

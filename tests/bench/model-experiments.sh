#!/usr/bin/env bash
# Rebuilds the shipped model and measures how it holds on clouds it was not trained on. Long: the
# data take about an hour, training is budgeted at under 2.5 h on 2 cores. Data stay outside git
# in $DATA; every step skips what it already made, and `shipped` resumes an interrupted run.
#
#   tests/bench/model-experiments.sh [data|thinned|shipped|eval|real|density|loso|all]
#
# Bridges come from the varied generator (`dataset --mix default`: every family, sensor and
# density): training seeds 1000-1063, validation 2000-2005, held-out test 3000-3013 (never used
# for training, validation or calibration). Every cloud is partitioned once with the default
# recipe, the one the brush uses, so a prediction and a correction share superpoints.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BIN=${BIN:-$ROOT/build/bin}
DATA=${DATA:-/work/data/model}
REAL=${REAL:-$ROOT/../shared/data/real}
CLI="$BIN/trestle-cli"
THREADS=${THREADS:-2}
mkdir -p "$DATA" && cd "$DATA"
step=${1:-all}

partition() # cloud out
{
  [ -f "$2" ] || "$CLI" partition "$1" --out "$2" --threads "$THREADS" -q
}

# Training settings of the shipped model (README "Model"): 64 bridges and their 64 thinned
# copies, 2 crops of 20 m radius per cloud and epoch, the cosine schedule over EPOCHS.
EPOCHS=${EPOCHS:-20}
TRAIN_OPTS=(--max-voxels 16 --neighbours 12 --threads "$THREADS" --seed 1 --crop-radius 20
  --crops-per-cloud 2 --lr 1e-3)

data()
{
  [ -f train/manifest.json ] || "$CLI" dataset --mix default --count 64 --seed 1000 --out train -q
  [ -f val/manifest.json ] || "$CLI" dataset --mix default --count 6 --seed 2000 --out val -q
  [ -f test/manifest.json ] || "$CLI" dataset --mix default --count 14 --seed 3000 --out test -q
  mkdir -p part lists
  for set in train val test; do
    for cloud in "$set"/bridge_*.ply; do
      [[ $cloud == *.scene.ply ]] && continue
      partition "$cloud" "part/${set}_$(basename "$cloud" .ply | sed 's/bridge_//').tpart"
    done
  done
  thinned
  ls "$DATA"/part/train_*.tpart "$DATA"/part/thin_*.tpart > lists/train.txt
  ls "$DATA"/part/val_*.tpart > lists/val.txt
}

# A sparser copy of every training bridge, one point per 0.1, 0.2 or 0.4 m cell in turn: the
# densities of far-off terrestrial returns and airborne tiles, which the simulated sensors
# reach only in part. Each copy is partitioned on its own, as a user's sparse cloud would be.
thinned()
{
  mkdir -p thin part
  local voxels=(0.1 0.2 0.4) i=0
  for cloud in train/bridge_*.ply; do
    [[ $cloud == *.scene.ply ]] && continue
    local n; n=$(basename "$cloud" .ply | sed 's/bridge_//')
    local v=${voxels[$((i % 3))]} out="thin/train_$n.ply"
    i=$((i + 1))
    [ -f "part/thin_$n.tpart" ] && continue
    [ -f "$out" ] || "$CLI" convert "$cloud" "$out" --thin "$v" -q
    partition "$out" "part/thin_$n.tpart"
  done
}

shipped()
{
  mkdir -p runs
  local resume=()
  [ -f runs/bridge-spt.tmodel.last ] && resume=(--init runs/bridge-spt.tmodel.last --resume)
  "$CLI" train --train lists/train.txt --val lists/val.txt --epochs "$EPOCHS" "${TRAIN_OPTS[@]}" \
    "${resume[@]}" --out runs/bridge-spt.tmodel | tee -a runs/bridge-spt.log
}

# The sensor and family of a test bridge, from its manifest entry.
draw_of() # index -> "sensor family"
{
  python3 -c 'import json, sys
b = json.load(open("test/manifest.json"))["bridges"][int(sys.argv[1])]
print(b["sensor"], b["draw"]["family"].replace(" ", "-"))' "$1"
}

evaluate() # model tag -> eval/<tag>-*.txt: all test bridges, per sensor, per family
{
  local model=$1 tag=$2
  mkdir -p eval pred
  for cloud in test/bridge_*.ply; do # (the data step makes these; here for a partial run)
    [[ $cloud == *.scene.ply ]] || partition "$cloud" "part/test_$(basename "$cloud" .ply | sed 's/bridge_//').tpart"
  done
  local -A bySensor byFamily
  local all=()
  for tpart in part/test_*.tpart; do
    local i; i=$(basename "$tpart" .tpart | sed 's/test_//')
    local cloud="test/bridge_$i.ply" out="pred/$tag-test_$i.ply"
    [ -f "$out" ] || "$CLI" infer "$cloud" --model "$model" --partition "$tpart" --out "$out" -q \
      > "pred/$tag-test_$i.txt"
    read -r sensor family < <(draw_of "$((10#$i))")
    bySensor[$sensor]+=" --truth $cloud --pred $out"
    byFamily[$family]+=" --truth $cloud --pred $out"
    all+=(--truth "$cloud" --pred "$out")
  done
  "$CLI" eval "${all[@]}" --report "eval/$tag-all.json" -q > "eval/$tag-all.txt"
  for s in "${!bySensor[@]}"; do
    # shellcheck disable=SC2086
    "$CLI" eval ${bySensor[$s]} -q > "eval/$tag-sensor-$s.txt"
  done
  for f in "${!byFamily[@]}"; do
    # shellcheck disable=SC2086
    "$CLI" eval ${byFamily[$f]} -q > "eval/$tag-family-$f.txt"
  done
  summary "$tag"
}

summary() # tag: one line per group, mIoU and parapet IoU of the pooled points
{
  for f in eval/"$1"-*.txt; do
    local block; block=$(awk '/^all clouds/{p=1} p' "$f"); [ -n "$block" ] || block=$(cat "$f")
    printf '%-40s %s | parapet %s\n' "$(basename "$f" .txt)" \
      "$(grep -m1 -o 'mIoU [0-9.]* %' <<< "$block")" \
      "$(awk '$1=="parapet"{print $2}' <<< "$block" | tail -1)"
  done | tee "eval/$1-summary.txt"
}

demo() # model tag: the bundled demo bridge
{
  local demo=$ROOT/resources/demo/demo-bridge.ply
  "$CLI" infer "$demo" --model "$1" --out "pred/$2-demo.ply" -q > /dev/null
  "$CLI" eval --truth "$demo" --pred "pred/$2-demo.ply" -q | tee "eval/$2-demo.txt"
}

real() # model tag: the real clouds (airborne tiles against the agency's deck code, TLS piers)
{
  local model=$1 tag=$2
  mkdir -p eval pred
  for tile in ahn3-delft-1 ahn3-delft-2 ign-0299; do
    "$CLI" infer "$REAL/airborne-bridges/$tile.laz" --model "$model" --out "pred/$tag-$tile.ply" -q \
      > /dev/null
    # Bridge IoU: every scored point that is not the deck is a negative (unclassified and water
    # too); background kept: the share of ground, vegetation and building points left background.
    "$CLI" eval --truth "$REAL/airborne-bridges/$tile.laz" --pred "pred/$tag-$tile.ply" \
      --bridge-codes 17,26 --background-codes 1,2,3,4,5,6,9 -q | tee "eval/$tag-real-$tile.txt"
    "$CLI" eval --truth "$REAL/airborne-bridges/$tile.laz" --pred "pred/$tag-$tile.ply" \
      --bridge-codes 17,26 --background-codes 2,3,4,5,6 -q > "eval/$tag-real-$tile-kept.txt"
  done
  for pier in pier_1 pier_2; do
    "$CLI" infer "$REAL/bridge-pier-tls/$pier.txt" --model "$model" --out "pred/$tag-$pier.ply" -q \
      > /dev/null
    "$CLI" eval --truth "$REAL/bridge-pier-tls/$pier.txt" --pred "pred/$tag-$pier.ply" \
      --truth-class substructure -q | tee "eval/$tag-real-$pier.txt"
  done
}

density() # model tag: a dense held-out bridge (VLP-16, 3.6 M points) thinned to 0.05 ... 0.4 m
{
  local model=$1 tag=$2 b=${DENSITY_BRIDGE:-008}
  mkdir -p thin
  for v in 0.05 0.1 0.2 0.4; do
    [ -f "thin/test_$b-$v.ply" ] || "$CLI" convert test/bridge_$b.ply "thin/test_$b-$v.ply" \
      --thin "$v" -q
    "$CLI" infer "thin/test_$b-$v.ply" --model "$model" --out "pred/$tag-thin-$v.ply" -q > /dev/null
    "$CLI" eval --truth "thin/test_$b-$v.ply" --pred "pred/$tag-thin-$v.ply" -q \
      > "eval/$tag-thin-$v.txt"
    printf 'bridge %s thinned to %s m: %s\n' "$b" "$v" \
      "$(grep -m1 -o 'mIoU [0-9.]* %' "eval/$tag-thin-$v.txt")"
  done | tee "eval/$tag-density.txt"
}

loso() # leave one sensor out: train without the rosette (livox) bridges and their thinned copies, test on them
{
  mkdir -p runs
  python3 -c 'import json, os
for i, b in enumerate(json.load(open("train/manifest.json"))["bridges"]):
    if not b["sensor"].startswith("livox"):
        print(os.path.abspath(f"part/train_{i:03d}.tpart"))
        print(os.path.abspath(f"part/thin_{i:03d}.tpart"))' > lists/train-no-livox.txt
  if [ ! -f runs/no-livox.done ]; then
    local resume=()
    [ -f runs/no-livox.tmodel.last ] && resume=(--init runs/no-livox.tmodel.last --resume)
    "$CLI" train --train lists/train-no-livox.txt --val lists/val.txt --epochs "$EPOCHS" \
      "${TRAIN_OPTS[@]}" "${resume[@]}" --out runs/no-livox.tmodel | tee -a runs/no-livox.log
    touch runs/no-livox.done
  fi
  evaluate runs/no-livox.tmodel no-livox
}

case $step in
  data) data ;;
  thinned) thinned ;;
  shipped) shipped ;;
  eval) evaluate runs/bridge-spt.tmodel shipped; demo runs/bridge-spt.tmodel shipped ;;
  real) real runs/bridge-spt.tmodel shipped ;;
  density) density runs/bridge-spt.tmodel shipped ;;
  loso) loso ;;
  all) data; shipped; evaluate runs/bridge-spt.tmodel shipped; demo runs/bridge-spt.tmodel shipped
    real runs/bridge-spt.tmodel shipped; density runs/bridge-spt.tmodel shipped ;;
  *) echo "usage: $0 [data|thinned|shipped|eval|real|density|loso|all]" >&2; exit 2 ;;
esac

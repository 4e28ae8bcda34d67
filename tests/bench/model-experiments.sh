#!/usr/bin/env bash
# Rebuilds the shipped model and runs the README's model experiments (paper Tables 4 and 7 on
# our synthetic data). Long: hours on 2 shared cores. Data stays outside git in $DATA.
#
#   tests/bench/model-experiments.sh [data|shipped|eval|table7|table4|all]
#
# Seeds: training bridges 1000-1007, validation 2000-2001, held-out test 3000-3002 (never used
# for training or validation). Every bridge is partitioned once (.tpart); training reads the
# partitions, and the model records their recipe so `infer` partitions a new cloud the same way.
set -euo pipefail
BIN=${BIN:-$(cd "$(dirname "$0")/../.." && pwd)/build/bin}
DATA=${DATA:-/work/data/model}
CLI="$BIN/trestle-cli"
VOXEL=0.1
# The shipped model's partition recipe: plain distance edge weights, no fine verticality, an
# isotropic spatial term (what partitions were before crease weights and the vertical factor
# became the defaults; the model header records it), whole voxels (no contact refinement).
RECIPE=(--voxel $VOXEL --crease-k 0 --fine-verticality 0 --vertical-factor 1 --refine-contacts false)
mkdir -p "$DATA" && cd "$DATA"
step=${1:-all}

partition() # cloud out [extra options]
{
  local cloud=$1 out=$2; shift 2
  [ -f "$out" ] || "$CLI" partition "$cloud" "${RECIPE[@]}" "$@" --out "$out" -q
}

# Training settings of the shipped model (see the README for what each one is for).
TRAIN_OPTS=(--max-voxels 16 --neighbours 12 --threads 1 --seed 1 --crop-radius 20 --crops-per-cloud 12)

data()
{
  [ -f uav-train/manifest.json ] || "$CLI" dataset --mode uav --count 8 --seed 1000 --out uav-train -q
  [ -f uav-val/manifest.json ] || "$CLI" dataset --mode uav --count 2 --seed 2000 --out uav-val -q
  [ -f uav-test/manifest.json ] || "$CLI" dataset --mode uav --count 3 --seed 3000 --out uav-test -q
  mkdir -p part01 lists
  for set in train val test; do
    for cloud in uav-$set/bridge_*.ply; do
      [[ $cloud == *.scene.ply ]] && continue
      partition "$cloud" "part01/${set}_$(basename "$cloud" .ply | sed 's/bridge_//').tpart"
    done
  done
  ls "$DATA"/part01/train_*.tpart > lists/train-uav.txt
  ls "$DATA"/part01/val_*.tpart > lists/val-uav.txt
}

shipped()
{
  mkdir -p runs
  "$CLI" train --train lists/train-uav.txt --val lists/val-uav.txt --epochs 50 --lr 8e-4 \
    "${TRAIN_OPTS[@]}" --out runs/bridge-spt.tmodel | tee runs/bridge-spt.log
}

evaluate() # model partition-dir tag -> eval/<tag>.html/.json and per-bridge figures
{
  local model=$1 dir=$2 tag=$3 args=()
  mkdir -p eval pred
  for i in 000 001 002; do
    "$CLI" infer "uav-test/bridge_$i.ply" --model "$model" --partition "$dir/test_$i.tpart" \
      --out "pred/$tag-test_$i.ply" -q > "pred/$tag-test_$i.txt"
    args+=(--truth "uav-test/bridge_$i.ply" --pred "pred/$tag-test_$i.ply")
  done
  "$CLI" eval "${args[@]}" --report "eval/$tag.html" --report "eval/$tag.json" -q \
    | tee "eval/$tag.txt"
  rm -f pred/$tag-test_*.ply
}

# The experiments are short runs (4 training bridges, 10 epochs of 8 crops each, last epoch, no
# validation), both sides alike; the shipped model's run is far longer.
SHORT_OPTS=(--epochs 10 --lr 8e-4 --max-voxels 16 --neighbours 12 --threads 1 --seed 1 --crop-radius 20 --crops-per-cloud 8)

table7() # 4 sampled vs 4 simulated training bridges (same scenes), no validation, last epoch
{
  [ -f sampling-train/manifest.json ] || "$CLI" dataset --mode sampling --count 4 --seed 1000 --out sampling-train -q
  mkdir -p part01s runs
  for i in 0 1 2 3; do partition sampling-train/bridge_00$i.ply part01s/train_00$i.tpart; done
  "$CLI" train --train part01s/train_00{0,1,2,3}.tpart "${SHORT_OPTS[@]}" \
    --out runs/t7-sampling.tmodel | tee runs/t7-sampling.log
  "$CLI" train --train part01/train_00{0,1,2,3}.tpart "${SHORT_OPTS[@]}" \
    --out runs/t7-uav.tmodel | tee runs/t7-uav.log
  evaluate runs/t7-sampling.tmodel part01 t7-sampling
  evaluate runs/t7-uav.tmodel part01 t7-uav
}

table4() # lambda settings: 4 training bridges, short runs, last epoch, test partitions alike
{
  for setting in "0.05,0.1,0.2:lam005" "0.1,0.2,0.4:lam01" "0.2,0.4,0.8:lam02"; do
    IFS=: read -r lambdas dir <<< "$setting"
    mkdir -p "$dir"
    for i in 0 1 2 3; do partition uav-train/bridge_00$i.ply "$dir/train_00$i.tpart" --lambda "$lambdas"; done
    # (lam01 is part01's recipe; partitioning again keeps the loop simple)
    for i in 0 1 2; do partition uav-test/bridge_00$i.ply "$dir/test_00$i.tpart" --lambda "$lambdas"; done
    "$CLI" train --train "$dir"/train_00{0,1,2,3}.tpart "${SHORT_OPTS[@]}" \
      --out "runs/t4-$dir.tmodel" | tee "runs/t4-$dir.log"
    evaluate "runs/t4-$dir.tmodel" "$dir" "t4-$dir"
  done
}

case $step in
  data) data ;;
  shipped) shipped ;;
  eval) evaluate runs/bridge-spt.tmodel part01 shipped ;;
  table7) table7 ;;
  table4) table4 ;;
  all) data; shipped; evaluate runs/bridge-spt.tmodel part01 shipped; table7; table4 ;;
  *) echo "usage: $0 [data|shipped|eval|table7|table4|all]" >&2; exit 2 ;;
esac

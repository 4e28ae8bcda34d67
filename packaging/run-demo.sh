#!/usr/bin/env bash
# The README's main command: installs the Debian packages, builds, and opens the bundled demo
# bridge in the GUI. Without a display it runs the headless job on the demo (inspect, partition,
# predict and score when a model is shipped, render a picture) and says where the output went.
set -euo pipefail
cd "$(dirname "$0")/.."
bash packaging/install-deps.sh
bash packaging/build.sh
demo=resources/demo/demo-bridge.ply
bin=build/bin
if [ -n "${DISPLAY:-}" ] && [ "${TRESTLE_HEADLESS:-0}" != 1 ]; then
  exec "$bin/trestle" "$demo"
fi

out=out/demo
mkdir -p "$out"
echo "No display: running the headless job on $demo"
echo "== info"
"$bin/trestle-cli" info "$demo" | tee "$out/info.txt"
echo "== partition"
"$bin/trestle-cli" partition "$demo" --out "$out/demo-bridge.tpart" --cloud-out "$out/demo-bridge-superpoints.ply"
"$bin/trestle-cli" info "$out/demo-bridge.tpart" | tee "$out/partition.txt"
if "$bin/trestle-cli" infer --help >/dev/null 2>&1 && ls resources/models/*.tmodel >/dev/null 2>&1; then
  echo "== predict and score"
  "$bin/trestle-cli" infer "$demo" --out "$out/demo-bridge-pred.ply"
  "$bin/trestle-cli" eval --truth "$demo" --pred "$out/demo-bridge-pred.ply" --report "$out/iou.html"
  "$bin/trestle-cli" eval --truth "$demo" --pred "$out/demo-bridge-pred.ply" --report "$out/iou.json"
fi
echo "== picture (software GL under Xvfb)"
if command -v xvfb-run >/dev/null; then
  xvfb-run -a -s "-screen 0 1600x1200x24" "$bin/trestle" --screenshot "$out/demo-bridge.png" \
    --size 1280x800 "$demo" || echo "(screenshot failed; the rest of the output stands)"
fi
echo
echo "Output is in $(pwd)/$out:"
ls -l "$out"

#!/usr/bin/env bash
# The README's main command: installs the Debian packages, builds, and opens the bundled demo
# bridge in the GUI. Without a display it runs the headless job on the demo and says where the
# output went.
set -euo pipefail
cd "$(dirname "$0")/.."
bash packaging/install-deps.sh
bash packaging/build.sh
demo=resources/demo/demo-bridge.ply
out=out/demo
if [ -n "${DISPLAY:-}" ] && [ "${TRESTLE_HEADLESS:-0}" != 1 ]; then
  exec build/bin/trestle "$demo"
fi
mkdir -p "$out"
echo "No display: running the headless job on $demo"
build/bin/trestle-cli info "$demo" | tee "$out/info.txt"
build/bin/trestle-cli convert "$demo" "$out/demo-bridge.las"
echo
echo "Output is in $(pwd)/$out:"
ls -l "$out"

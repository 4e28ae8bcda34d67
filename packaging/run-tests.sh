#!/usr/bin/env bash
# The README's test command: installs the Debian packages, builds everything, runs the whole
# suite (core, CLI, GUI under Xvfb, bounded fuzzing) and ends with ctest's summary line.
set -euo pipefail
cd "$(dirname "$0")/.."
bash packaging/install-deps.sh
bash packaging/build.sh
cd build
# GUI tests open a real window: give the whole run one virtual X display.
exec xvfb-run -a -s "-screen 0 1600x1200x24" ctest --output-on-failure --timeout 900 -j 2

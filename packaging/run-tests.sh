#!/usr/bin/env bash
# The README's test command: installs the Debian packages, builds everything, runs the whole
# suite (core, CLI, GUI under Xvfb, bounded fuzzing) and ends with ctest's summary line.
set -euo pipefail
cd "$(dirname "$0")/.."
bash packaging/install-deps.sh
# libFuzzer targets first: clang with ASan + UBSan (UB aborts), only the fuzz binaries, in their
# own build folder; the main build then runs each for a bounded time as ctest tests fuzz.<format>.
mkdir -p build-fuzz
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_CXX_FLAGS=-fno-sanitize-recover=all \
  -DTRESTLE_FUZZ=ON -DTRESTLE_BUILD_GUI=OFF -DTRESTLE_BUILD_BENCH=OFF \
  "-DTRESTLE_SANITIZE=fuzzer-no-link;address;undefined" >build-fuzz/configure.log 2>&1 ||
  { tail -40 build-fuzz/configure.log; exit 1; }
cmake --build build-fuzz --target trestle-fuzz -j "$(nproc 2>/dev/null || echo 2)"
bash packaging/build.sh -DTRESTLE_FUZZ_BIN_DIR="$PWD/build-fuzz/tests/fuzz"
cd build
# GUI tests open a real window: give the whole run one virtual X display. A test without a
# TIMEOUT of its own gets 60 s; the long ones (fuzzing, the benchmark's quick mode, the Slurm
# batch, the GUI suites) set theirs.
exec xvfb-run -a -s "-screen 0 1600x1200x24" ctest --output-on-failure --timeout 60 -j 2

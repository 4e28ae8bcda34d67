#!/usr/bin/env bash
# Installs every Debian 12 package Trestle needs to build, test and run.
# Idempotent: a machine that already has them only pays for `dpkg -s`.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git ca-certificates ccache
  # required stack
  qtbase5-dev qttools5-dev qttools5-dev-tools libqt5opengl5-dev libqt5svg5-dev
  libvtk9-dev libvtk9-qt-dev libopenmpi-dev
  libpcl-dev libeigen3-dev libopenmesh-dev
  libtorch-dev libopenblas0-pthread
  libembree-dev libtbb-dev libnanoflann-dev libsqlite3-dev libboost-graph-dev
  libgtest-dev libgmock-dev
  # small, well-kept libraries we use instead of hand-written code
  nlohmann-json3-dev libcli11-dev
  # PNG previews of generated datasets (trestle-cli dataset --preview)
  zlib1g-dev
  # the Slurm test of trestle-cli batch: a one-node cluster on localhost (tests/slurm)
  slurm-wlm munge
  # fuzzing (libFuzzer ships with clang)
  clang-14 libclang-rt-14-dev
  # headless GUI tests and screenshots
  xvfb xauth mesa-utils libgl1-mesa-dri fonts-dejavu-core
  # Korean interface: CJK glyphs, Qt's own Korean strings (dialog buttons); the packaging test
  # validates the desktop entry and the AppStream metainfo
  fonts-noto-cjk qttranslations5-l10n desktop-file-utils appstream
)

# `--bench` adds the reference tools the benchmarks compare against (CloudCompare; Node.js for
# the laz-perf reference decoder, whose npm package is installed below).
if [ "${1:-}" = "--bench" ]; then
  packages+=(cloudcompare hyperfine time)
  command -v node >/dev/null 2>&1 || packages+=(nodejs npm)
fi
# `--manual` adds what packaging/take-manual-screenshots.sh drives the window with; `--deb` what
# packaging/test-deb-install.sh builds a clean Debian root with.
if [ "${1:-}" = "--manual" ]; then packages+=(xdotool imagemagick pngquant); fi
if [ "${1:-}" = "--deb" ]; then packages+=(debootstrap); fi

# The laz-perf reference of `trestle-bench laz` (benchmark only, never linked or shipped).
install_laz_reference() {
  if [ "${1:-}" = "--bench" ] && [ ! -d "$(dirname "$0")/../tests/bench/laz-reference/node_modules/laz-perf" ]; then
    (cd "$(dirname "$0")/../tests/bench/laz-reference" && npm ci --no-audit --no-fund >/dev/null)
    echo "install-deps: laz-perf reference installed (tests/bench/laz-reference)"
  fi
}

missing=()
for p in "${packages[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  install_laz_reference "${1:-}"
  exit 0
fi
echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
install_laz_reference "${1:-}"

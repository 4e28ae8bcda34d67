#!/usr/bin/env bash
# Installs Trestle's .deb into a clean Debian 12 (bookworm) root the way a user would
# (`apt-get install ./trestle_*.deb`) and runs it from /usr/bin: trestle-cli --version and info
# on the shipped demo, trestle --version, a screenshot under xvfb-run (and one in Korean), no
# unresolved libraries, desktop entry, metainfo, icons and man pages in place.
#
# Usage: sudo packaging/test-deb-install.sh [BUILD_DIR]        (default: build)
#   TRESTLE_DEB=path.deb  test this package instead of building one with CPack
#   TRESTLE_MIRROR=URL    Debian mirror (default: the host's first deb.debian.org-style URI)
#   KEEP_ROOT=1           leave the root in BUILD_DIR/deb-test/root for a look around
# Needs root, debootstrap and the mirror. Not part of packaging/run-tests.sh (CI): the first run
# debootstraps a base system (cached as BUILD_DIR/deb-test/bookworm-minbase.tar.gz) and every run
# downloads the package's dependencies (Qt, VTK, PCL, LibTorch: about 1 GB) into a fresh root.
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(realpath "${1:-build}")
work=$build/deb-test
root=$work/root
mkdir -p "$work"
log() { echo "test-deb-install: $*"; }
[ "$(id -u)" -eq 0 ] || { echo "test-deb-install: run as root (chroot, mount)" >&2; exit 2; }

# ---- the package --------------------------------------------------------------------------
if [ -n "${TRESTLE_DEB:-}" ]; then
  deb=$(realpath "$TRESTLE_DEB")
else
  log "building the package in $build"
  cmake --build "$build" --target trestle trestle-cli man translations -j "$(nproc)"
  rm -f "$build"/trestle_*.deb
  (cd "$build" && cpack -G DEB >"$work/cpack.log") || { tail -30 "$work/cpack.log"; exit 1; }
  deb=$(ls "$build"/trestle_*.deb)
fi
log "package $(basename "$deb") ($(du -h "$deb" | cut -f1))"
dpkg-deb -f "$deb" Depends | tr ',' '\n' | sed 's/^ */  depends: /'
dpkg-deb -f "$deb" Recommends | sed 's/^/  recommends: /'

# Every library the binaries link (NEEDED) must come from a package Depends names itself, not
# from one that happens to be pulled in by another dependency.
unpacked=$work/unpacked
rm -rf "$unpacked"
dpkg-deb -x "$deb" "$unpacked"
depends=$(dpkg-deb -f "$deb" Depends | tr ',|' '\n\n' | sed 's/(.*)//; s/ //g' | sort -u)
uncovered=0
for so in $(readelf -d "$unpacked"/usr/bin/* | sed -n 's/.*NEEDED.*\[\(.*\)\]/\1/p' | sort -u); do
  path=$(ldconfig -p | awk -v so="$so" '$1 == so && /x86-64/ && !found {print $NF; found = 1}')
  package=
  for candidate in "$path" "/usr${path#/usr}" "${path#/usr}"; do # dpkg knows one of /lib, /usr/lib
    [ -n "$path" ] && package=$(dpkg -S "$candidate" 2>/dev/null | head -1 | cut -d: -f1 || true)
    if [ -n "$package" ]; then break; fi
  done
  if [ -z "$package" ]; then log "  NEEDED $so: no package on this machine"; continue; fi
  grep -qx "$package" <<<"$depends" || { log "  NEEDED $so ($package) not in Depends"; uncovered=1; }
done
rm -rf "$unpacked"
[ "$uncovered" -eq 0 ] && log "every NEEDED library's package is in Depends" ||
  { log "Depends is incomplete"; exit 1; }

# ---- a clean Debian 12 root ------------------------------------------------------------------
mirror=${TRESTLE_MIRROR:-$(grep -hoE '^(URIs:|deb) +https?://[^ ]+' /etc/apt/sources.list \
  /etc/apt/sources.list.d/*.sources /etc/apt/sources.list.d/*.list 2>/dev/null |
  grep -m1 -E '/debian/?$' | awk '{print $2}' || true)}
mirror=${mirror:-http://deb.debian.org/debian}
base=$work/bookworm-minbase.tar.gz
if [ ! -s "$base" ]; then
  command -v debootstrap >/dev/null || apt-get install -y -qq debootstrap >/dev/null
  log "debootstrap bookworm from $mirror (once; cached in $base)"
  rm -rf "$work/base"
  debootstrap --variant=minbase bookworm "$work/base" "$mirror" >"$work/debootstrap.log" 2>&1 ||
    { tail -20 "$work/debootstrap.log"; exit 1; }
  tar -C "$work/base" -czf "$base" .
  rm -rf "$work/base"
fi

cleanup() {
  for m in dev proc; do mountpoint -q "$root/$m" && umount -R "$root/$m"; done
  [ "${KEEP_ROOT:-0}" = 1 ] || rm -rf "$root"
}
trap cleanup EXIT
rm -rf "$root"
mkdir -p "$root"
tar -C "$root" -xzf "$base"
mount -t proc proc "$root/proc"
mount --rbind /dev "$root/dev"
cp /etc/resolv.conf "$root/etc/resolv.conf"
in_root() { chroot "$root" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root \
  DEBIAN_FRONTEND=noninteractive "$@"; }
log "Debian $(cat "$root/etc/debian_version") root in $root"

cp "$deb" "$root/tmp/"
in_root apt-get update -qq
log "apt-get install ./$(basename "$deb")"
in_root sh -c "cd /tmp && apt-get install -y -qq ./$(basename "$deb")" >"$work/apt-install.log" 2>&1 ||
  { tail -40 "$work/apt-install.log"; exit 1; }
# Test tools only (not dependencies of the package): a virtual display, the validators.
in_root apt-get install -y -qq --no-install-recommends xvfb xauth desktop-file-utils \
  appstream >>"$work/apt-install.log" 2>&1 || { tail -20 "$work/apt-install.log"; exit 1; }

# ---- run it -------------------------------------------------------------------------------
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
log "trestle-cli --version: $(in_root /usr/bin/trestle-cli --version)"
log "trestle --version: $(in_root /usr/bin/trestle --version)"
in_root /usr/bin/trestle-cli info /usr/share/trestle/demo/demo-bridge.ply >"$work/info.txt" 2>&1 ||
  fail "trestle-cli info on the shipped demo"
log "trestle-cli info demo: $(grep -m1 -i 'points' "$work/info.txt" || head -1 "$work/info.txt")"

# The shipped model predicts on the shipped demo in the clean install (data found under /usr/share).
if [ -s "$root/usr/share/trestle/models/bridge-spt.tmodel" ]; then
  if in_root /usr/bin/trestle-cli infer -q /usr/share/trestle/demo/demo-bridge.ply --out /tmp/pred.ply \
    >"$work/infer.log" 2>&1 && in_root /usr/bin/trestle-cli eval --truth /usr/share/trestle/demo/demo-bridge.ply \
    --pred /tmp/pred.ply >"$work/eval.txt" 2>&1; then
    log "trestle-cli infer + eval on the demo with the shipped model: $(grep -m1 -i 'miou' "$work/eval.txt")"
  else
    cat "$work/infer.log" "$work/eval.txt" 2>/dev/null | tail -20; fail "trestle-cli infer/eval with the shipped model"
  fi
else
  log "no shipped model in the package (resources/models/bridge-spt.tmodel absent): infer not tried"
fi

for binary in /usr/bin/trestle /usr/bin/trestle-cli; do
  missing=$(in_root ldd "$binary" | grep 'not found' || true)
  [ -z "$missing" ] || fail "$binary: unresolved libraries (Depends incomplete): $missing"
done

shot() { # shot NAME ENV...: a screenshot of the demo from the installed binary
  local name=$1; shift
  in_root "$@" xvfb-run -a -s "-screen 0 1600x1200x24" /usr/bin/trestle --screenshot "/tmp/$name.png" \
    --size 1280x800 /usr/share/trestle/demo/demo-bridge.ply >"$work/$name.log" 2>&1 &&
    [ -s "$root/tmp/$name.png" ] && cp "$root/tmp/$name.png" "$work/$name.png"
}
if shot screenshot LANG=C.UTF-8; then
  log "trestle --screenshot: $work/screenshot.png ($(du -h "$work/screenshot.png" | cut -f1))"
else
  cat "$work/screenshot.log"; fail "trestle --screenshot under xvfb-run"
fi
help_ko=$(in_root LANG=ko_KR.UTF-8 /usr/bin/trestle --help 2>&1 || true)
grep -q "스크린샷" <<<"$help_ko" && log "LANG=ko_KR.UTF-8 trestle --help is in Korean (installed .qm found)" ||
  fail "LANG=ko_KR.UTF-8 trestle --help is not Korean"

# ---- installed files ------------------------------------------------------------------------
for f in /usr/share/applications/org.trestle.Trestle.desktop \
  /usr/share/metainfo/org.trestle.Trestle.metainfo.xml \
  /usr/share/icons/hicolor/scalable/apps/trestle.svg \
  /usr/share/man/man1/trestle.1.gz /usr/share/man/man1/trestle-cli.1.gz \
  /usr/share/trestle/schemas/bridge-4class.json /usr/share/trestle/translations/trestle_ko.qm; do
  [ -s "$root$f" ] || fail "missing $f"
done
for size in 16 32 48 64 128 256; do
  [ -s "$root/usr/share/icons/hicolor/${size}x${size}/apps/trestle.png" ] || fail "missing ${size}px icon"
done
in_root desktop-file-validate /usr/share/applications/org.trestle.Trestle.desktop ||
  fail "desktop-file-validate"
in_root appstreamcli validate --no-net /usr/share/metainfo/org.trestle.Trestle.metainfo.xml \
  >"$work/appstream.log" 2>&1 || { cat "$work/appstream.log"; fail "appstreamcli validate"; }
log "installed: $(in_root dpkg -L trestle | wc -l) paths, $(in_root dpkg-query -Wf '${Installed-Size}' trestle) KiB; root $(du -shx "$root" | cut -f1)"

if [ "$failures" -ne 0 ]; then
  log "$failures problem(s)"
  exit 1
fi
log "ok"

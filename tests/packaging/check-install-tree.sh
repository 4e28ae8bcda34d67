#!/usr/bin/env bash
# Installs a build into a scratch prefix (what CPack packs into the .deb) and checks it:
# binaries, data under share/trestle, desktop entry, AppStream metainfo, icons, man pages.
# Usage: check-install-tree.sh BUILD_DIR [SOURCE_DIR]
set -euo pipefail
build=${1:?usage: check-install-tree.sh BUILD_DIR [SOURCE_DIR]}
source=${2:-}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
prefix=$scratch/usr
cmake --install "$build" --prefix "$prefix" >"$scratch/install.log"

failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
need() { [ -s "$prefix/$1" ] || fail "missing $1"; }

for f in bin/trestle bin/trestle-cli \
  share/applications/org.trestle.Trestle.desktop share/metainfo/org.trestle.Trestle.metainfo.xml \
  share/mime/packages/org.trestle.Trestle.xml \
  share/icons/hicolor/scalable/apps/trestle.svg \
  share/man/man1/trestle.1.gz share/man/man1/trestle-cli.1.gz \
  share/trestle/schemas/bridge-4class.json share/trestle/translations/trestle_ko.qm \
  share/trestle/demo/demo-bridge.ply share/doc/trestle/copyright; do
  need "$f"
done

# The project type: declared with its glob, and opened by the desktop entry.
grep -q 'glob pattern="\*.trestle"' "$prefix/share/mime/packages/org.trestle.Trestle.xml" 2>/dev/null ||
  fail "the MIME package does not declare *.trestle"
grep -q '^MimeType=.*application/x-trestle-project;' "$prefix/share/applications/org.trestle.Trestle.desktop" ||
  fail "the desktop entry does not open application/x-trestle-project"

# Shipped models (resources/models, when the source tree has them) go to share/trestle/models.
if [ -n "$source" ]; then
  for model in "$source"/resources/models/*.tmodel; do
    [ -e "$model" ] && need "share/trestle/models/$(basename "$model")"
  done
fi

# PNG icons: the size in the folder name is the size in the file (IHDR width and height).
for size in 16 32 48 64 128 256; do
  png=$prefix/share/icons/hicolor/${size}x${size}/apps/trestle.png
  if [ ! -s "$png" ]; then fail "missing ${size}px icon"; continue; fi
  dims=$(od -An -tu1 -j16 -N8 "$png" | awk '{print $3*256+$4 "x" $7*256+$8}')
  [ "$dims" = "${size}x${size}" ] || fail "icon ${size}x${size} is $dims"
done

if command -v desktop-file-validate >/dev/null; then
  desktop-file-validate "$prefix/share/applications/org.trestle.Trestle.desktop" ||
    fail "desktop-file-validate"
else
  echo "note: desktop-file-validate not installed (desktop-file-utils); desktop entry not validated"
fi
if command -v appstreamcli >/dev/null; then
  appstreamcli validate --no-net "$prefix/share/metainfo/org.trestle.Trestle.metainfo.xml" \
    >"$scratch/appstream.log" 2>&1 || { cat "$scratch/appstream.log"; fail "appstreamcli validate"; }
fi

# Man pages: gzip-compressed roff that names the program and documents its options.
for page in trestle trestle-cli; do
  gz=$prefix/share/man/man1/$page.1.gz
  [ -s "$gz" ] || continue
  text=$(gzip -dc "$gz")
  grep -q "^\.TH $page 1" <<<"$text" || fail "$page.1 has no .TH header"
  grep -q -- "--version" <<<"$text" || fail "$page.1 does not document --version"
done
gzip -dc "$prefix/share/man/man1/trestle.1.gz" | grep -q -- "--lang" || fail "trestle.1 lacks --lang"
gzip -dc "$prefix/share/man/man1/trestle-cli.1.gz" | grep -q "^\.SH COMMANDS" ||
  fail "trestle-cli.1 lists no subcommands"

# The installed binaries run and find the installed catalogue (share/trestle next to bin/).
version=$("$prefix/bin/trestle-cli" --version)
grep -q "[0-9]\+\.[0-9]\+\.[0-9]\+" <<<"$version" || fail "trestle-cli --version printed '$version'"
help_ko=$(env -u DISPLAY "$prefix/bin/trestle" --lang ko --help 2>&1) || fail "trestle --help"
grep -q "스크린샷" <<<"$help_ko" || fail "trestle --lang ko --help is not in Korean"

if [ "$failures" -ne 0 ]; then
  echo "install tree: $failures problem(s)"
  exit 1
fi
echo "install tree: ok ($(find "$prefix" -type f | wc -l) files, $(du -sh "$prefix" | cut -f1))"

#!/usr/bin/env bash
# Screenshots of the real window for resources/manual/: runs trestle on the demo bridge under
# Xvfb and drives it with xdotool the way a user would (menus, F5/F6, the brush, the review
# panel, the export dialog), grabbing the screen with ImageMagick's `import` after each step.
#
# Usage: packaging/take-manual-screenshots.sh [BIN_DIR] [OUT_DIR] [LOCALE] [PREFIX]
#   BIN_DIR  holds trestle (default build/bin); OUT_DIR default resources/manual/images
#   LOCALE   the LANG the app runs under (default C.UTF-8; ko_KR.UTF-8 for the Korean window)
#   PREFIX   file name prefix (default: none; e.g. ko- for the Korean set)
# Needs: xvfb xdotool imagemagick pngquant (packaging/install-deps.sh --manual). Each PNG is
# reduced with pngquant to stay small. A step whose feature is missing (no model file for
# Predict) still takes its picture, which then shows what the user sees (the error message).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=$(realpath "${1:-build/bin}")
out=${2:-resources/manual/images}
locale=${3:-C.UTF-8}
prefix=${4:-}
demo=$(realpath resources/demo/demo-bridge.ply)
mkdir -p "$out"
for tool in Xvfb xdotool import pngquant; do
  command -v "$tool" >/dev/null || { echo "needs $tool (install-deps.sh --manual)" >&2; exit 2; }
done

scratch=$(mktemp -d)
display=:$((200 + $$ % 500))
Xvfb "$display" -screen 0 1280x860x24 -nolisten tcp >"$scratch/xvfb.log" 2>&1 &
xvfb=$!
app=
cleanup() {
  [ -n "$app" ] && kill "$app" 2>/dev/null || true
  kill "$xvfb" 2>/dev/null || true
  [ -n "${KEEP_LOG:-}" ] && cp "$scratch/app.log" "$KEEP_LOG"
  rm -rf "$scratch"
}
trap cleanup EXIT
export DISPLAY=$display
sleep 1

# A fresh configuration (no stored window state or language), the requested locale.
# From an empty folder, so the export dialog shows what a user's fresh folder would.
mkdir -p "$scratch/home"
(cd "$scratch/home" && exec env -u LANGUAGE -u LC_ALL -u LC_MESSAGES LANG="$locale" \
  XDG_CONFIG_HOME="$scratch/config" XDG_RUNTIME_DIR="$scratch" "$bin/trestle" "$demo") \
  >"$scratch/app.log" 2>&1 &
app=$!

# Waits until the process has used no CPU for `quiet` seconds (a job or load has ended).
wait_idle() {
  local quiet=${1:-3} limit=${2:-300} last now still=0 waited=0
  last=$(awk '{print $14+$15}' "/proc/$app/stat")
  while [ "$still" -lt "$quiet" ] && [ "$waited" -lt "$limit" ]; do
    sleep 1
    waited=$((waited + 1))
    now=$(awk '{print $14+$15}' "/proc/$app/stat")
    # A frame or two while idle costs a few ticks; a running job uses ~100 per second.
    [ -n "${DEBUG_IDLE:-}" ] && echo "idle-check: $((now - last)) ticks" >&2
    if [ $((now - last)) -le 5 ]; then still=$((still + 1)); else still=0; fi
    last=$now
  done
}
grab() {
  local file="$out/$prefix$1.png"
  sleep "${2:-1}"
  import -window root "$file"
  pngquant --quality 65-90 --speed 1 --force --output "$file" "$file" || true
  echo "$file: $(du -h "$file" | cut -f1)"
}
# Focus first: without a window manager nobody gives the focus back after a dialog or a job.
key() { xdotool windowfocus "$window" 2>/dev/null || true; xdotool key --clearmodifiers "$@"; sleep 0.7; }

for _ in $(seq 60); do
  window=$(xdotool search --onlyvisible --name Trestle 2>/dev/null | head -1 || true)
  [ -n "$window" ] && break
  sleep 1
done
[ -n "$window" ] || { cat "$scratch/app.log"; echo "no trestle window" >&2; exit 1; }
xdotool windowfocus "$window" 2>/dev/null || true
wait_idle 3 120

step=${STEPS:-"open colours menus partition predict correct export review"}
for s in $step; do
  case $s in
    open)
      grab 01-open ;;
    menus)
      key alt+f; grab 02-file-menu; key Escape
      key alt+j; grab 03-jobs-menu; key Escape ;;
    partition)
      key F5; sleep 2; grab 04-partition-running 0
      wait_idle 4 600
      key ctrl+8; grab 05-superpoints ;;
    preferences)
      key alt+e; grab 12-edit-menu; key p; grab 13-preferences 1.5; xdotool key Escape; sleep 0.7 ;;
    colours)
      key alt+v; key c; grab 11-colour-menu; key Escape; key Escape ;;
    predict)
      key F6; sleep 2
      wait_idle 4 600
      key ctrl+5; grab 06-prediction ;;
    correct)
      # Brush on, class 3 (superstructure in bridge4: keys 1..4 = classes 0..3), one stroke
      # along the deck, drawn as a drag with the left button.
      key b; key 3
      xdotool mousemove 560 470; sleep 0.3; xdotool mousedown 1
      for x in $(seq 560 12 760); do xdotool mousemove "$x" $((470 - (x - 560) / 5)); sleep 0.05; done
      grab 07-brush-stroke 0.5
      xdotool mouseup 1
      wait_idle 2 60
      key ctrl+4; grab 08-corrected ;;
    review)
      key n; wait_idle 3 60; grab 09-review 2 ;;
    export)
      # Escape goes to the dialog, which has the focus (key() would focus the main window).
      key ctrl+e; grab 10-export-dialog 1.5; xdotool key Escape; sleep 0.7 ;;
  esac
done

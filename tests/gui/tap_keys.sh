#!/usr/bin/env bash
# Real X input for the input queue's GUI test: starts tfstudio on its own Xvfb display with every
# frame forced to 250 ms, taps eight keys (each held 10 ms, 60 ms apart) and double-clicks with an
# 80 ms gap, then prints the key presses and double-clicks the app's ImGui saw.
# Usage: tap_keys.sh APP WORKDIR -- APP_ARGS...
set -euo pipefail
app="$1" work="$2"
shift 3
command -v xdotool > /dev/null || { echo "xdotool is missing (scripts/setup installs it)"; exit 1; }
mkdir -p "$work"
rm -f "$work/keys.log"
display=":$((RANDOM % 400 + 100))"
Xvfb "$display" -screen 0 1280x800x24 > "$work/xvfb.log" 2>&1 &
xvfb=$!
pid=""
trap 'kill $pid $xvfb 2> /dev/null || true' EXIT
export DISPLAY="$display"
for _ in $(seq 1 50); do xdotool getdisplaygeometry > /dev/null 2>&1 && break; sleep 0.2; done
TFS_TEST_SLOW_FRAMES_MS=250 TFS_TEST_KEY_LOG="$work/keys.log" XDG_CONFIG_HOME="$work/config" \
  "$app" "$@" --size 1280x800 > "$work/app.log" 2>&1 &
pid=$!
win=$(timeout 60 xdotool search --sync --name "TF Studio" | head -1)
xdotool windowmove "$win" 0 0
sleep 4  # the volume loads and the first frames are drawn
# Over the view's empty top right corner: no widget takes the keys or the clicks.
xdotool mousemove 1200 60
sleep 0.5
for k in F5 F6 F7 F8 F9 F10 F11 F5; do
  xdotool keydown "$k"
  sleep 0.01
  xdotool keyup "$k"
  sleep 0.06
done
xdotool click --repeat 2 --delay 80 1
sleep 3  # the queue drains at four frames a second
cat "$work/keys.log"

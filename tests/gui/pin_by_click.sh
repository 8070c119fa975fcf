#!/usr/bin/env bash
# Real X input for the ray inspector's GUI test: starts tfstudio on its own Xvfb display, Ctrl+clicks
# the view at X,Y with xdotool, and waits until the app's probe log has the GPU's pixel.
# Usage: pin_by_click.sh APP WORKDIR X Y -- APP_ARGS...
set -euo pipefail
app="$1" work="$2" x="$3" y="$4"
shift 5
command -v xdotool > /dev/null || { echo "xdotool is missing (scripts/setup installs it)"; exit 1; }
mkdir -p "$work"
display=":$((RANDOM % 400 + 500))"
Xvfb "$display" -screen 0 1280x800x24 > "$work/xvfb.log" 2>&1 &
xvfb=$!
pid=""
trap 'kill $pid $xvfb 2> /dev/null || true' EXIT
export DISPLAY="$display"
for _ in $(seq 1 50); do xdotool getdisplaygeometry > /dev/null 2>&1 && break; sleep 0.2; done
XDG_CONFIG_HOME="$work/config" "$app" "$@" --size 1280x800 --probe-log "$work/probe.log" \
  > "$work/app.log" 2>&1 &
pid=$!
win=$(timeout 60 xdotool search --sync --name "TF Studio" | head -1)
xdotool windowmove "$win" 0 0
sleep 4  # the volume loads and the first full frame is drawn
xdotool mousemove "$x" "$y"
sleep 0.3
xdotool keydown ctrl click 1 keyup ctrl
for _ in $(seq 1 120); do
  grep -q " gpu " "$work/probe.log" 2> /dev/null && break
  sleep 0.5
done
grep " gpu " "$work/probe.log" | tail -1

#!/usr/bin/env bash
# Real X input for the slice views' GUI tests: starts tfstudio on its own Xvfb display and, for
# each X,Y,WHAT argument in turn, moves the pointer to (X, Y) and then taps WHAT (an xdotool key
# name), clicks the left button (WHAT = click; menu: a click that opens a menu) or does nothing
# more (WHAT = hover). Then prints the slice cursors and grey windows the app logged, once there
# are as many as keys and clicks (menus not counted).
# Usage: slice_input.sh APP WORKDIR X,Y,WHAT... -- APP_ARGS...
set -euo pipefail
app="$1" work="$2"
shift 2
steps=()
while [ "$#" -gt 0 ] && [ "$1" != "--" ]; do
  steps+=("$1")
  shift
done
shift
# shellcheck source=tests/gui/x_session.sh disable=SC2034
source "$(dirname "${BASH_SOURCE[0]}")/x_session.sh"
rm -rf "$work"
mkdir -p "$work"
app_start "$work" "$app" "$@" --frame-log "$work/frames.log"
# The volume on show first: until it lands there are no slices, and the View menu lacks their rows.
for _ in $(seq 1 600); do
  [ -s "$work/frames.log" ] && ! tail -1 "$work/frames.log" | grep -q loading && break
  sleep 0.1
done
n=0
for s in "${steps[@]}"; do
  IFS=, read -r x y what <<< "$s"
  xdotool mousemove "$x" "$y"
  wait_frames "$work/frames.log" 3  # what lies under the pointer (a pane, a menu item) is found
  case "$what" in
    hover) ;;
    menu) xdotool click 1 ;;
    click) xdotool click 1; n=$((n + 1)) ;;
    *) xdotool key "$what"; n=$((n + 1)) ;;
  esac
  wait_frames "$work/frames.log" 3
done
for _ in $(seq 1 100); do
  [ "$(grep -c '^slice ' "$work/keys.log" || true)" -ge "$n" ] && break
  sleep 0.1
done
grep '^slice ' "$work/keys.log" || true

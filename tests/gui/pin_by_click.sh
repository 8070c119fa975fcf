#!/usr/bin/env bash
# Real X input for the ray inspector's GUI test: starts tfstudio on its own Xvfb display, Ctrl+clicks
# the view at X,Y with xdotool, and waits until the app's probe log has the GPU's pixel.
# Usage: pin_by_click.sh APP WORKDIR X Y -- APP_ARGS...
set -euo pipefail
app="$1" work="$2" x="$3" y="$4"
shift 5
# shellcheck source=tests/gui/x_session.sh disable=SC2034
source "$(dirname "${BASH_SOURCE[0]}")/x_session.sh"
mkdir -p "$work"
rm -f "$work/keys.log"
app_start "$work" "$app" "$@" --probe-log "$work/probe.log" --frame-log "$work/frames.log"
xdotool mousemove "$x" "$y"
wait_frames "$work/frames.log" 2
xdotool keydown ctrl click 1 keyup ctrl
wait_for "$work/probe.log" ' gpu ' 60 || true
grep " gpu " "$work/probe.log" | tail -1

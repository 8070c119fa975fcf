#!/usr/bin/env bash
# Real X input for the Animation tab's GUI test: starts tfstudio on its own Xvfb display with the
# tab open, clicks "Add keyframe" at (X, Y), orbits the view with a drag, clicks it again, closes
# the app with SIGTERM (a normal close, which saves the keyframes through --save-animation) and
# prints each saved keyframe's time and camera azimuth.
# Usage: animation_clicks.sh APP WORKDIR X Y -- APP_ARGS...
set -euo pipefail
app="$1" work="$2" x="$3" y="$4"
shift 5
# shellcheck source=tests/gui/x_session.sh disable=SC2034
source "$(dirname "${BASH_SOURCE[0]}")/x_session.sh"
rm -rf "$work"
mkdir -p "$work"
x_start "$work"
(cd "$work" && TFS_TEST_KEY_LOG="$work/keys.log" XDG_CONFIG_HOME="$work/config" exec "$app" "$@" \
  --panel animation --save-animation "$work/saved.animation.json" --size 1280x800 \
  --frame-log "$work/frames.log" > "$work/app.log" 2>&1) &
tfs_pid=$!
app_window "$work/keys.log"
frames="$work/frames.log"
add() {
  xdotool mousemove "$x" "$y"
  wait_frames "$frames" 2
  xdotool click 1
  wait_frames "$frames" 3
}
add
# An orbit: a drag across the view's middle.
xdotool mousemove 700 250
wait_frames "$frames" 1
xdotool mousedown 1
for i in 1 2 3 4 5 6; do
  xdotool mousemove $((700 + 30 * i)) 250
  wait_frames "$frames" 1
done
xdotool mouseup 1
wait_frames "$frames" 3
add
app_quit
python3 -c "
import json, sys
d = json.load(open(sys.argv[1]))
for k in d['keyframes']:
    print('keyframe', k['time'], k['scene']['camera']['azimuth'])" "$work/saved.animation.json"

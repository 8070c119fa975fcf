#!/usr/bin/env bash
# Real X input for the crop handles' GUI test: starts tfstudio on its own Xvfb display, drags
# with the left button from (X0, Y0) to (X1, Y1) in small steps, closes the app with SIGTERM (a
# normal close, which saves the session) and prints the saved crop planes and camera angles.
# DRAG_QUICK=1: press, move and let go within a few milliseconds (with TFS_TEST_SLOW_FRAMES_MS,
# within one slow frame). DRAG_DOUBLE=1: a double-click at (X0, Y0) instead of a drag.
# DRAG_BUTTON: the button that drags (1, the left, unless set). DRAG_SETTINGS: a settings.json
# the app starts from. It also prints the saved TF's 2D widgets, one line each, and the slice
# views' grey windows as the app logged them.
# Usage: drag.sh APP WORKDIR X0 Y0 X1 Y1 -- APP_ARGS...
set -euo pipefail
app="$1" work="$2" x0="$3" y0="$4" x1="$5" y1="$6"
shift 7
# shellcheck source=tests/gui/x_session.sh disable=SC2034
source "$(dirname "${BASH_SOURCE[0]}")/x_session.sh"
rm -rf "$work"
mkdir -p "$work/config/tfstudio"
if [ -n "${DRAG_SETTINGS:-}" ]; then
  cp "$DRAG_SETTINGS" "$work/config/tfstudio/settings.json"
fi
button="${DRAG_BUTTON:-1}"
x_start "$work"
(cd "$work" && TFS_TEST_KEY_LOG="$work/keys.log" XDG_CONFIG_HOME="$work/config" exec "$app" "$@" \
  --size 1280x800 --frame-log "$work/frames.log" > "$work/app.log" 2>&1) &
tfs_pid=$!
app_window "$work/keys.log"
quick="${DRAG_QUICK:-0}"
frames="$work/frames.log"
xdotool mousemove "$x0" "$y0"
wait_frames "$frames" 2  # the handle under the pointer is found in the next frame
if [ "${DRAG_DOUBLE:-0}" = 1 ]; then
  xdotool click --repeat 2 --delay 80 1
  wait_frames "$frames" 4
elif [ "$quick" = 1 ]; then
  xdotool mousedown "$button" mousemove $(((x0 + x1) / 2)) $(((y0 + y1) / 2)) mousemove "$x1" "$y1" \
    mouseup "$button"
  wait_frames "$frames" 5  # the queue hands the press, the drag and the release over three frames
else
  xdotool mousedown "$button"
  wait_frames "$frames" 2
  for i in 1 2 3 4 5 6 7 8; do
    xdotool mousemove $((x0 + (x1 - x0) * i / 8)) $((y0 + (y1 - y0) * i / 8))
    wait_frames "$frames" 1
  done
  wait_frames "$frames" 2
  xdotool mouseup "$button"
  wait_frames "$frames" 3
fi
app_quit
python3 -c "
import json, sys
d = json.load(open(sys.argv[1]))
print('crop', *d['settings'].get('crop', []))
print('camera', d['camera']['azimuth'], d['camera']['elevation'])
for w in d.get('tf', {}).get('widgets', []):
    print('widget', w['type'], *(w.get(k, 0) for k in ('c', 'w', 'g0', 'g1')))" "$work/config/tfstudio/settings.json"
grep "^slice window" "$work/keys.log" || true

#!/usr/bin/env bash
# Real X input for the test that a dialog leaves the view as it is: starts tfstudio on its own
# Xvfb display, optionally opens the volume dialog (Ctrl+O), presses 5 (the superior view) and
# Escape, closes the app with SIGTERM (a normal close, which saves the session) and prints the
# camera's elevation from the saved settings. F12 takes a screenshot (WORKDIR/tfstudio-*.png)
# once the dialog is up, or at the same moment without it.
# Usage: keys_under_dialog.sh APP WORKDIR with-dialog|without-dialog -- APP_ARGS...
set -euo pipefail
app="$1" work="$2" mode="$3"
shift 4
command -v xdotool > /dev/null || { echo "xdotool is missing (scripts/setup installs it)"; exit 1; }
rm -rf "$work"
mkdir -p "$work"
display=":$((RANDOM % 400 + 100))"
Xvfb "$display" -screen 0 1280x800x24 > "$work/xvfb.log" 2>&1 &
xvfb=$!
pid=""
trap 'kill $pid $xvfb 2> /dev/null || true' EXIT
export DISPLAY="$display"
for _ in $(seq 1 50); do xdotool getdisplaygeometry > /dev/null 2>&1 && break; sleep 0.2; done
(cd "$work" && XDG_CONFIG_HOME="$work/config" exec "$app" "$@" --size 1280x800 > "$work/app.log" 2>&1) &
pid=$!
win=$(timeout 60 xdotool search --sync --name "TF Studio" | head -1)
xdotool windowmove "$win" 0 0
sleep 4
xdotool mousemove 1200 60
sleep 0.3
# Generous waits: on a loaded machine llvmpipe's frames are slow, and the dialog must be up before
# the keys that test it.
if [ "$mode" = with-dialog ]; then
  xdotool key ctrl+o
  sleep 4
fi
xdotool key F12
sleep 3
xdotool key 5
sleep 3
xdotool key Escape
sleep 0.5
kill -TERM "$pid"
for _ in $(seq 1 40); do kill -0 "$pid" 2> /dev/null || break; sleep 0.25; done
python3 -c "import json,sys; print('elevation', json.load(open(sys.argv[1]))['camera']['elevation'])" \
  "$work/config/tfstudio/settings.json"

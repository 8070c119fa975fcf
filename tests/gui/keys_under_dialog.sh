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
# shellcheck source=tests/gui/x_session.sh disable=SC2034
source "$(dirname "${BASH_SOURCE[0]}")/x_session.sh"
rm -rf "$work"
mkdir -p "$work"
log="$work/keys.log"
x_start "$work"
(cd "$work" && TFS_TEST_KEY_LOG="$log" XDG_CONFIG_HOME="$work/config" exec "$app" "$@" \
  --size 1280x800 --frame-log "$work/frames.log" > "$work/app.log" 2>&1) &
tfs_pid=$!
app_window "$log"
# Each key waits until the app has seen the one before (GLFW's key codes: F12 301, 5 53,
# Escape 256).
if [ "$mode" = with-dialog ]; then
  xdotool key ctrl+o
  wait_for "$log" '^popup open' 60
fi
xdotool key F12
for _ in $(seq 1 $((600 * tfs_factor))); do compgen -G "$work/tfstudio-*.png" > /dev/null && break; sleep 0.1; done
xdotool key 5
wait_for "$log" '^key 53 ' 60
xdotool key Escape
wait_for "$log" '^key 256 ' 60
wait_frames "$work/frames.log" 2  # the frame after Escape
app_quit
python3 -c "import json,sys; print('elevation', json.load(open(sys.argv[1]))['camera']['elevation'])" \
  "$work/config/tfstudio/settings.json"

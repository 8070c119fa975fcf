#!/usr/bin/env bash
# Real X input for the input queue's GUI test: starts tfstudio on its own Xvfb display with every
# frame forced to 250 ms, taps eight keys (each held 10 ms, 60 ms apart) and double-clicks with an
# 80 ms gap, then prints the key presses and double-clicks the app's ImGui saw.
# Usage: tap_keys.sh APP WORKDIR -- APP_ARGS...
set -euo pipefail
app="$1" work="$2"
shift 3
# shellcheck source=tests/gui/x_session.sh disable=SC2034
source "$(dirname "${BASH_SOURCE[0]}")/x_session.sh"
mkdir -p "$work"
rm -f "$work/keys.log"
x_start "$work"
TFS_TEST_SLOW_FRAMES_MS=250 TFS_TEST_KEY_LOG="$work/keys.log" XDG_CONFIG_HOME="$work/config" \
  "$app" "$@" --size 1280x800 > "$work/app.log" 2>&1 &
tfs_pid=$!
app_window "$work/keys.log"
for k in F5 F6 F7 F8 F9 F10 F11 F5; do
  xdotool keydown "$k"
  sleep 0.01
  xdotool keyup "$k"
  sleep 0.06
done
xdotool click --repeat 2 --delay 80 1
# The queue drains at four frames a second, or fewer on a loaded machine.
wait_for "$work/keys.log" '^double-click' 60 || true
cat "$work/keys.log"

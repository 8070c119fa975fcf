#!/usr/bin/env bash
# Real X input for the slice views' key test: starts tfstudio on its own Xvfb display and, for
# each X,Y,KEY argument in turn, moves the pointer to (X, Y) and taps KEY (an xdotool key name),
# then prints the slice cursors the app logged.
# Usage: keys_at.sh APP WORKDIR X,Y,KEY... -- APP_ARGS...
set -euo pipefail
app="$1" work="$2"
shift 2
taps=()
while [ "$#" -gt 0 ] && [ "$1" != "--" ]; do
  taps+=("$1")
  shift
done
shift
# shellcheck source=tests/gui/x_session.sh disable=SC2034
source "$(dirname "${BASH_SOURCE[0]}")/x_session.sh"
rm -rf "$work"
mkdir -p "$work"
x_start "$work"
TFS_TEST_KEY_LOG="$work/keys.log" XDG_CONFIG_HOME="$work/config" "$app" "$@" --size 1280x800 \
  > "$work/app.log" 2>&1 &
tfs_pid=$!
app_window "$work/keys.log"
n=0
for t in "${taps[@]}"; do
  IFS=, read -r x y key <<< "$t"
  xdotool mousemove "$x" "$y"
  sleep 0.3  # the pane under the pointer is found in the next frame
  xdotool key "$key"
  n=$((n + 1))
  sleep 0.2
done
# Each tap logs the cursor it left; wait for the last one.
for _ in $(seq 1 100); do
  [ "$(grep -c '^slice cursor' "$work/keys.log" || true)" -ge "$n" ] && break
  sleep 0.1
done
grep '^slice cursor' "$work/keys.log" || true

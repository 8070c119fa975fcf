#!/usr/bin/env bash
# Real X input for the movie export's Cancel: starts tfstudio on its own Xvfb display (its
# arguments start an export into OUT_DIR), clicks (X, Y), the panel's Cancel, once the export has
# written its first frames, waits for the outcome, and prints it and how many files OUT_DIR holds.
# Usage: cancel_export.sh APP WORKDIR OUT_DIR X Y -- APP_ARGS...
set -euo pipefail
app="$1" work="$2" out="$3" x="$4" y="$5"
shift 6
# shellcheck source=tests/gui/x_session.sh disable=SC2034
source "$(dirname "${BASH_SOURCE[0]}")/x_session.sh"
rm -rf "$work"
mkdir -p "$work"
app_start "$work" "$app" "$@" --frame-log "$work/frames.log"
for _ in $(seq 1 $((600 * tfs_factor))); do
  [ "$(find "$out" -type f 2> /dev/null | wc -l)" -ge 3 ] && break
  sleep 0.1
done
echo "frames before the click: $(find "$out" -type f 2> /dev/null | wc -l)"
xdotool mousemove "$x" "$y"
wait_frames "$work/frames.log" 2
xdotool click 1
wait_for "$work/app.log" '^export ' 60 || true
grep '^export ' "$work/app.log" || true
echo "files left: $(find "$out" -type f 2> /dev/null | wc -l)"

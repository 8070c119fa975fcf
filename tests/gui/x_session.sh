#!/usr/bin/env bash
# Sourced by the GUI tests' input scripts: an Xvfb display of their own, tfstudio's window on it,
# and waits on the app's test log (TFS_TEST_KEY_LOG) instead of fixed sleeps, so that a loaded
# machine's slow frames only make a test slower.
command -v xdotool > /dev/null || { echo "xdotool is missing (scripts/setup installs it)"; exit 1; }
tfs_pid=""
tfs_xvfb=""
# Every wait below gives up after its seconds times this factor (a loaded machine is slower).
tfs_factor="${TFS_TEST_TIMEOUT_FACTOR:-1}"
trap 'kill $tfs_pid $tfs_xvfb 2> /dev/null || true' EXIT

# x_start WORK: Xvfb picks a free display (-displayfd, xvfb.sh), exported as DISPLAY.
# shellcheck source=tests/gui/xvfb.sh
source "$(dirname "${BASH_SOURCE[0]}")/xvfb.sh"
x_start() { xvfb_start "$1"; }

# wait_for FILE REGEX SECONDS: until a line of FILE matches; fails after SECONDS.
wait_for() {
  local tries=$(($3 * 10 * tfs_factor))
  for _ in $(seq 1 "$tries"); do
    grep -Eq "$2" "$1" 2> /dev/null && return 0
    sleep 0.1
  done
  echo "waited $3 s for '$2' in $1"
  return 1
}

# app_window KEYLOG: the window at the screen's top left, its first frames drawn, the pointer
# over the view's empty top right corner (no widget there takes keys or clicks).
app_window() {
  local win
  win=$(timeout $((60 * tfs_factor)) xdotool search --sync --name "TF Studio" | head -1)
  xdotool windowmove "$win" 0 0
  wait_for "$1" '^ready' 60
  xdotool mousemove 1200 60
  sleep 0.3
}

# app_start WORK APP ARGS...: an Xvfb display, then tfstudio at 1280x800 with its test log and a
# config folder of its own in WORK (its output to WORK/app.log) and its window ready; tfs_pid is
# its process.
app_start() {
  local work="$1" app="$2"
  shift 2
  x_start "$work"
  TFS_TEST_KEY_LOG="$work/keys.log" XDG_CONFIG_HOME="$work/config" "$app" "$@" --size 1280x800 \
    > "$work/app.log" 2>&1 &
  tfs_pid=$!
  app_window "$work/keys.log"
}

# wait_frames FRAME_LOG N: until the app's --frame-log has N more lines (frames) than now, so
# that what the pointer did has been seen however slow the frames are (an idle app still draws
# four a second); gives up after 60 s.
wait_frames() {
  local start
  start=$(wc -l < "$1" 2> /dev/null || echo 0)
  for _ in $(seq 1 $((600 * tfs_factor))); do
    [ "$(wc -l < "$1" 2> /dev/null || echo 0)" -ge $((start + $2)) ] && return 0
    sleep 0.1
  done
  echo "waited $((60 * tfs_factor)) s for $2 frames in $1"
}

# app_quit: SIGTERM (a normal close, which saves the session), then wait for the app to exit.
app_quit() {
  kill -TERM "$tfs_pid"
  for _ in $(seq 1 $((100 * tfs_factor))); do kill -0 "$tfs_pid" 2> /dev/null || return 0; sleep 0.25; done
}

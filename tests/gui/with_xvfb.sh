#!/usr/bin/env bash
# Runs a command on an Xvfb display of its own, the number chosen by Xvfb itself (-displayfd):
# GUI tests started at once never race for a display as `xvfb-run -a` does (it picks a number
# from the lock files, and a server started between its look and its start takes it). Exits with
# the command's status. Usage: with_xvfb.sh COMMAND [ARGS...]   (TFS_XVFB_SCREEN: 1280x800x24)
set -uo pipefail
work="$(mktemp -d)"
xvfb=""
trap 'kill $xvfb 2> /dev/null; rm -rf "$work"' EXIT
Xvfb -displayfd 3 -nolisten tcp -screen 0 "${TFS_XVFB_SCREEN:-1280x800x24}" 3> "$work/display" \
  > "$work/xvfb.log" 2>&1 &
xvfb=$!
# Until Xvfb writes its display number (or ends), scaled like every wait of the tests.
for _ in $(seq 1 $((100 * ${TFS_TEST_TIMEOUT_FACTOR:-1}))); do
  [ -s "$work/display" ] && break
  kill -0 "$xvfb" 2> /dev/null || break
  sleep 0.1
done
[ -s "$work/display" ] || { echo "Xvfb did not start:"; cat "$work/xvfb.log"; exit 1; }
DISPLAY=":$(head -1 "$work/display")"
export DISPLAY
"$@"

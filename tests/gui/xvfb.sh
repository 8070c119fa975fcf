#!/usr/bin/env bash
# Sourced by with_xvfb.sh and x_session.sh: xvfb_start WORK starts an Xvfb whose display number
# Xvfb picks itself (-displayfd), so that tests started at once never race for one as
# `xvfb-run -a` does; exports DISPLAY and leaves the server's pid in tfs_xvfb.
# TFS_XVFB_SCREEN: 1280x800x24 unless set.
xvfb_start() {
  rm -f "$1/display"
  Xvfb -displayfd 3 -nolisten tcp -screen 0 "${TFS_XVFB_SCREEN:-1280x800x24}" 3> "$1/display" \
    > "$1/xvfb.log" 2>&1 &
  tfs_xvfb=$!
  # Until Xvfb writes its number (or ends), scaled like every wait of the tests.
  for _ in $(seq 1 $((100 * ${TFS_TEST_TIMEOUT_FACTOR:-1}))); do
    [ -s "$1/display" ] && break
    kill -0 "$tfs_xvfb" 2> /dev/null || break
    sleep 0.1
  done
  [ -s "$1/display" ] || { echo "Xvfb did not start:"; cat "$1/xvfb.log"; exit 1; }
  DISPLAY=":$(head -1 "$1/display")"
  export DISPLAY
}

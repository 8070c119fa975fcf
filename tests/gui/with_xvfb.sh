#!/usr/bin/env bash
# Runs a command on an Xvfb display of its own (xvfb.sh: the number Xvfb's own, so GUI tests
# started at once never race for one). Exits with the command's status.
# Usage: with_xvfb.sh COMMAND [ARGS...]   (TFS_XVFB_SCREEN: 1280x800x24)
set -uo pipefail
work="$(mktemp -d)"
tfs_xvfb=""
trap 'kill $tfs_xvfb 2> /dev/null; rm -rf "$work"' EXIT
# shellcheck source=tests/gui/xvfb.sh
source "$(dirname "${BASH_SOURCE[0]}")/xvfb.sh"
xvfb_start "$work"
"$@"

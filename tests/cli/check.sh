#!/usr/bin/env bash
# Sourced by the CLI test scripts: their verdicts, counted in the caller's `pass` and `fails`,
# with each command's output kept in "$out/NAME.stdout" and "$out/NAME.stderr".
# shellcheck disable=SC2154  # out, probe, pass and fails belong to the script that sources this

ok() { echo "ok   $1"; pass=$((pass + 1)); }
fail() { echo "FAIL $1"; fails=$((fails + 1)); }

check() {  # check NAME EXPECTED_RC PATTERN_IN_STDERR -- command...
  local name="$1" want="$2" pattern="$3"
  shift 4
  "$@" > "$out/$name.stdout" 2> "$out/$name.stderr"
  local rc=$?
  if [ "$rc" != "$want" ]; then
    fail "$name: exit $rc, expected $want"; cat "$out/$name.stderr"; return
  fi
  if [ -n "$pattern" ] && ! grep -q -- "$pattern" "$out/$name.stderr"; then
    fail "$name: stderr lacks '$pattern'"; cat "$out/$name.stderr"; return
  fi
  ok "$name"
}

same_image() {  # same_image NAME A B: every channel of every pixel within 1e-6 ("$probe" reads them)
  local d
  d=$("$probe" --max-diff "$2" "$3") || d=unreadable
  if python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) < 1e-6 else 1)" "$d" 2> /dev/null; then
    echo "ok   $1: max difference $d"; pass=$((pass + 1))
  else
    echo "FAIL $1: max difference $d"; fails=$((fails + 1))
  fi
}

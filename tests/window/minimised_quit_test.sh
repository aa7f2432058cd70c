#!/usr/bin/env bash
# Quit while minimised (run under xvfb-run by CTest): SIGTERM must end the window even though it is
# blocked waiting for events with nothing to draw, exit 0 and say so in the exit line.
# usage: minimised_quit_test.sh QUATSKULL WORKDIR
set -uo pipefail
exe=$1 dir=$2
rm -rf "$dir" && mkdir -p "$dir"
log="$dir/window.log"
fail() {
  echo "FAIL: $*"
  [ -n "${pid:-}" ] && kill -KILL "$pid" 2>/dev/null
  echo "--- window log:"
  cat "$log"
  exit 1
}
# Minimised (the script hook) for far longer than the test runs.
"$exe" --size 160x120 --no-vsync --script-window "2:iconify=600000" 2>"$log" &
pid=$!
for ((i = 0; i < 1200; i++)); do  # up to 60 s: a loaded CI box starts lavapipe slowly
  grep -q '^window: minimised; waiting for events$' "$log" && break
  kill -0 "$pid" 2>/dev/null || fail "quatskull exited before it was minimised"
  sleep 0.05
done
grep -q '^window: minimised; waiting for events$' "$log" || fail "never minimised"
sleep 0.3  # well inside a blocking event wait
kill -TERM "$pid"
for ((i = 0; i < 400; i++)); do  # 20 s
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.05
done
kill -0 "$pid" 2>/dev/null && fail "still running 20 s after SIGTERM while minimised"
wait "$pid"
rc=$?
pid=
[ $rc -eq 0 ] || fail "exited $rc after SIGTERM"
grep -q '^window: exit after ' "$log" || fail "no exit line"
echo "PASS"

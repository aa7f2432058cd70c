#!/usr/bin/env bash
# Hot-reload test (run under xvfb-run by CTest): starts the window on a temporary keyframes file and
# rewrites it (valid, invalid, valid) while it runs; checks from the log that each valid version was
# applied, the invalid one was rejected with file:line:col, and the animation kept running meanwhile.
# usage: hot_reload_test.sh QUATSKULL WORKDIR
set -uo pipefail
exe=$1 dir=$2
rm -rf "$dir" && mkdir -p "$dir"
keys="$dir/keys.json" log="$dir/window.log"
fail() {
  echo "FAIL: $*"
  [ -n "${pid:-}" ] && kill "$pid" 2>/dev/null
  echo "--- window log:"
  cat "$log"
  exit 1
}
key() { echo "    {\"time\": $1, \"translation\": [$2, 0, 0], \"scale\": 0.25, \"rotation\": {\"axis\": [0, 1, 0], \"degrees\": $3}}"; }
# Writes the file the way editors and io::save_keyframes do: a temporary file, then rename.
put() { printf '%s\n' "$1" >"$keys.tmp" && mv "$keys.tmp" "$keys"; }
clip() {  # N keys, one second apart
  local body="" i
  for ((i = 0; i < $1; i++)); do body+="$(key $i $((i * 2 - 4)) $((i * 30)))"$'\n'; [ $i -lt $(($1 - 1)) ] && body="${body%$'\n'},"$'\n'; done
  printf '{\n  "version": 1,\n  "loop": true,\n  "keyframes": [\n%s  ]\n}' "$body"
}
# Waits up to $2 seconds for the log to contain $1 (fixed string); sets $waited to the seconds it took.
# Not meant for $(...): fail() must end this script, not a subshell.
wait_for() {
  local start=$(date +%s.%N) now
  while ! grep -qF -- "$1" "$log"; do
    kill -0 "$pid" 2>/dev/null || fail "quatskull exited while waiting for: $1"
    now=$(date +%s.%N)
    awk -v s="$start" -v n="$now" -v l="$2" 'BEGIN { exit !(n - s > l) }' && fail "timed out waiting for: $1"
    sleep 0.02
  done
  waited=$(awk -v s="$start" -v n="$(date +%s.%N)" 'BEGIN { printf "%.2f", n - s }')
}

put "$(clip 2)"
"$exe" --size 320x240 --no-vsync --keyframes "$keys" 2>"$log" &
pid=$!
wait_for "window: swapchain" 60
sleep 0.5  # a few frames

put "$(clip 3)"
wait_for "keyframes: reloaded $keys (3 keys)" 30
t1=$waited
# Line 6, column 14 of this file is the string where a number must be.
put '{
  "version": 1,
  "loop": true,
  "keyframes": [
    {"time": 0, "translation": [0, 0, 0], "scale": 1, "rotation": {"axis": [0, 1, 0], "degrees": 0}},
    {"time": "later", "translation": [1, 0, 0], "scale": 1, "rotation": {"axis": [0, 1, 0], "degrees": 0}}
  ]
}'
wait_for "(keeping the last good animation)" 30
t2=$waited
sleep 0.5  # the old animation must keep playing meanwhile
put "$(clip 4)"
wait_for "keyframes: reloaded $keys (4 keys)" 30
t3=$waited
sleep 0.2
kill -TERM "$pid"
wait "$pid"
rc=$?
pid=
[ $rc -eq 0 ] || fail "quatskull exited $rc after SIGTERM"

grep -qE "^keyframes: $keys:6:14: .*\(keeping the last good animation\)$" "$log" ||
  fail "the rejection line lacks FILE:6:14: (compiler style)"
# After each reload attempt the window logs "window: frame F, animation time T s, playing N keys".
mapfile -t lines < <(grep '^window: frame ' "$log")
[ ${#lines[@]} -eq 3 ] || fail "expected 3 reload attempts, saw ${#lines[@]}"
frame() { sed -n 's/^window: frame \([0-9]*\),.*/\1/p' <<<"$1"; }
keys_of() { sed -n 's/.*playing \([0-9]*\) keys$/\1/p' <<<"$1"; }
[ "$(keys_of "${lines[0]}")" = 3 ] || fail "first valid version not applied: ${lines[0]}"
[ "$(keys_of "${lines[1]}")" = 3 ] || fail "the invalid version replaced the animation: ${lines[1]}"
[ "$(keys_of "${lines[2]}")" = 4 ] || fail "second valid version not applied: ${lines[2]}"
[ "$(frame "${lines[2]}")" -gt "$(frame "${lines[1]}")" ] || fail "no frames were presented after the rejection"
t_reject=$(sed -n 's/.*animation time \([0-9.]*\) s.*/\1/p' <<<"${lines[1]}")
t_after=$(sed -n 's/.*animation time \([0-9.]*\) s.*/\1/p' <<<"${lines[2]}")
[ "$t_reject" != "$t_after" ] || fail "the animation did not advance after the rejection"
grep -q '^window: exit after .* 2 reloads, 1 rejected' "$log" || fail "exit report does not say 2 reloads, 1 rejected"
echo "PASS (reload seen after ${t1}s, rejection after ${t2}s, reload after ${t3}s)"

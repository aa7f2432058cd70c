#!/usr/bin/env bash
# Window test (run under xvfb-run by CTest): opens the window, resizes it several times, minimises and
# restores it, toggles 4x MSAA on and off and presses F12 through the --script-window test hook, all
# with --validate; then checks exit 0, 0 validation messages, that the minimised window waited for
# events instead of spinning, and that the --screenshot and the F12 screenshot equal the headless
# render of the same time and size within the golden tolerance.
# usage: window_test.sh QUATSKULL COMPARE WORKDIR
set -uo pipefail
exe=$1 compare=$2 dir=$3
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir" || exit 1  # F12 writes into the working directory
fail() { echo "FAIL: $*"; echo "--- window log:"; cat "$dir/window.log"; exit 1; }

script="5:800x600,10:500x400,15:iconify=400,20:1000x700,25:key=F2,30:320x200,35:key=F2,40:640x480,50:key=F12"
"$exe" --size 640x480 --time 2.5 --paused --frames 60 --validate --script-window "$script" \
  --screenshot "$dir/window.png" 2>"$dir/window.log"
rc=$?
[ $rc -eq 0 ] || fail "quatskull exited $rc"
grep -q '^validation: 0 messages$' "$dir/window.log" || fail "validation messages (or no validation line)"
[ "$(grep -c '^window: swapchain recreated' "$dir/window.log")" -ge 5 ] || fail "expected >= 5 swapchain recreations"
grep -q '^window: swapchain recreated 640x480$' "$dir/window.log" || fail "never back at 640x480"
grep -q '^window: minimised; waiting for events$' "$dir/window.log" || fail "the minimised path was not taken"
waits=$(sed -n 's/^window: restored after \([0-9]*\) event waits$/\1/p' "$dir/window.log")
[ -n "$waits" ] || fail "no 'restored' line"
# 400 ms minimised: a handful of blocking waits, not a busy loop (which would be thousands).
[ "$waits" -le 20 ] || fail "spun while minimised: $waits event waits in 400 ms"
grep -q '^window: MSAA 4x$' "$dir/window.log" || fail "F2 did not switch to 4x MSAA"
grep -q '^window: exit after 60 frames' "$dir/window.log" || fail "did not present exactly 60 frames"

"$exe" render --time 2.5 --size 640x480 --out "$dir/headless.png" 2>"$dir/render.log" || fail "headless render failed"
"$compare" "$dir/headless.png" "$dir/window.png" || fail "window screenshot differs from the headless render"
f12=$(ls quatskull-*.png 2>/dev/null | head -n 1)
[ -n "$f12" ] || fail "F12 wrote no quatskull-*.png"
grep -q "^window: screenshot $f12 (640x480)$" "$dir/window.log" || fail "no log line for the F12 screenshot"
"$compare" "$dir/headless.png" "$f12" || fail "F12 screenshot differs from the headless render"
echo "PASS (minimised: $waits event waits)"

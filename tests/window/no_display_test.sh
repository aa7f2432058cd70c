#!/usr/bin/env bash
# Without a display the window exits 4 with a clear message: no DISPLAY/WAYLAND_DISPLAY at all, and a
# DISPLAY that cannot be opened (glfwInit fails); and the headless path needs no display at all.
# usage: no_display_test.sh QUATSKULL
set -uo pipefail
exe=$1
out=$(env -u DISPLAY -u WAYLAND_DISPLAY "$exe" --frames 1 2>&1)
rc=$?
[ $rc -eq 4 ] || { echo "FAIL: unset DISPLAY: exit $rc (want 4): $out"; exit 1; }
grep -q "no display" <<<"$out" || { echo "FAIL: message does not say 'no display': $out"; exit 1; }
out=$(env -u WAYLAND_DISPLAY DISPLAY=:4321 "$exe" --frames 1 2>&1)
rc=$?
[ $rc -eq 4 ] || { echo "FAIL: unreachable DISPLAY: exit $rc (want 4): $out"; exit 1; }
grep -q "cannot open the display" <<<"$out" || { echo "FAIL: message: $out"; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
env -u DISPLAY -u WAYLAND_DISPLAY "$exe" render --time 1 --size 64x48 --out "$tmp/h.png" 2>"$tmp/log" ||
  { echo "FAIL: render without a display: $(cat "$tmp/log")"; exit 1; }
[ -s "$tmp/h.png" ] || { echo "FAIL: render wrote no PNG"; exit 1; }
echo "PASS"

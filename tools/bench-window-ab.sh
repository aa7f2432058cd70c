#!/usr/bin/env bash
# The window's frame time with the static-layer cache (A) against --no-static-cache (B), side by side:
# A and B runs interleaved (A B, then B A, ...) in one X server, each a fresh `quatskull` window with a
# still camera that quits after --frames presented frames and writes its --report JSON. Prints, per
# pair, the still-camera median ms/frame of A and B, their ratio A/B and the 1-minute load average
# before each run, then the medians and ranges over the pairs (the ratio of a pair is what counts on a
# busy machine). Runs itself under a private Xvfb (xvfb-run -a) when DISPLAY is unset.
#   tools/bench-window-ab.sh [--pairs N] [--frames N] [--size WxH] [--out DIR] [-- WINDOW OPTIONS...]
# e.g. tools/bench-window-ab.sh --pairs 5 -- --no-vsync   (extra options go to both A and B)
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ -z "${DISPLAY:-}" ]]; then
  exec xvfb-run -a -s "-screen 0 1280x1024x24" "$0" "$@"
fi
exe=${QUATSKULL:-build/bin/quatskull}
pairs=3 frames=100 size=800x600 out=
while [[ $# -gt 0 ]]; do
  case $1 in
    --pairs) pairs=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    --size) size=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --) shift; break ;;
    *) echo "bench-window-ab: unknown option $1 (see the comment at the top of $0)" >&2; exit 2 ;;
  esac
done
if [[ -z $out ]]; then
  out=$(mktemp -d /tmp/quatskull-window-ab-XXXXXX)
else
  mkdir -p "$out"
fi
export VK_DRIVER_FILES=${VK_DRIVER_FILES:-/usr/share/vulkan/icd.d/lvp_icd.x86_64.json}
echo "window A/B: $size, $frames frames a run, $pairs pairs, extra options: ${*:-none}; reports in $out"
run() {  # run NAME [OPTIONS...]: one window; its load average goes next to its report
  local name=$1
  shift
  cut -d' ' -f1 /proc/loadavg > "$out/$name.load"
  "$exe" --size "$size" --quit-after "$frames" --report "$out/$name.json" "$@" 2> "$out/$name.log"
}
for ((i = 0; i < pairs; i++)); do
  if ((i % 2 == 0)); then
    run "A$i" "$@" && run "B$i" --no-static-cache "$@"
  else
    run "B$i" --no-static-cache "$@" && run "A$i" "$@"
  fi
done
python3 - "$out" "$pairs" <<'PY'
import json, statistics, sys
out, pairs = sys.argv[1], int(sys.argv[2])
def load(name):
    with open(f"{out}/{name}.json") as f:
        r = json.load(f)
    with open(f"{out}/{name}.load") as f:
        return r, float(f.read())
def spread(v):
    return f"{statistics.median(v):.2f} ({min(v):.2f}-{max(v):.2f})"
a_ms, b_ms, ratios = [], [], []
print("pair  A cached ms  B uncached ms  A/B   load A  load B  A frames: cached/redrawn/direct")
for i in range(pairs):
    (a, la), (b, lb) = load(f"A{i}"), load(f"B{i}")
    assert a["static_cache"] and not b["static_cache"], "A must use the cache, B must not"
    ta, tb = a["frame_time_still_camera"], b["frame_time_still_camera"]
    assert a["frame_time_moving_camera"]["frames"] == 0 == b["frame_time_moving_camera"]["frames"]
    a_ms.append(ta["median_ms"]); b_ms.append(tb["median_ms"]); ratios.append(ta["median_ms"] / tb["median_ms"])
    s = a["scene_frames"]
    print(f"{i:>4}  {ta['median_ms']:>11.2f}  {tb['median_ms']:>13.2f}  {ratios[-1]:.3f}  {la:>6.2f}  {lb:>6.2f}"
          f"  {s['cached']}/{s['static_redrawn']}/{s['direct']}")
print(f"median (min-max) over {pairs} pairs: A {spread(a_ms)} ms, B {spread(b_ms)} ms, "
      f"A/B {statistics.median(ratios):.3f} ({min(ratios):.3f}-{max(ratios):.3f})")
PY

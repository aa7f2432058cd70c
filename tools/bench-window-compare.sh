#!/usr/bin/env bash
# The window's frame time in compare mode (the interpolation lab, six methods by default) against the
# single view, side by side in one build and one X server: N rounds, the two interleaved (single
# first, then compare first, ...), each a fresh `quatskull` window with a still camera and the
# animation playing that quits after --frames presented frames and writes its --report JSON. Prints,
# per round, the still-camera median ms/frame of each, the ratio compare / single, the process CPU
# time per frame (getrusage, every thread, lavapipe's included, start-up left out) and the 1-minute
# load average before each run, then the medians and ranges over the rounds (the ratio of a round is
# what counts on a busy machine). Runs itself under a private Xvfb (xvfb-run -a) when DISPLAY is unset.
# --rt runs everything (the script, so Xvfb and the windows too) at real-time priority (chrt -f 10,
# root only): on a VM shared with other builds the figures then move far less; lavapipe's threads
# block on futexes, not spin, so the rest of the machine still runs.
#   tools/bench-window-compare.sh [--rounds N] [--frames N] [--size WxH] [--methods LIST] [--out DIR]
#                                 [--rt] [-- WINDOW OPTIONS...]
# e.g. tools/bench-window-compare.sh --rounds 5 -- --no-overlay   (extra options go to both runs)
set -euo pipefail
cd "$(dirname "$0")/.."
for a in "$@"; do
  [[ $a == -- ]] && break
  if [[ $a == --rt && -z "${QS_BENCH_RT:-}" ]]; then
    QS_BENCH_RT=1 exec chrt -f 10 "$0" "$@"
  fi
done
if [[ -z "${DISPLAY:-}" ]]; then
  exec xvfb-run -a -s "-screen 0 1280x1024x24" "$0" "$@"
fi
exe=${QUATSKULL:-build/bin/quatskull}
rounds=5 frames=100 size=800x600 methods=slerp,nlerp,lerp,euler,matrix,squad out=
while [[ $# -gt 0 ]]; do
  case $1 in
    --rounds) rounds=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    --size) size=$2; shift 2 ;;
    --methods) methods=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --rt) shift ;;  # handled above
    --) shift; break ;;
    *) echo "bench-window-compare: unknown option $1 (see the comment at the top of $0)" >&2; exit 2 ;;
  esac
done
if [[ -z $out ]]; then
  out=$(mktemp -d /tmp/quatskull-window-compare-XXXXXX)
else
  mkdir -p "$out"
fi
export VK_DRIVER_FILES=${VK_DRIVER_FILES:-/usr/share/vulkan/icd.d/lvp_icd.x86_64.json}
echo "window compare: $size, $frames frames a run, $rounds rounds, compare --compare $methods," \
  "extra options: ${*:-none}, scheduling: $(chrt -p $$ | sed -n 's/.*policy: //p' | head -1); reports in $out"
run() {  # run NAME [OPTIONS...]: one window; its load average goes next to its report
  local name=$1
  shift
  cut -d' ' -f1 /proc/loadavg > "$out/$name.load"
  "$exe" --size "$size" --quit-after "$frames" --report "$out/$name.json" "$@" 2> "$out/$name.log"
}
for ((i = 0; i < rounds; i++)); do
  if ((i % 2 == 0)); then
    run "single$i" "$@" && run "compare$i" --compare "$methods" "$@"
  else
    run "compare$i" --compare "$methods" "$@" && run "single$i" "$@"
  fi
done
python3 - "$out" "$rounds" "$methods" <<'PY'
import json, statistics, sys
out, rounds, methods = sys.argv[1], int(sys.argv[2]), sys.argv[3].split(",")
def load(name):
    with open(f"{out}/{name}.json") as f:
        r = json.load(f)
    with open(f"{out}/{name}.load") as f:
        la = float(f.read())
    assert r["complete"] and r["exit_code"] == 0, name
    assert r["frame_time_moving_camera"]["frames"] == 0, f"{name}: the camera moved"
    i = r["idle"]
    cpu = 1e3 * (i["cpu_seconds"] - i["first_frame_cpu_seconds"]) / max(1, r["frames_presented"] - 1)
    return r, r["frame_time_still_camera"]["median_ms"], cpu, la
def spread(v, f=".2f"):
    return f"{statistics.median(v):{f}} ({min(v):{f}}-{max(v):{f}})"
s_ms, c_ms, ratios, s_cpu, c_cpu = [], [], [], [], []
print("round  single ms  compare ms  ratio  single cpu ms  compare cpu ms  load s  load c"
      "  compare frames: cached/redrawn/direct")
for i in range(rounds):
    (s, ts, cs, ls), (c, tc, cc, lc) = load(f"single{i}"), load(f"compare{i}")
    assert s["compare"]["cells"] == 0, "the single view must draw no grid"
    assert c["compare"]["cells"] == len(methods), f"compare{i}: {c['compare']['cells']} cells drawn"
    s_ms.append(ts); c_ms.append(tc); ratios.append(tc / ts); s_cpu.append(cs); c_cpu.append(cc)
    f = c["scene_frames"]
    print(f"{i:>5}  {ts:>9.2f}  {tc:>10.2f}  {ratios[-1]:.3f}  {cs:>13.2f}  {cc:>14.2f}  {ls:>6.2f}  {lc:>6.2f}"
          f"  {f['cached']}/{f['static_redrawn']}/{f['direct']}")
print(f"median (min-max) over {rounds} rounds: single {spread(s_ms)} ms, compare {spread(c_ms)} ms, "
      f"compare/single {spread(ratios, '.3f')}; process CPU ms/frame: single {spread(s_cpu)}, "
      f"compare {spread(c_cpu)}, ratio {spread([c / s for c, s in zip(c_cpu, s_cpu)], '.3f')}")
PY

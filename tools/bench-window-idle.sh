#!/usr/bin/env bash
# The CPU a paused window with a still camera and no input costs, idling (the default) against
# --no-idle (drawing every iteration, as before idling existed), side by side in one build and one X
# server: N rounds, the two modes interleaved (idle first, then --no-idle first, ...), each a window
# that quits after SECONDS (--quit-after-seconds). The process's CPU time (--report's idle.cpu_seconds:
# getrusage, every thread, lavapipe's included) less its value when the first frame was presented,
# over the wall time between the two, is the steady state's CPU, start-up left out. Prints each round, then the median and min-max over the rounds, in % of one core. Runs itself
# under a private Xvfb (xvfb-run -a) when DISPLAY is unset. That the next input is answered while idle
# is checked by the window test window.idle (an XTEST key press while idling starts the clock).
#   tools/bench-window-idle.sh [--rounds N] [--seconds S] [--size WxH] [--out DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ -z "${DISPLAY:-}" ]]; then
  exec xvfb-run -a -s "-screen 0 1280x1024x24" "$0" "$@"
fi
exe=${QUATSKULL:-build/bin/quatskull}
rounds=5 seconds=10 size=800x600 out=
while [[ $# -gt 0 ]]; do
  case $1 in
    --rounds) rounds=$2; shift 2 ;;
    --seconds) seconds=$2; shift 2 ;;
    --size) size=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) echo "bench-window-idle: unknown option $1 (see the comment at the top of $0)" >&2; exit 2 ;;
  esac
done
if [[ -z $out ]]; then
  out=$(mktemp -d /tmp/quatskull-window-idle-XXXXXX)
else
  mkdir -p "$out"
fi
export VK_DRIVER_FILES=${VK_DRIVER_FILES:-/usr/share/vulkan/icd.d/lvp_icd.x86_64.json}
echo "window idle: $size, paused, still camera, ${seconds} s of steady state, $rounds rounds; reports in $out"
run() {  # run NAME SECONDS [OPTIONS...]: one paused window; its load average goes next to its report
  local name=$1 s=$2
  shift 2
  cut -d' ' -f1 /proc/loadavg > "$out/$name.load"
  "$exe" --size "$size" --paused --quit-after-seconds "$s" --report "$out/$name.json" "$@" 2> "$out/$name.log"
}
mode() {  # mode idle|busy ROUND
  local opt=()
  [[ $1 == busy ]] && opt=(--no-idle)
  run "$1$2" "$seconds" "${opt[@]}"
}
for ((i = 0; i < rounds; i++)); do
  if ((i % 2 == 0)); then
    mode idle "$i" && mode busy "$i"
  else
    mode busy "$i" && mode idle "$i"
  fi
done
python3 - "$out" "$rounds" <<'PY'
import json, statistics, sys
out, rounds = sys.argv[1], int(sys.argv[2])
def idle(name):
    with open(f"{out}/{name}.json") as f:
        r = json.load(f)
    assert r["complete"] and r["exit_code"] == 0, name
    return r["idle"], r["frames_presented"]
def steady(mode, i):
    l, frames = idle(f"{mode}{i}")
    cpu = 100.0 * (l["cpu_seconds"] - l["first_frame_cpu_seconds"]) / (
        l["wall_seconds"] - l["first_frame_wall_seconds"])
    return cpu, 100.0 * l["cpu_seconds"] / l["wall_seconds"], frames, l["frames_skipped"]
def spread(v):
    return f"{statistics.median(v):.1f} ({min(v):.1f}-{max(v):.1f})"
res = {"idle": [], "busy": []}
print("round  mode      steady CPU %  whole-run CPU %  frames drawn  skipped  load")
for i in range(rounds):
    for mode in ("idle", "busy"):
        cpu, whole, frames, skipped = steady(mode, i)
        res[mode].append((cpu, whole))
        with open(f"{out}/{mode}{i}.load") as f:
            load = f.read().strip()
        name = "idle" if mode == "idle" else "--no-idle"
        print(f"{i:5}  {name:9} {cpu:12.1f}  {whole:15.1f}  {frames:12}  {skipped:7}  {load}")
for mode, name in (("idle", "idle (default)"), ("busy", "--no-idle")):
    print(f"{name:15} steady CPU % of one core: median (min-max) {spread([c for c, _ in res[mode]])}; "
          f"whole run, start-up included: {spread([w for _, w in res[mode]])}")
PY

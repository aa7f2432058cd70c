#!/usr/bin/env bash
# `quatskull bench --json` run several times per size (each run already interleaves its cases in rounds)
# with the 1-minute load average recorded before each run; prints per run the medians of every case, and
# over the runs the median and range of each case's ms/frame, ratio to its baseline, CPU us/frame
# (update + record + submit) and process CPU ms/frame.
#   tools/bench-repeat.sh [--runs N] [--sizes WxH,WxH] [--out DIR] [-- BENCH OPTIONS...]
# e.g. tools/bench-repeat.sh --runs 3 --sizes 800x600,1280x720 -- --rounds 5 --frames 10
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${QUATSKULL:-build/bin/quatskull}
runs=3 sizes=800x600,1280x720 out=
while [[ $# -gt 0 ]]; do
  case $1 in
    --runs) runs=$2; shift 2 ;;
    --sizes) sizes=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --) shift; break ;;
    *) echo "bench-repeat: unknown option $1 (see the comment at the top of $0)" >&2; exit 2 ;;
  esac
done
if [[ -z $out ]]; then
  out=$(mktemp -d /tmp/quatskull-bench-repeat-XXXXXX)
else
  mkdir -p "$out"
fi
export VK_DRIVER_FILES=${VK_DRIVER_FILES:-/usr/share/vulkan/icd.d/lvp_icd.x86_64.json}
IFS=, read -r -a size_list <<<"$sizes"
echo "bench repeat: sizes $sizes, $runs runs each, bench options: ${*:-defaults}; JSON in $out"
for ((i = 0; i < runs; i++)); do
  for s in "${size_list[@]}"; do  # sizes alternate within each repetition
    cut -d' ' -f1 /proc/loadavg > "$out/$s-$i.load"
    "$exe" bench --json --size "$s" "$@" > "$out/$s-$i.json"
  done
done
python3 - "$out" "$runs" "${size_list[@]}" <<'PY'
import json, statistics, sys
out, runs, sizes = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
def spread(v, f="{:.2f}"):
    return f"{f.format(statistics.median(v))} ({f.format(min(v))}-{f.format(max(v))})"
for s in sizes:
    reps = []
    for i in range(runs):
        with open(f"{out}/{s}-{i}.json") as f:
            r = json.load(f)
        with open(f"{out}/{s}-{i}.load") as f:
            r["load"] = float(f.read())
        reps.append(r)
    r0 = reps[0]
    print(f"\n{s}, msaa {r0['msaa']}, {r0['rounds']} rounds of {r0['frames_per_round']} frames, "
          f"{r0['device']} ({r0['driver']}); load before each run: {', '.join(str(r['load']) for r in reps)}")
    print(f"{'case':<9} {'ms/frame':<22} {'ratio':<20} {'baseline':<20} {'cpu us/frame':<22} process cpu ms/frame")
    for k, c0 in enumerate(r0["cases"]):
        cs = [r["cases"][k] for r in reps]
        ms = spread([c["ms_per_frame"]["median"] for c in cs])
        ratio = spread([c["ratio"]["median"] for c in cs], "{:.3f}") if c0["ratio"] else "-"
        cpu = spread([c["cpu_us"]["median"] for c in cs], "{:.1f}") if c0["cpu_us"] else "-"
        pcpu = spread([c["process_cpu_ms_per_frame"]["median"] for c in cs])
        print(f"{c0['name']:<9} {ms:<22} {ratio:<20} {c0['baseline'] or '-':<20} {cpu:<22} {pcpu}")
print("\nper run: the bench's own median over its rounds; shown: median (min-max) of those over the runs")
PY

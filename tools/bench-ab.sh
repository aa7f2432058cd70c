#!/usr/bin/env bash
# Side-by-side Google Benchmark runs of several builds of one bench program, alternating, on one core at
# real-time priority (root; it keeps other processes off that core for the few seconds each run takes):
# prints per case and program the median CPU ns per iteration and (min–max) over ROUNDS runs.
#   tools/bench-ab.sh FILTER ROUNDS BIN...     e.g. tools/bench-ab.sh quatskull 12 /tmp/before build/bench/anim_bench
set -euo pipefail
[ $# -ge 3 ] || { sed -n 2,5p "$0" >&2; exit 2; }
filter=$1 rounds=$2
shift 2
out=$(mktemp)
trap 'rm -f "$out"' EXIT
for _ in $(seq "$rounds"); do
  for bin in "$@"; do
    taskset -c 1 chrt -f 50 "$bin" --benchmark_filter="$filter" --benchmark_min_time=0.05 --benchmark_format=csv \
      2>/dev/null | grep '^"' | awk -F, -v b="$bin" '{gsub(/"/, "", $1); print b, $1, $4}' >>"$out"
  done
done
python3 - "$out" <<'PY'
import collections, statistics, sys
runs = collections.defaultdict(list)
for line in open(sys.argv[1]):
    binary, case, ns = line.split()
    runs[(case, binary)].append(float(ns))
for (case, binary), v in sorted(runs.items()):
    print(f"{case:46s} {binary:32s} median {statistics.median(v):8.1f} ns  ({min(v):.1f}-{max(v):.1f}, n={len(v)})")
PY

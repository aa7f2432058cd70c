#!/usr/bin/env python3
"""Checks `quatskull bench --json` output (stdin) against what the bench promises: the five cases in
order, one figure per round for each, ratios to the named baselines recomputed here from the rounds'
ms/frame, and a frame list over the whole clip.

Usage: quatskull bench --json --rounds R --frames F ... | bench_json_check.py R F
"""
import json
import sys

rounds, frames = int(sys.argv[1]), int(sys.argv[2])
r = json.load(sys.stdin)
names = [c["name"] for c in r["cases"]]
assert names == ["full", "cached", "readback", "capture", "encode"], names
assert r["rounds"] == rounds and r["frames_per_round"] == frames, r
assert len(r["times"]) == rounds * frames, r["times"]
assert min(r["times"]) < 1.0 and max(r["times"]) > 6.0, r["times"]  # the bundled clip runs 0..8 s
ms = {c["name"]: c["ms_per_frame"]["rounds"] for c in r["cases"]}
for c in r["cases"]:
    assert len(ms[c["name"]]) == rounds and all(x > 0 for x in ms[c["name"]]), c
    spread = c["ms_per_frame"]
    assert spread["min"] <= spread["median"] <= spread["max"], c
    cpu = c["process_cpu_ms_per_frame"]["rounds"]
    assert len(cpu) == rounds and all(x > 0 for x in cpu), c
baselines = {"cached": lambda k: ms["full"][k], "readback": lambda k: ms["cached"][k],
             "capture": lambda k: max(ms["cached"][k], ms["encode"][k]), "encode": lambda k: ms["cached"][k]}
for c in r["cases"]:
    if c["name"] == "full":
        assert c["baseline"] is None and c["ratio"] is None, c
        continue
    want = [ms[c["name"]][k] / baselines[c["name"]](k) for k in range(rounds)]
    got = c["ratio"]["rounds"]
    assert all(abs(g - w) <= 1e-6 * w for g, w in zip(got, want)), (c["name"], got, want)
assert r["cases"][4]["cpu_us"] is None and r["cases"][1]["cpu_us"]["median"] > 0, r["cases"]
print("bench --json: ok")

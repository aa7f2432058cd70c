#!/usr/bin/env python3
"""gltf.samples: the files the external checks read, made by the real command line.

For each sample NAME (inputs from gltf_samples): `quatskull export --keyframes INPUT --out NAME.glb`
with the shipped skull mesh, then `quatskull pose --keyframes NAME.glb -t ...` at the times in
NAME.times, saved as NAME.poses.jsonl (one JSON object per line). Exits 1 when a command fails.

  run_samples.py QUATSKULL GLTF_SAMPLES OUT_DIR MODEL.glb SKULL.json
"""
import pathlib
import subprocess
import sys

SAMPLES = {"linear": "linear.json", "step": "step.json", "mixed": "mixed.json", "cubic": "cubic_source.glb",
           "cubic_keys": "cubic_keys.json"}


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        sys.exit(f"{' '.join(map(str, cmd[:6]))} ...: exit {r.returncode}\n{r.stdout}{r.stderr}")
    return r.stdout


def main():
    if len(sys.argv) != 6:
        sys.exit(__doc__)
    quatskull, samples, out, model, skull = sys.argv[1:]
    out = pathlib.Path(out)
    run([samples, out, model, skull])
    for name, source in SAMPLES.items():
        glb = out / f"{name}.glb"
        print(run([quatskull, "export", "--keyframes", out / source, "--model", model, "--out", glb]), end="")
        times = (out / f"{name}.times").read_text().split()
        args = [quatskull, "pose", "--keyframes", glb]
        for t in times:
            args += ["-t", t]
        poses = run(args)
        (out / f"{name}.poses.jsonl").write_text(poses)
        print(f"{name}: {len(poses.splitlines())} poses from quatskull pose")
    print(f"{len(SAMPLES)} passed, 0 failed")


if __name__ == "__main__":
    main()

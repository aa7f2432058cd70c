#!/usr/bin/env python3
"""gltf.window: the window opens an exported GLB as both the model and the animation (issue 12):
`quatskull --model skull.glb --keyframes skull.glb` shows exactly the picture of the bundled skull.glb
playing skull.json (screenshots equal byte for byte, lavapipe, --validate with 0 messages), and another
time gives another picture (so the comparison sees the animation).

Usage: window_gltf_test.py QUATSKULL SKULL_JSON WORKDIR [unittest arguments]
Needs a display: CTest runs it under xvfb-run with lavapipe pinned.
"""
import json
import os
import shutil
import subprocess
import sys
import unittest

QS = SKULL = WORK = None


def run(*args, timeout=170):
    p = subprocess.run([QS, *map(str, args)], capture_output=True, text=True, timeout=timeout, cwd=WORK)
    return p.returncode, p.stdout, p.stderr


def read(path, mode="rb"):
    with open(path, mode) as f:
        return f.read()


class WindowGltfTest(unittest.TestCase):
    def window_shot(self, name, time, *extra):
        """Runs the window paused at `time` for a few frames; returns the screenshot's bytes."""
        shot, report = os.path.join(WORK, name + ".png"), os.path.join(WORK, name + ".json")
        code, _, err = run("--size", "320x240", "--time", time, "--paused", "--frames", "8", "--validate",
                           "--screenshot", shot, "--report", report, *extra)
        self.assertEqual(code, 0, err)
        r = json.loads(read(report, "r"))
        self.assertTrue(r["complete"], r)
        self.assertEqual(r["validation_messages"], 0, err)
        self.assertEqual(r["rejections"], [], r["rejections"])
        return read(shot)

    def test_exported_glb_as_model_and_keyframes(self):
        glb = os.path.join(WORK, "skull.glb")
        code, _, err = run("export", "--keyframes", SKULL, "--out", glb)
        self.assertEqual(code, 0, err)
        from_glb = self.window_shot("from_glb", 3, "--model", glb, "--keyframes", glb)
        bundled = self.window_shot("bundled", 3, "--keyframes", SKULL)
        self.assertTrue(from_glb == bundled, "the window shows the exported GLB differently")
        other_time = self.window_shot("from_glb_t1", 1, "--model", glb, "--keyframes", glb)
        self.assertFalse(other_time == from_glb, "t = 1 and t = 3 give the same picture")


if __name__ == "__main__":
    QS, SKULL, WORK = sys.argv[1:4]
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    unittest.main(argv=[sys.argv[0]] + sys.argv[4:], verbosity=2)

#!/usr/bin/env python3
"""CLI tests for glTF keyframes (issue 12): `export`, then `check`, `pose` and `render` on the exported
file, `--animation`/`--node`, and the exit codes (1 bad input, 2 usage).

Usage: cli_gltf_test.py QUATSKULL SKULL_JSON WORKDIR [unittest arguments]
The exported skull.glb must play exactly like skull.json: the same `pose` output, byte for byte, and
the same rendered PNG (render runs on lavapipe under --validate).
"""
import json
import os
import shutil
import subprocess
import sys
import unittest

QS = SKULL = WORK = None


def run(*args, timeout=120):
    p = subprocess.run([QS, *map(str, args)], capture_output=True, text=True, timeout=timeout)
    return p.returncode, p.stdout, p.stderr


def export(name, *extra):
    out = os.path.join(WORK, name)
    code, stdout, stderr = run("export", "--out", out, *extra)
    if code != 0:
        raise AssertionError(f"export exited {code}: {stderr}")
    return out


TIMES = ["-t", "0", "-t", "1", "-t", "2", "-t", "3.75", "-t", "7.999", "-t", "8", "-t", "-1", "-t", "12"]


class ExportTest(unittest.TestCase):
    def test_exported_skull_plays_like_skull_json(self):
        glb = export("skull.glb", "--keyframes", SKULL)
        code, json_poses, _ = run("pose", "--keyframes", SKULL, *TIMES)
        self.assertEqual(code, 0)
        code, glb_poses, err = run("pose", "--keyframes", glb, *TIMES)
        self.assertEqual(code, 0, err)
        self.assertEqual(glb_poses, json_poses)
        code, out, err = run("pose", "--keyframes", glb, "--animation", "skull", "--node", "0", *TIMES)
        self.assertEqual((code, out), (0, json_poses), err)

    def test_extras_keep_the_keyframes_file(self):
        glb = export("extras.glb", "--keyframes", SKULL)
        with open(glb, "rb") as f:
            data = f.read()
        length = int.from_bytes(data[12:16], "little")
        doc = json.loads(data[20:20 + length])
        q = doc["animations"][0]["extras"]["quatskull"]
        with open(SKULL) as f:
            self.assertEqual(q["keyframes_json"], f.read())  # the file's own text, as written
        self.assertEqual(q["loop"], True)
        self.assertEqual([k["time"] for k in q["keyframes"]], [0, 2, 4, 6, 8])

    def test_default_keyframes_and_model(self):
        glb = export("default.glb")
        code, out, _ = run("pose", "--keyframes", glb, "-t", "1")
        self.assertEqual(code, 0)
        self.assertEqual(json.loads(out)["translation"], [-3.5, 1, 5])

    def test_render_of_the_export_is_the_same_picture(self):
        glb = export("render.glb", "--keyframes", SKULL)
        a, b = os.path.join(WORK, "from_glb.png"), os.path.join(WORK, "from_json.png")
        for out, extra in ((a, ["--model", glb, "--keyframes", glb]), (b, [])):
            code, _, err = run("render", "--time", "3", "--size", "320x240", "--validate", "--out", out, *extra,
                               timeout=300)
            self.assertEqual(code, 0, err)
        with open(a, "rb") as fa, open(b, "rb") as fb:
            self.assertTrue(fa.read() == fb.read(), "the two renders differ")

    def test_export_refusals(self):
        self.assertEqual(run("export")[0], 2)  # --out is required
        code, _, err = run("export", "--out", os.path.join(WORK, "x.gltf"))
        self.assertEqual(code, 2)
        self.assertIn("must end in .glb", err)
        code, _, err = run("export", "--out", WORK)  # not a .glb name: usage
        self.assertEqual(code, 2)
        folder = os.path.join(WORK, "folder.glb")
        os.makedirs(folder, exist_ok=True)
        code, _, err = run("export", "--out", folder)
        self.assertEqual(code, 1, err)
        bad = os.path.join(WORK, "bad.json")
        with open(bad, "w") as f:
            f.write('{"version": 1, "keyframes": []}')
        code, _, err = run("export", "--keyframes", bad, "--out", os.path.join(WORK, "never.glb"))
        self.assertEqual(code, 1)
        self.assertFalse(os.path.exists(os.path.join(WORK, "never.glb")))


class CheckTest(unittest.TestCase):
    def test_lists_animations_nodes_and_channels(self):
        glb = export("check.glb", "--keyframes", SKULL)
        code, out, err = run("check", glb)
        self.assertEqual(code, 0, err)
        lines = out.splitlines()
        self.assertEqual(lines[0], f"{glb}: 1 animation, 2 nodes")
        self.assertEqual(lines[1], "  animation 0 'skull': 3 channels")
        self.assertEqual(lines[2], "    channel 0: translation of node 0 'skull', LINEAR, 5 keys")
        self.assertEqual(lines[3], "    channel 1: rotation of node 0 'skull', LINEAR, 5 keys")
        self.assertEqual(lines[4], "    channel 2: scale of node 0 'skull', LINEAR, 5 keys")
        self.assertTrue(lines[5].startswith(f"{glb}: ok: animation 0 'skull', node 0 'skull': 3 channels, 5 key times"),
                        lines[5])

    def test_counts_the_exported_keys_by_interpolation(self):
        keys = os.path.join(WORK, "modes.json")
        with open(keys, "w") as f:
            json.dump({"version": 1, "loop": False, "keyframes": [
                {"time": 0, "interpolation": "cubic", "translation": [0, 0, 0], "scale": 1,
                 "rotation": {"axis": [0, 1, 0], "degrees": 0}},
                {"time": 1, "interpolation": "linear", "translation": [1, 2, 0], "scale": 2,
                 "rotation": {"axis": [0, 1, 0], "degrees": 40}},
                {"time": 2, "interpolation": "cubic", "translation": [5, 2, -2], "scale": 1,
                 "rotation": {"axis": [1, 0, 0], "degrees": 60}},
                {"time": 4, "translation": [6, 0, 0], "scale": 0.5,
                 "rotation": {"axis": [0, 0, 1], "degrees": -30}}]}, f)
        glb = export("modes.glb", "--keyframes", keys)  # (export refuses "cubic" mixed with "step")
        code, out, err = run("check", glb)
        self.assertEqual(code, 0, err)
        self.assertEqual(out.splitlines()[-1],
                         f"{glb}: ok: animation 0 'skull', node 0 'skull': 3 channels, 4 key times (2 linear, 2 cubic), "
                         "0.00\u20134.00 s, no loop, keyframes from the quatskull extras")

    def test_bad_selection_and_bad_files(self):
        glb = export("sel.glb", "--keyframes", SKULL)
        code, _, err = run("check", glb, "--animation", "walk")
        self.assertEqual(code, 1)
        self.assertIn(f"{glb}: has no animation named 'walk' (animations: 0 'skull')", err)
        code, _, err = run("pose", "--keyframes", glb, "--node", "1", "-t", "0")
        self.assertEqual(code, 1)
        self.assertIn("animation 0 'skull' does not animate node 1 'skull mesh (book axes)'", err)
        cut = os.path.join(WORK, "cut.glb")
        with open(glb, "rb") as f, open(cut, "wb") as g:
            g.write(f.read()[:100])
        for args in (["check", cut], ["pose", "--keyframes", cut, "-t", "0"],
                     ["export", "--keyframes", cut, "--out", os.path.join(WORK, "o.glb")]):
            code, _, err = run(*args)
            self.assertEqual(code, 1, args)
            self.assertIn(cut + ": GLB header says", err, args)
        code, _, err = run("render", "--keyframes", cut, "--out", os.path.join(WORK, "o.png"), timeout=300)
        self.assertEqual(code, 1)
        self.assertIn(cut + ": GLB header says", err)

    def test_animation_options_need_a_gltf_file(self):
        for args in (["pose", "-t", "0", "--animation", "0"], ["pose", "-t", "0", "--keyframes", SKULL, "--node", "a"],
                     ["check", SKULL, "--animation", "0"], ["render", "--animation", "0", "--out", "x.png"],
                     ["export", "--node", "0", "--out", os.path.join(WORK, "n.glb")]):
            code, _, err = run(*args)
            self.assertEqual(code, 2, args)
            self.assertIn("needs a .gltf or .glb keyframes file", err, args)


if __name__ == "__main__":
    QS, SKULL, WORK = sys.argv[1:4]
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    unittest.main(argv=[sys.argv[0]] + sys.argv[4:], verbosity=2)

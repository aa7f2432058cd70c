#!/usr/bin/env python3
"""gltf.cli_skin: the command line with node trees and skins (issue 22).

  - every file of the bad-rig corpus (tests/gltf/bad, expected.txt) is refused by `check --animation all`
    and by `pose --animation all` with exit 1 and its message, nothing on stdout;
  - `pose` on the two-object Blender scene: a root node prints what the single-node path prints, with one
    animation or all; a child's "world" is its parent's world × its own matrix; the old refusals stay;
  - `render` and `bench` refuse a --model's mistyped --animation, naming what the file has, and a right
    one for a glTF drawn as one still mesh (no skin, no node tree, or a tree the rig reader refuses);
  - `check` lists the node tree, the skin and the influences.

  cli_skin_test.py QUATSKULL DATA_DIR BAD_DIR
"""
import json
import os
import struct
import subprocess
import sys
import tempfile
import unittest


def run(*args):
    r = subprocess.run([QS, *map(str, args)], capture_output=True, text=True, timeout=60)
    return r.returncode, r.stdout, r.stderr


def poses(*args):
    code, out, err = run("pose", *args)
    if code != 0:
        raise AssertionError(f"pose {args} exited {code}: {err}")
    return [json.loads(line) for line in out.splitlines()]


def matrix(world):  # column-major 16 numbers -> rows
    return [[world[c * 4 + r] for c in range(4)] for r in range(4)]


def trs(p):  # the local matrix of a pose's translation, rotation (x, y, z, w) and scale, as rows
    x, y, z, w = p["rotation"]
    r = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
         [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
         [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    s = p["scale"]
    return [[r[i][j] * s[j] for j in range(3)] + [p["translation"][i]] for i in range(3)] + [[0, 0, 0, 1]]


def product(a, b):
    return [[sum(a[r][k] * b[k][c] for k in range(4)) for c in range(4)] for r in range(4)]


class BadRigTest(unittest.TestCase):
    def test_each_bad_file_is_refused_with_its_message(self):
        with open(os.path.join(BAD, "expected.txt")) as f:
            cases = [line.rstrip("\n").split("\t") for line in f if line.strip()]
        self.assertGreaterEqual(len(cases), 20)
        for name, words in cases:
            path = os.path.join(BAD, name)
            for args in (["check", "--animation", "all", path], ["pose", "-k", path, "--animation", "all", "-t", "0"]):
                with self.subTest(name=name, command=args[0]):
                    code, out, err = run(*args)
                    self.assertEqual(code, 1, err)
                    self.assertNotIn(": ok:", out)
                    self.assertIn(f"{path}: ", err)
                    self.assertIn(words, err)


class HierarchyPoseTest(unittest.TestCase):
    def setUp(self):
        self.hier = os.path.join(DATA, "hier.glb")

    def test_a_root_prints_what_the_single_node_path_prints(self):
        times = ["-t", "0", "-t", "0.7", "-t", "3"]
        plain = run("pose", "-k", self.hier, *times)
        self.assertEqual(plain[0], 0, plain[2])
        self.assertEqual(run("pose", "-k", self.hier, "--node", "parent", *times), plain)
        self.assertEqual(run("pose", "-k", self.hier, "--animation", "all", *times), plain)
        self.assertEqual(run("pose", "-k", self.hier, "--animation", "all", "--node", "1", *times), plain)

    def test_all_on_a_quatskull_export_is_its_one_animation(self):
        # An export's nodes carry a mirroring scale (1, 1, -1): a node tree may, a skeleton may not.
        with tempfile.TemporaryDirectory() as d:
            glb = os.path.join(d, "skull.glb")
            code, _, err = run("export", "--out", glb)
            self.assertEqual(code, 0, err)
            times = ["-t", "0", "-t", "2.5", "-t", "9"]
            plain = run("pose", "-k", glb, *times)
            self.assertEqual(plain[0], 0, plain[2])
            self.assertEqual(run("pose", "-k", glb, "--animation", "all", *times), plain)

    def test_a_childs_world_is_its_parents_times_its_own(self):
        for t in ("0.3", "1.1", "2.5"):
            (parent,) = poses("-k", self.hier, "--node", "parent", "-t", t)
            (child,) = poses("-k", self.hier, "--animation", "all", "--node", "child", "-t", t)
            (alone,) = poses("-k", self.hier, "--animation", "child_action", "-t", t)
            # Its own pose is child_action's either way; with that animation alone the parent stays at
            # rest, with all it moves: the world is the moving parent's world × the child's own matrix.
            self.assertEqual(child["translation"], alone["translation"])
            self.assertEqual(child["rotation"], alone["rotation"])
            want = product(matrix(parent["world"]), trs(child))
            got = matrix(child["world"])
            for r in range(4):
                for c in range(4):
                    self.assertAlmostEqual(got[r][c], want[r][c], delta=1e-6)

    def test_a_child_with_one_animation_has_its_parent_at_rest(self):
        (rest,) = poses("-k", self.hier, "--node", "parent", "-t", "0")  # the parent's first key
        (child,) = poses("-k", self.hier, "--animation", "1", "--node", "child", "-t", "1.2")
        # parent_action's first key is the node's own pose in the file: Blender keyed it there.
        want = product(matrix(rest["world"]), trs(child))
        got = matrix(child["world"])
        for r in range(4):
            for c in range(4):
                self.assertAlmostEqual(got[r][c], want[r][c], delta=1e-6)

    def test_refusals(self):
        code, out, err = run("pose", "-k", self.hier, "--node", "child", "-t", "0")
        self.assertEqual((code, out), (1, ""))
        self.assertIn("animation 0 'parent_action' does not animate node 0 'child'", err)
        code, out, err = run("pose", "-k", self.hier, "--animation", "all", "--node", "nobody", "-t", "0")
        self.assertEqual((code, out), (1, ""))
        self.assertIn(f"{self.hier}: the scene has no node named 'nobody'", err)


class ModelAnimationTest(unittest.TestCase):
    """A --model's --animation that names nothing in the file is refused (exit 1) by the scene commands,
    naming the file, the animation asked for and the file's animations (assets::find_animation's words),
    for a skinned mesh, a node tree, a plain mesh and an .m3d without clips; never a note that the model is
    drawn still."""

    def test_a_mistyped_animation_is_refused_naming_what_the_file_has(self):
        models = os.path.join(DATA, "..", "..", "..", "assets", "models")
        cases = [(os.path.join(DATA, "hier.glb"), "(it has: parent_action, child_action)"),
                 (os.path.join(models, "twist_rig.glb"), "(it has: twist)"),
                 (os.path.join(models, "skull.glb"), "(it has none)")]
        with tempfile.TemporaryDirectory() as d:
            # An .m3d without clips: the marker board with its one clip left out.
            with open(os.path.join(DATA, "..", "..", "data", "m3d", "marker.m3d")) as f:
                text = f.read().replace("#AnimationClips 1", "#AnimationClips 0")
            still = os.path.join(d, "still.m3d")
            with open(still, "w") as f:
                f.write(text[:text.index("***************AnimationClips")])
            code, _, err = run("render", "--model", still, "--size", "64x48", "--out", os.path.join(d, "still.png"))
            self.assertEqual(code, 0, err)  # a model that plays, only without clips
            cases.append((still, "(it has none)"))
            for model, has in cases:
                for cmd in (["render", "--out", os.path.join(d, "f.png")], ["bench", "--frames", "2"]):
                    with self.subTest(model=model, command=cmd[0]):
                        code, out, err = run(*cmd, "--model", model, "--animation", "walk", "--size", "64x48")
                        self.assertEqual((code, out), (1, ""), err)
                        self.assertIn(f"{model}: animation 'walk': not in the file {has}", err)
                        self.assertNotIn("drawn as one mesh", err)
                        self.assertNotIn("skull.json", err)  # the keyframes file is not what is wrong
                self.assertFalse(os.path.exists(os.path.join(d, "f.png")))

    def test_a_right_animation_still_plays(self):
        with tempfile.TemporaryDirectory() as d:
            for animation in ("child_action", "1", "all"):
                code, _, err = run("render", "--model", os.path.join(DATA, "hier.glb"), "--animation", animation,
                                   "--size", "64x48", "--out", os.path.join(d, "f.png"))
                self.assertEqual(code, 0, err)
                self.assertNotIn("note:", err)


def rewrite_glb(src, dst, edit):
    """Writes `src` to `dst` with its JSON chunk passed through edit(doc) (the binary chunk kept)."""
    with open(src, "rb") as f:
        glb = f.read()
    length = int.from_bytes(glb[12:16], "little")
    doc = json.loads(glb[20:20 + length])
    edit(doc)
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    body = len(text).to_bytes(4, "little") + b"JSON" + text + glb[20 + length:]
    with open(dst, "wb") as f:
        f.write(glb[:8] + (12 + len(body)).to_bytes(4, "little") + body)
    return text.decode()


class StillModelAnimationTest(unittest.TestCase):
    """A glTF --model drawn as one still mesh has no animation to play: a right --animation for it is
    refused (exit 1) naming the model and why, not blamed on the keyframes JSON nor dropped."""

    def refused(self, model, animation, words):
        with tempfile.TemporaryDirectory() as d:
            for cmd in (["render", "--out", os.path.join(d, "f.png")], ["bench", "--frames", "2"]):
                with self.subTest(model=model, animation=animation, command=cmd[0]):
                    code, out, err = run(*cmd, "--model", model, "--animation", animation, "--size", "64x48")
                    self.assertEqual((code, out), (1, ""), err)
                    self.assertIn(f"{model}: --animation {animation}: {words}", err)
                    self.assertIn(", so it has no animation to choose", err)
                    self.assertNotIn("drawn as one mesh", err)
                    self.assertNotIn("skull.json", err)  # the keyframes file is not what is wrong
            self.assertFalse(os.path.exists(os.path.join(d, "f.png")))

    def test_a_plain_mesh_with_animations(self):
        still = "this model plays as one still mesh (no skin, no node tree)"
        with tempfile.TemporaryDirectory() as d:
            # The two cubes side by side: no "children" (nor "skins"), their two animations kept.
            flat = os.path.join(d, "flat.glb")

            def unparent(doc):
                del doc["nodes"][1]["children"]
                doc["scenes"][0]["nodes"] = [1, 0]
            text = rewrite_glb(os.path.join(DATA, "hier.glb"), flat, unparent)
            self.assertNotIn('"children"', text)
            self.assertNotIn('"skins"', text)
            for animation in ("child_action", "0", "all"):
                self.refused(flat, animation, still)
            # quatskull's export: one mesh node under the animated one, no tree of meshes.
            glb = os.path.join(d, "skull.glb")
            code, _, err = run("export", "--out", glb)
            self.assertEqual(code, 0, err)
            self.refused(glb, "skull", still)
            for model in (flat, glb):  # without --animation both are drawn, still
                code, _, err = run("render", "--model", model, "--size", "64x48", "--out", os.path.join(d, "f.png"))
                self.assertEqual(code, 0, err)

    def test_a_tree_the_rig_reader_refuses(self):
        with tempfile.TemporaryDirectory() as d:
            mirror = os.path.join(d, "mirror.glb")  # the child mirrored: no skeleton node
            rewrite_glb(os.path.join(DATA, "hier.glb"), mirror, lambda doc: doc["nodes"][0].update(scale=[1, 1, -1]))
            self.refused(mirror, "child_action", "it is not played as a node tree (animation 1 'child_action': "
                         "node 0 'child' (in the book's axes): scale.values[0]: every component must be finite "
                         "and greater than 0) but as one still mesh")
            code, _, err = run("render", "--model", mirror, "--size", "64x48", "--out", os.path.join(d, "f.png"))
            self.assertEqual(code, 0, err)  # without --animation: drawn as one mesh, with the note
            self.assertIn(f"note: {mirror}: animation 1 'child_action': ", err)
            self.assertIn("not played as a node tree, drawn as one mesh", err)


class TreeExportTest(unittest.TestCase):
    def test_export_of_a_tree_is_the_scene_at_rest(self):
        # render draws hier.glb as a node tree (node-space cubes moved by their nodes); export still writes
        # the scene merged at rest: the parent cube (side 0.6) at (1, 0.5, 0), the child (0.3) at z = -2.
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "tree.glb")
            code, _, err = run("export", "--model", os.path.join(DATA, "hier.glb"), "--out", out)
            self.assertEqual(code, 0, err)
            with open(out, "rb") as f:
                glb = f.read()
        length = int.from_bytes(glb[12:16], "little")
        position = json.loads(glb[20:20 + length])["accessors"][0]
        self.assertEqual(position["count"], 48)
        for got, want in zip(position["min"] + position["max"], [0.7, 0.2, -2.15, 1.3, 0.8, 0.3]):
            self.assertAlmostEqual(got, want, places=6)


class M3dExportTest(unittest.TestCase):
    def test_export_of_an_m3d_keeps_its_own_winding(self):
        # render rewinds marker.m3d's scene mesh for the book's mirrored placement (app::wind_for_world);
        # export carries no mirror, so every exported triangle must still wind along its normals, as the
        # hand-made file does (glTF: counter-clockwise front, cross(b - a, c - a) along the normal).
        m3d = os.path.join(DATA, "..", "..", "data", "m3d", "marker.m3d")
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "marker.glb")
            code, _, err = run("export", "--model", m3d, "--out", out)
            self.assertEqual(code, 0, err)
            with open(out, "rb") as f:
                glb = f.read()
        length = int.from_bytes(glb[12:16], "little")
        doc = json.loads(glb[20:20 + length])
        binary = glb[20 + length + 8:]
        prim = doc["meshes"][0]["primitives"][0]

        def read(index, comps, fmt):
            acc = doc["accessors"][index]
            view = doc["bufferViews"][acc["bufferView"]]
            start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
            size = struct.calcsize(fmt)
            flat = [struct.unpack_from(fmt, binary, start + i * size)[0] for i in range(acc["count"] * comps)]
            return [flat[i:i + comps] for i in range(0, len(flat), comps)]

        pos = read(prim["attributes"]["POSITION"], 3, "<f")
        nrm = read(prim["attributes"]["NORMAL"], 3, "<f")
        fmt = {5121: "<B", 5123: "<H", 5125: "<I"}[doc["accessors"][prim["indices"]]["componentType"]]
        idx = [i[0] for i in read(prim["indices"], 1, fmt)]
        self.assertEqual(len(idx), 12)
        for t in range(0, len(idx), 3):
            a, b, c = (pos[i] for i in idx[t:t + 3])
            e1 = [b[k] - a[k] for k in range(3)]
            e2 = [c[k] - a[k] for k in range(3)]
            cross = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]]
            n = nrm[idx[t]]
            self.assertGreater(sum(cross[k] * n[k] for k in range(3)), 0, f"triangle {t // 3} winds against its normal")


class CheckListingTest(unittest.TestCase):
    def test_tree_skin_and_influences(self):
        f = os.path.join(DATA, "twist_bezier.glb")
        code, out, err = run("check", f)
        self.assertEqual(code, 0, err)
        self.assertIn("\n  scene: 5 nodes\n    node 4 'chain'\n      node 3 'tube' (skinned mesh)\n      node 2 'root'\n"
                      "        node 1 'mid' (moved by animation 0)\n          node 0 'tip' (moved by animation 0)\n"
                      "  skin 0: 3 joints (node 2 'root', node 1 'mid', node 0 'tip')\n"
                      "  skinned mesh: 156 vertices, 288 triangles; influences per vertex: ", out)
        self.assertNotIn("node tree:", out)  # a skinned mesh is no node tree
        self.assertTrue(out.splitlines()[-1].startswith(f"{f}: ok: animation 0 'twist', node 1 'mid'"))

    def test_all_animations(self):
        f = os.path.join(DATA, "hier.glb")
        code, out, err = run("check", f, "--animation", "all")
        self.assertEqual(code, 0, err)
        self.assertIn("  scene: 2 nodes\n    node 1 'parent' (moved by animation 0)\n"
                      "      node 0 'child' (moved by animation 1)\n", out)
        self.assertIn("\n  node tree: --model plays its 2 mesh nodes, each at its animated world matrix", out)
        self.assertEqual(out.splitlines()[-1], f"{f}: ok: all 2 animations at once, 2 nodes moved, 0.04\u20132.04 s")


if __name__ == "__main__":
    QS, DATA, BAD = sys.argv[1:4]
    unittest.main(argv=sys.argv[:1] + sys.argv[4:], verbosity=2)

#!/usr/bin/env python3
"""CLI tests for `quatskull pose`, `check` and `render` (exit codes, stdout JSON, pose values) and for
what every command's options accept.

Usage: cli_test.py QUATSKULL DATA_DIR SKULL_JSON [unittest arguments, e.g. PoseTest]
Expected values are computed here independently (Python doubles), never taken from quatskull.
"""
import json
import math
import os
import re
import stat
import subprocess
import sys
import tempfile
import threading
import unittest

QS = DATA = SKULL = None


def run(*args):
    p = subprocess.run([QS, *args], capture_output=True, text=True, timeout=60)
    return p.returncode, p.stdout, p.stderr


def poses(*args):
    code, out, err = run("pose", *args)
    if code != 0:
        raise AssertionError(f"pose {args} exited {code}: {err}")
    return [json.loads(line) for line in out.splitlines()]


def quat_axis_deg(axis, deg):
    n = math.sqrt(sum(a * a for a in axis))
    h = math.radians(deg) / 2
    return [a / n * math.sin(h) for a in axis] + [math.cos(h)]


def slerp(a, b, t):
    d = sum(x * y for x, y in zip(a, b))
    if d < 0:
        b, d = [-x for x in b], -d
    th = math.acos(min(1.0, d))
    s = math.sin(th)
    return [(math.sin((1 - t) * th) * x + math.sin(t * th) * y) / s for x, y in zip(a, b)]


def rotation_matrix(q):
    """Column-vector rotation matrix R (p' = R p) of a unit quaternion, as rows R[row][col]."""
    x, y, z, w = q
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]


class Helpers(unittest.TestCase):
    def assertClose(self, got, want, tol=1e-6):
        self.assertEqual(len(got), len(want))
        for g, w in zip(got, want):
            self.assertAlmostEqual(g, w, delta=tol, msg=f"{got} != {want}")

    def assertWorld(self, p, tol=1e-5):
        """world = T·R·S in column-major order: element [c*4 + r] is row r of column c."""
        m = p["world"]
        self.assertEqual(len(m), 16)
        r = rotation_matrix(p["rotation"])
        for c in range(3):
            for row in range(3):
                self.assertAlmostEqual(m[c * 4 + row], r[row][c] * p["scale"][c], delta=tol)
            self.assertEqual(m[c * 4 + 3], 0.0)
        self.assertEqual(m[12:15], p["translation"])
        self.assertEqual(m[15], 1.0)


class PoseTest(Helpers):
    def test_time_zero_is_key_zero_exactly(self):
        (p,) = poses("--keyframes", os.path.join(DATA, "two_keys.json"), "--time", "0")
        self.assertEqual(set(p), {"time", "translation", "scale", "rotation", "world"})
        self.assertEqual(p["time"], 0.0)
        self.assertEqual(p["translation"], [1.0, 2.0, 3.0])
        self.assertEqual(p["scale"], [1.0, 2.0, 4.0])
        self.assertEqual(p["rotation"], [0.0, 0.0, 0.0, 1.0])
        self.assertEqual(p["world"], [1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 4, 0, 1, 2, 3, 1])

    def test_midpoint_is_lerp_and_slerp(self):
        (p,) = poses("--keyframes", os.path.join(DATA, "two_keys.json"), "--time", "1")
        self.assertEqual(p["time"], 1.0)
        self.assertClose(p["translation"], [2, 4, 1])
        self.assertClose(p["scale"], [1.5, 2, 3])
        self.assertClose(p["rotation"], slerp([0, 0, 0, 1], quat_axis_deg([0, 0, 1], 90), 0.5))
        self.assertClose(p["rotation"], quat_axis_deg([0, 0, 1], 45))
        self.assertWorld(p)

    def test_clamped_outside_the_clip(self):
        before, after = poses("--keyframes", os.path.join(DATA, "two_keys.json"), "--time", "-3", "--time", "50")
        self.assertEqual(before["time"], -3.0)
        self.assertEqual(before["translation"], [1.0, 2.0, 3.0])
        self.assertEqual(after["translation"], [3.0, 6.0, -1.0])
        self.assertEqual(after["scale"], [2.0, 2.0, 2.0])

    def test_default_skull_one_line_per_time(self):
        ps = poses("--time", "0", "--time", "1", "--time", "8", "--time", "9.5")
        self.assertEqual([p["time"] for p in ps], [0, 1, 8, 9.5])
        q0 = quat_axis_deg([0, 1, 0], 30)
        q1 = quat_axis_deg([1, 1, 2], 45)
        self.assertEqual(ps[0]["translation"], [-7.0, 0.0, 0.0])
        self.assertEqual(ps[0]["scale"], [0.25, 0.25, 0.25])
        self.assertClose(ps[0]["rotation"], q0, 1e-7)
        self.assertClose(ps[1]["translation"], [-3.5, 1, 5])
        self.assertClose(ps[1]["scale"], [0.375] * 3)
        self.assertClose(ps[1]["rotation"], slerp(q0, q1, 0.5))
        # No wrapping: 9.5 is clamped to the last key (8), even though the clip loops.
        self.assertEqual(ps[3]["translation"], [-7.0, 0.0, 0.0])
        for p in ps:
            self.assertWorld(p)

    def test_bad_file_exits_1_with_diagnostics(self):
        bad = os.path.join(DATA, "bad.json")
        code, out, err = run("pose", "--keyframes", bad, "--time", "0")
        self.assertEqual(code, 1)
        self.assertEqual(out, "")
        self.assertIn(f"{bad}:6:14: keyframes[2].time: must be greater than keyframes[1].time (4 <= 4)", err)
        code, _, err = run("pose", "--keyframes", os.path.join(DATA, "missing.json"), "--time", "0")
        self.assertEqual(code, 1)
        self.assertIn("cannot open", err)

    def test_usage_errors_exit_2(self):
        for args in (["pose"], ["pose", "--time"], ["pose", "--time", "abc"], ["pose", "--time", "nan"],
                     ["pose", "--time", "inf"], ["pose", "--time", "1e999"], ["pose", "--time", "1", "--bogus"]):
            code, out, _ = run(*args)
            self.assertEqual(code, 2, args)
            self.assertEqual(out, "", args)


def method_pose(method, *args):
    (p,) = poses("--method", method, *args)
    return p


def column_length(world, c):
    return math.sqrt(sum(world[c * 4 + r] ** 2 for r in range(3)))


class MethodTest(Helpers):
    """pose --method M on two_keys.json: the identity at t = 0 to 90° about z at t = 2, translation
    (1, 2, 3) -> (3, 6, -1), scale (1, 2, 4) -> 2. Expected values are closed forms."""

    TWO = None

    @classmethod
    def setUpClass(cls):
        cls.TWO = os.path.join(DATA, "two_keys.json")

    def test_every_method_prints_the_pose_fields_and_angular_speed(self):
        for m in ("slerp", "nlerp", "lerp", "euler", "matrix", "squad"):
            p = method_pose(m, "--keyframes", self.TWO, "--time", "0")
            self.assertEqual(set(p), {"time", "translation", "scale", "rotation", "world", "angular_speed"}, m)
            self.assertEqual(p["rotation"], [0.0, 0.0, 0.0, 1.0], m)  # a key exactly
            self.assertEqual(p["world"], [1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 4, 0, 1, 2, 3, 1], m)
            # Outside the keys the rotation does not change.
            before, after = poses("--method", m, "--keyframes", self.TWO, "--time", "-1", "--time", "3")
            self.assertEqual((before["angular_speed"], after["angular_speed"]), (0.0, 0.0), m)
            self.assertEqual(after["translation"], [3.0, 6.0, -1.0])

    def test_slerp_turns_at_constant_speed(self):
        # 90° in 2 s: pi/4 rad/s everywhere inside the segment; at t = 1 the product's pose.
        plain = poses("--keyframes", self.TWO, "--time", "1")[0]
        for t in ("0", "0.3", "1", "1.9", "2"):
            p = method_pose("slerp", "--keyframes", self.TWO, "--time", t)
            self.assertAlmostEqual(p["angular_speed"], math.pi / 4, delta=1e-6, msg=t)
        p = method_pose("slerp", "--keyframes", self.TWO, "--time", "1")
        self.assertClose(p["rotation"], quat_axis_deg([0, 0, 1], 45))
        self.assertClose(p["rotation"], plain["rotation"])
        self.assertClose(p["world"], plain["world"])
        self.assertEqual(p["translation"], plain["translation"])
        self.assertWorld(p)
        # A turn about z alone is a roll alone: Euler and squad (two keys: s = q) are slerp here.
        for m in ("euler", "squad"):
            self.assertClose(method_pose(m, "--keyframes", self.TWO, "--time", "1")["rotation"], p["rotation"])

    def test_nlerp_speed_is_not_constant(self):
        # nlerp from e to (sin a n, cos a), a = 45°: half-angle psi(u) = atan2(u sin a, 1 - u + u cos a),
        # speed 2 psi'(u) / 2 s with psi' = sin a / ((1 - u + u cos a)^2 + u^2 sin^2 a).
        a = math.pi / 4
        for u in (0.1, 0.25, 0.5, 0.9):
            want = math.sin(a) / ((1 - u + u * math.cos(a)) ** 2 + (u * math.sin(a)) ** 2)
            p = method_pose("nlerp", "--keyframes", self.TWO, "--time", repr(2 * u))
            self.assertAlmostEqual(p["angular_speed"], want, delta=1e-5, msg=u)
            self.assertClose(p["rotation"], quat_axis_deg([0, 0, 1], math.degrees(2 * math.atan2(
                u * math.sin(a), 1 - u + u * math.cos(a)))))

    def test_lerp_and_matrix_world_shrink(self):
        # lerp halfway: q = (e + q1)/2 scales by |q|^2 = (1 + cos 45°)/2; the scale there is (1.5, 2, 3).
        p = method_pose("lerp", "--keyframes", self.TWO, "--time", "1")
        k = (1 + math.cos(math.pi / 4)) / 2
        for c, s in enumerate((1.5, 2.0, 3.0)):
            self.assertAlmostEqual(column_length(p["world"], c), s * k, delta=1e-5)
        self.assertClose(p["rotation"], quat_axis_deg([0, 0, 1], 45))  # its nearest rotation
        # matrix halfway: (I + Rz(90°))/2, whose x and y columns have length sqrt(2)/2; z keeps 1.
        p = method_pose("matrix", "--keyframes", self.TWO, "--time", "1")
        for c, s in enumerate((1.5 * math.sqrt(0.5), 2.0 * math.sqrt(0.5), 3.0)):
            self.assertAlmostEqual(column_length(p["world"], c), s, delta=1e-5)
        self.assertClose(p["rotation"], quat_axis_deg([0, 0, 1], 45))
        self.assertEqual(p["world"][12:15], [2.0, 4.0, 1.0])

    def test_skull_slerp_speed_per_segment(self):
        # Segment 0 of skull.json: 30° about y to 45° about (1, 1, 2) in 2 s: 2 acos|q0.q1| / 2 s.
        q0, q1 = quat_axis_deg([0, 1, 0], 30), quat_axis_deg([1, 1, 2], 45)
        want = 2 * math.acos(abs(sum(x * y for x, y in zip(q0, q1)))) / 2
        for p in poses("--method", "slerp", "--time", "0.5", "--time", "1", "--time", "1.5"):
            self.assertAlmostEqual(p["angular_speed"], want, delta=1e-6)

    def test_unknown_method_exits_2_with_the_list(self):
        for m, hint in (("slurp", " (did you mean 'slerp'?)"), ("cubic", ""), ("", "")):
            code, out, err = run("pose", "--method", m, "--time", "0")
            self.assertEqual(code, 2, m)
            self.assertEqual(out, "")
            self.assertIn(f"unknown method '{m}'{hint}; expected one of slerp, nlerp, lerp, euler, matrix, squad",
                          err)
        code, out, _ = run("pose", "--time", "0", "--method")
        self.assertEqual((code, out), (2, ""))


def hermite(p0, m0, p1, m1, d, u):
    h = (2 * u ** 3 - 3 * u ** 2 + 1, u ** 3 - 2 * u ** 2 + u, -2 * u ** 3 + 3 * u ** 2, u ** 3 - u ** 2)
    return [h[0] * a + h[1] * d * b + h[2] * c + h[3] * d * e for a, b, c, e in zip(p0, m0, p1, m1)]


class CubicTest(Helpers):
    """"interpolation": "cubic" (data/cubic.json): Catmull-Rom translation, SQUAD rotation."""

    CUBIC = None

    @classmethod
    def setUpClass(cls):
        cls.CUBIC = os.path.join(DATA, "cubic.json")

    def test_check_accepts_cubic(self):
        code, out, err = run("check", self.CUBIC)
        self.assertEqual(code, 0, err)
        # Three keys say "cubic"; the last says nothing, so it is linear (its own mode is unused).
        self.assertEqual(out, f"{self.CUBIC}: ok: 4 keyframes (1 linear, 3 cubic), 0.00\u20134.00 s, no loop\n")
        self.assertEqual(err, "")

    def test_check_counts_every_mode(self):
        modes = ["step", None, "cubic", "linear", "cubic", "step", None]
        keys = [{"time": i, "translation": [i, 0, 0], "scale": 1, "rotation": {"axis": [0, 1, 0], "degrees": 10 * i}}
                for i in range(len(modes))]
        for k, m in zip(keys, modes):
            if m:
                k["interpolation"] = m
        with tempfile.TemporaryDirectory() as d:
            f = os.path.join(d, "modes.json")
            with open(f, "w") as fh:
                json.dump({"version": 1, "keyframes": keys}, fh)
            code, out, err = run("check", f)
            self.assertEqual(code, 0, err)
            self.assertEqual(out, f"{f}: ok: 7 keyframes (3 linear, 2 step, 2 cubic), 0.00\u20136.00 s, loop\n")
            for k in keys:
                k["interpolation"] = "step"
            with open(f, "w") as fh:
                json.dump({"version": 1, "keyframes": keys}, fh)
            self.assertEqual(run("check", f)[1], f"{f}: ok: 7 keyframes (7 step), 0.00\u20136.00 s, loop\n")

    def test_pose_is_catmull_rom_through_the_keys(self):
        ts = [0.0, 1.0, 3.0, 4.0]
        ps = [[0, 0, 0], [1, 2, 0], [5, 2, -2], [6, 0, 0]]

        def tangent(i):
            a, b = max(i - 1, 0), min(i + 1, 3)
            return [(y - x) / (ts[b] - ts[a]) for x, y in zip(ps[a], ps[b])]

        got = poses("--keyframes", self.CUBIC, *sum((["--time", repr(t)] for t in ts), []))
        self.assertEqual([p["translation"] for p in got], [[float(x) for x in p] for p in ps])
        self.assertClose(got[2]["rotation"], quat_axis_deg([1, 0, 0], 60), 1e-7)
        for i, u in ((0, 0.5), (1, 0.25), (1, 0.5), (2, 0.7)):
            d = ts[i + 1] - ts[i]
            (p,) = poses("--keyframes", self.CUBIC, "--time", repr(ts[i] + u * d))
            self.assertClose(p["translation"], hermite(ps[i], tangent(i), ps[i + 1], tangent(i + 1), d, u), 1e-5)
            self.assertWorld(p)

    def test_method_squad_is_the_files_cubic_and_slerp_is_not(self):
        for t in ("0.4", "1.7", "3.5"):
            (plain,) = poses("--keyframes", self.CUBIC, "--time", t)
            squad = method_pose("squad", "--keyframes", self.CUBIC, "--time", t)
            slerp_ = method_pose("slerp", "--keyframes", self.CUBIC, "--time", t)
            self.assertClose(squad["rotation"], plain["rotation"], 1e-5)
            self.assertEqual(squad["translation"], plain["translation"])
            self.assertGreater(max(abs(a - b) for a, b in zip(slerp_["rotation"], plain["rotation"])), 1e-3)

    def test_bad_cubic_fields_are_refused_with_their_position(self):
        with tempfile.TemporaryDirectory() as d:
            f = os.path.join(d, "k.json")
            with open(f, "w") as fh:
                fh.write('{"version": 1, "keyframes": [\n'
                         '{"time": 0, "interpolation": "Cubic", "translation": [0, 0, 0], "scale": 1,'
                         ' "rotation": {"quaternion": [0, 0, 0, 1]}}]}\n')
            code, out, err = run("check", f)
            self.assertEqual((code, out), (1, ""))
            self.assertEqual(err.splitlines()[0], f"{f}:2:30: keyframes[0].interpolation: unknown interpolation "
                             "'Cubic' (did you mean 'cubic'?); expected 'linear', 'step' or 'cubic'")
            with open(f, "w") as fh:
                fh.write('{"version": 1, "keyframes": [\n'
                         '{"time": 0, "translation": [-8e37, 0, 0], "scale": 1, "rotation": {"quaternion": [0, 0, 0, 1]}},\n'
                         '{"time": 1, "interpolation": "cubic", "translation": [8e37, 0, 0], "scale": 1,'
                         ' "rotation": {"quaternion": [0, 0, 0, 1]}},\n'
                         '{"time": 1.5, "translation": [-8e37, 0, 0], "scale": 1, "rotation": {"quaternion": [0, 0, 0, 1]}}]}\n')
            code, out, err = run("check", f)
            self.assertEqual((code, out), (1, ""))
            self.assertEqual(err.splitlines()[0], f"{f}:3:30: keyframes[1].interpolation: 'cubic': the translation "
                             "tangent from the neighbouring keys (change per second) is too large to interpolate: "
                             "each component times the segment length (0.5 s) must be within \u00b18.5070587e+37")

    def test_export_writes_squad_as_sampled_linear(self):
        with tempfile.TemporaryDirectory() as d:
            out_glb = os.path.join(d, "c.glb")
            code, out, err = run("export", "--keyframes", self.CUBIC, "--out", out_glb)
            self.assertEqual(code, 0, err)
            self.assertIn("(translation CUBICSPLINE, rotation LINEAR sampled from SQUAD, scale CUBICSPLINE;", out)
            # Read back from its extras: the same cubic poses.
            for t in ("0.4", "2.2"):
                (a,) = poses("--keyframes", self.CUBIC, "--time", t)
                (b,) = poses("--keyframes", out_glb, "--time", t)
                self.assertClose(b["translation"], a["translation"], 1e-5)
                self.assertClose(b["rotation"], a["rotation"], 1e-6)


# Luna's GetFinalTransforms, in the book's own row-vector form (p' = p M), as an oracle for
# `pose --model X.m3d`: parsed here from the file, sampled (clamp, lerp, shortest slerp), composed
# toRoot[i] = toParent[i] toRoot[parent], final[i] = offset[i] toRoot[i]. A row-vector matrix M printed
# row by row is the column-major array of the column-vector matrix M^T that pose prints.
def m3d_parse(path):
    with open(path) as f:
        tok = f.read().split()
    i = tok.index("#Bones")
    bones = int(tok[i + 1])
    i = tok.index("BoneOffset0")
    offsets = []
    for b in range(bones):
        vals = [float(x) for x in tok[i + 1:i + 17]]
        offsets.append([vals[r * 4:r * 4 + 4] for r in range(4)])
        i += 17
    parents = [int(tok[tok.index("ParentIndexOfBone%d:" % b) + 1]) for b in range(bones)]
    clips, i = {}, tok.index("AnimationClip")
    while i < len(tok) and tok[i] == "AnimationClip":
        name, i, keys = tok[i + 1], i + 3, []
        for b in range(bones):
            n, i, ks = int(tok[i + 2]), i + 4, []
            for _ in range(n):
                f = [float(x) for x in (tok[i + 1], tok[i + 3], tok[i + 4], tok[i + 5], tok[i + 7], tok[i + 8],
                                        tok[i + 9], tok[i + 11], tok[i + 12], tok[i + 13], tok[i + 14])]
                ks.append((f[0], f[1:4], f[4:7], f[7:11]))
                i += 15
            keys.append(ks)
            i += 1  # }
        clips[name] = keys
        i += 1  # }
    verts, i = [], tok.index("Position:")
    while i < len(tok) and tok[i] == "Position:":
        p = [float(x) for x in tok[i + 1:i + 4]]
        w = [float(x) for x in tok[tok.index("BlendWeights:", i) + 1:tok.index("BlendWeights:", i) + 4]]
        j = [int(x) for x in tok[tok.index("BlendIndices:", i) + 1:tok.index("BlendIndices:", i) + 5]]
        verts.append((p, w + [1 - sum(w)], j))
        i = tok.index("BlendIndices:", i) + 5
    return offsets, parents, clips, verts


def row_mul(a, b):
    return [[sum(a[r][k] * b[k][c] for k in range(4)) for c in range(4)] for r in range(4)]


def m3d_interpolate(keys, t):
    if t <= keys[0][0]:
        return keys[0][1:]
    if t >= keys[-1][0]:
        return keys[-1][1:]
    for k0, k1 in zip(keys, keys[1:]):
        if k0[0] <= t <= k1[0]:
            u = (t - k0[0]) / (k1[0] - k0[0])
            lerp = [a + u * (b - a) for a, b in zip(k0[1], k1[1])]
            sc = [a + u * (b - a) for a, b in zip(k0[2], k1[2])]
            q = k0[3] if u == 0 else slerp(k0[3], k1[3], u) if k0[3] != k1[3] else k0[3]
            return lerp, sc, q


def affine_rows(t, s, q):
    """XMMatrixAffineTransformation(S, 0, Q, T) in row-vector form: S, then the rotation, then T."""
    r = rotation_matrix(q)  # column-vector R; the row-vector matrix is its transpose
    m = [[r[c][row] * s[row] for c in range(3)] + [0] for row in range(3)]
    return m + [list(t) + [1]]


def m3d_final(model, clip, t):
    offsets, parents, clips, _ = model
    to_root = []
    for b, keys in enumerate(clips[clip]):
        to_parent = affine_rows(*m3d_interpolate(keys, t))
        to_root.append(to_parent if b == 0 else row_mul(to_parent, to_root[parents[b]]))
    return to_root, [row_mul(offsets[b], to_root[b]) for b in range(len(offsets))]


def flat(m):
    return [v for row in m for v in row]


class M3dTest(Helpers):
    """pose --model / check on the project's own three-bone .m3d (tests/data/m3d), against Luna's
    formulas evaluated above."""
    FILE = None

    def setUp(self):
        self.FILE = os.path.join(DATA, "..", "..", "data", "m3d", "three_bone.m3d")
        self.model = m3d_parse(self.FILE)

    def test_joints_match_get_final_transforms(self):
        times = [-1, 0, 1e-3, 0.25, 0.5, 0.999, 1, 1.001, 1.5, 2, 2.5]
        args = ["--model", self.FILE, "--keyframes", self.FILE, "--animation", "Take1", "--joints"]
        for t, p in zip(times, poses(*args, *sum((["--time", str(t)] for t in times), []))):
            to_root, final = m3d_final(self.model, "Take1", t)
            self.assertEqual(len(p["joints"]), 3)
            for b, j in enumerate(p["joints"]):
                self.assertEqual(j["name"], "Bone%d" % b)
                self.assertEqual(j["parent"], self.model[1][b])
                self.assertClose(j["world"], flat(to_root[b]), 2e-6)
                self.assertClose(j["skin"], flat(final[b]), 2e-6)
            self.assertClose(p["world"], flat(to_root[0]), 2e-6)  # the line leads with joint 0

    def test_lbs_vertices(self):
        for t in (0.3, 1.7):
            (p,) = poses("--model", self.FILE, "--animation", "Take1", "--vertices", "--time", str(t))
            _, final = m3d_final(self.model, "Take1", t)
            for got, (pos, w, j) in zip(p["vertices"], self.model[3]):
                want = [sum(w[i] * sum((pos + [1])[r] * final[j[i]][r][c] for r in range(4)) for i in range(4))
                        for c in range(3)]
                self.assertClose(got, want, 2e-6)

    def test_dqs_equals_lbs_on_one_rigid_joint_and_differs_on_a_blend(self):
        args = ["--model", self.FILE, "--vertices", "--time", "0.5"]
        (lbs,) = poses(*args, "--skin", "lbs")
        (dqs,) = poses(*args, "--skin", "dqs")
        self.assertClose(dqs["vertices"][3], lbs["vertices"][3], 1e-6)  # bone 1 only, rigid
        # Vertex 1 = half bone 0 (a shift), half bone 1 (a 45 degree turn): LBS cuts the arc, DQS does not.
        self.assertGreater(math.dist(dqs["vertices"][1], lbs["vertices"][1]), 1e-3)

    def test_node_picks_the_leading_joint(self):
        (p,) = poses("--model", self.FILE, "--node", "Bone2", "--time", "0.5")
        to_root, _ = m3d_final(self.model, "Take1", 0.5)
        self.assertClose(p["world"], flat(to_root[2]), 2e-6)
        self.assertClose(p["scale"], [1.25, 1.25, 1.25])
        self.assertNotIn("joints", p)

    def test_check_lists_bones_clips_and_influences(self):
        code, out, err = run("check", self.FILE)
        self.assertEqual(code, 0, err)
        self.assertIn("ok: skinned .m3d, 4 vertices, 2 triangles, 1 material, 3 bones, 2 clips", out)
        self.assertIn("bone 2 'Bone2': parent 1", out)
        self.assertIn("clip 'Take1': 0.00\u20132.00 s, 6 keys", out)
        self.assertIn("influences: 4 vertices, 2 with 1 influence, 2 with 2 influences", out)

    def test_bad_files_and_usage(self):
        with tempfile.TemporaryDirectory() as d:
            bad = os.path.join(d, "bad.m3d")
            with open(self.FILE) as f:
                text = f.read().replace("ParentIndexOfBone2: 1", "ParentIndexOfBone2: 2")
            with open(bad, "w") as f:
                f.write(text)
            for cmd in (["check", bad], ["pose", "--model", bad, "--time", "0"]):
                code, _, err = run(*cmd)
                self.assertEqual(code, 1, cmd)
                self.assertIn("bad.m3d: line 62: ParentIndexOfBone2: 2: expected a parent index in 0..1", err)
        for args in (["--joints", "--time", "0"], ["--model", self.FILE, "--skin", "cubic", "--time", "0"],
                     ["--model", self.FILE, "--keyframes", os.path.join(DATA, "two_keys.json"), "--time", "0"]):
            self.assertEqual(run("pose", *args)[0], 2, args)
        self.assertEqual(run("pose", "--model", self.FILE, "--animation", "Run", "--time", "0")[0], 1)
        # --animation still needs a file that has animations to choose from (the JSON default has one).
        self.assertEqual(run("pose", "--animation", "x", "--time", "0")[0], 2)


class CheckTest(Helpers):
    def test_skull_ok(self):
        code, out, err = run("check", SKULL)
        self.assertEqual(code, 0, err)
        self.assertEqual(out, f"{SKULL}: ok: 5 keyframes, 0.00\u20138.00 s, loop\n")
        self.assertEqual(err, "")

    def test_warnings_still_ok(self):
        f = os.path.join(DATA, "warn.json")
        code, out, err = run("check", f)
        self.assertEqual(code, 0, err)
        self.assertEqual(out, f"{f}: ok: 1 keyframe, 0.50\u20130.50 s, loop, 1 warning\n")
        self.assertEqual(err, f"{f}:2:82: warning: keyframes[0].rotation.quaternion: has length 1.0005, "
                              "not 1; normalized\n")

    def test_all_errors_reported(self):
        f = os.path.join(DATA, "bad.json")
        code, out, err = run("check", f)
        self.assertEqual(code, 1)
        self.assertEqual(out, "")
        self.assertEqual(err.splitlines(), [
            f"{f}:5:17: keyframes[1].tranlsation: unknown field (did you mean 'translation'?)",
            f"{f}:5:5: keyframes[1]: missing required field 'translation'",
            f"{f}:6:14: keyframes[2].time: must be greater than keyframes[1].time (4 <= 4)",
            f"{f}:6:52: keyframes[2].scale: must be greater than 0 (got -1)",
            f"{f}: 4 errors",
        ])

    def test_syntax_error_and_missing_file(self):
        with tempfile.TemporaryDirectory() as d:
            f = os.path.join(d, "broken.json")
            with open(f, "w") as fh:
                fh.write('{"version": 1,\n "keyframes": [1, 2,]}\n')
            code, _, err = run("check", f)
            self.assertEqual(code, 1)
            self.assertEqual(err.splitlines()[0], f"{f}:2:21: trailing comma before ']'")
        code, _, err = run("check", "/nonexistent/k.json")
        self.assertEqual(code, 1)
        self.assertEqual(err.splitlines()[0], "/nonexistent/k.json: cannot open: No such file or directory")

    def test_usage_errors_exit_2(self):
        self.assertEqual(run("check")[0], 2)
        self.assertEqual(run("check", SKULL, "--bogus")[0], 2)

    def test_several_files_exit_1_if_any_fails(self):
        bad = os.path.join(DATA, "bad.json")
        code, out, err = run("check", SKULL, bad, SKULL)
        self.assertEqual(code, 1)
        self.assertEqual(out, f"{SKULL}: ok: 5 keyframes, 0.00\u20138.00 s, loop\n" * 2)
        self.assertIn(f"{bad}: 4 errors", err)
        code, out, _ = run("check", SKULL, SKULL)
        self.assertEqual((code, out.count(": ok: ")), (0, 2))

    def test_stdin(self):
        with open(SKULL) as f:
            p = subprocess.run([QS, "check", "-"], stdin=f, capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(p.stdout, "<stdin>: ok: 5 keyframes, 0.00\u20138.00 s, loop\n")
        p = subprocess.run([QS, "check", "-"], input='{"version": 1, "keyframes": []', capture_output=True,
                           text=True, timeout=60)
        self.assertEqual(p.returncode, 1)
        self.assertTrue(p.stderr.startswith("<stdin>:1:"), p.stderr)


def unwritable_folder(parent):
    """A folder in which this user cannot create a file: a mode 0555 folder in `parent`, or for root (who
    may write into those) /sys, where root cannot either. None when neither works here."""
    if os.geteuid() != 0:
        ro = os.path.join(parent, "ro")
        os.mkdir(ro, 0o555)
        return ro
    try:
        os.close(os.open("/sys/quatskull-probe", os.O_CREAT | os.O_EXCL | os.O_WRONLY))
        os.unlink("/sys/quatskull-probe")
        return None
    except OSError:
        return "/sys"


class GeneralTest(Helpers):
    def test_help_and_version_exit_0(self):
        for args in (["--help"], ["pose", "--help"], ["check", "--help"], ["--version"]):
            code, out, _ = run(*args)
            self.assertEqual(code, 0, args)
            self.assertNotEqual(out, "", args)
        self.assertIn("clamped", run("pose", "--help")[1])

    def test_numeric_options_refuse_nan_and_inf_in_words(self):
        """Every numeric option, on every command: exit 2 before anything runs, and a sentence that names
        the option, what it expects and what it got (no DBL_MAX printed in 309 digits)."""
        options = [([], "--time"), ([], "--quit-after"), ([], "--frames"), ([], "--device"), ([], "--msaa"),
                   (["render"], "--time"), (["render"], "--fps"), (["render"], "--device"),
                   (["render"], "--msaa"),
                   (["bench"], "--frames"), (["bench"], "--warmup"), (["bench"], "--rounds"),
                   (["bench"], "--device"),
                   (["pose"], "--time")]
        for command, option in options:
            for value in ("nan", "inf", "-inf", "1e999"):
                code, out, err = run(*command, option, value)
                what = (command, option, value)
                self.assertEqual(code, 2, what)
                self.assertEqual(out, "", what)
                self.assertRegex(err, f"{'--quit-after' if option == '--frames' and not command else option}"
                                      ": expected a ", what)
                self.assertIn(f", got '{value}'", err, what)
                self.assertNotRegex(err, r"[0-9]{20}", what)
        self.assertIn("--fps: expected a finite number from 1 to 10000, got 'nan'",
                      run("render", "--fps", "nan")[2])
        self.assertIn("--device: expected a whole number >= 0, got '-1'", run("--device", "-1")[2])
        err = run("pose", "--time", "1e40")[2]
        self.assertIn("--time: expected a finite number of magnitude at most 3.40282e+38, got '1e40' "
                      "(out of range)", err)

    def test_usage_names_the_program_not_its_path(self):
        code, _, err = run("pose", "--bogus")
        self.assertEqual(code, 2)
        self.assertNotIn(QS, err)
        _, out, _ = run("--help")
        self.assertTrue(out.splitlines()[0].startswith("quatskull -"), out.splitlines()[0])
        self.assertIn("Usage: quatskull ", out)
        self.assertNotIn(QS, out)
        self.assertIn("--quit-after", out)

    def test_options_before_a_subcommand_are_a_usage_error(self):
        code, out, err = run("--size", "640x480", "render", "--time", "0", "--out", "/tmp/never.png")
        self.assertEqual(code, 2)
        self.assertEqual(out, "")
        self.assertIn("--size was given before 'render'", err)
        self.assertIn("quatskull render --size", err)
        self.assertFalse(os.path.exists("/tmp/never.png"))

    def test_misspelt_commands_and_options_suggest_the_nearest(self):
        with tempfile.TemporaryDirectory() as d:
            png = os.path.join(d, "a.png")
            cases = [
                (["rendr", "--time", "1", "--out", png], "quatskull: unknown command 'rendr' (did you mean 'render'?)"),
                (["render", "--tme", "2"], "quatskull render: unknown option '--tme' (did you mean '--time'?)"),
                (["render", "--tme=2"], "quatskull render: unknown option '--tme' (did you mean '--time'?)"),
                (["pose", "--tim", "1"], "quatskull pose: unknown option '--tim' (did you mean '--time'?)"),
                (["--scrennshot", png], "quatskull: unknown option '--scrennshot' (did you mean '--screenshot'?)"),
                (["render", "--out", png, "--bogus"], "quatskull render: unknown option '--bogus'\n"),
                (["frobnicate"], "quatskull: unknown command 'frobnicate'; the commands are render, pose, check, "
                                 "bench, export (or none, for the window)"),
                (["render", "--out", png, "5", "6"],
                 "quatskull render: the following arguments were not expected: 5 6\n"),
                (["pose", "5"], "--time is required\n"),  # a stray value does not explain a missing option
            ]
            for args, words in cases:
                code, out, err = run(*args)
                self.assertEqual(code, 2, (args, err))
                self.assertEqual(out, "", args)
                self.assertIn(words, err, args)
                self.assertIn("Run with --help for more information.", err, args)
                self.assertNotIn("did you mean", err.replace(words, ""), args)  # one suggestion, where given
            self.assertEqual(os.listdir(d), [])

    def test_size_out_of_range_names_the_limits(self):
        for size in ("20000x20000", "0x0", "8193x600", "800x0", "99999999x2"):
            code, _, err = run("render", "--size", size, "--out", "/tmp/never.png")
            self.assertEqual(code, 2, (size, err))
            self.assertIn(f"--size: each side must be 1 to 8192 pixels (and even for an .mp4 or .webm video), "
                          f"got '{size}'", err)
        for size in ("800", "800X600", "x600", "-800x600"):
            code, _, err = run("render", "--size", size, "--out", "/tmp/never.png")
            self.assertEqual(code, 2, (size, err))
            self.assertIn(f"--size: expected WxH, e.g. 800x600, got '{size}'", err)
        self.assertFalse(os.path.exists("/tmp/never.png"))

    def test_outputs_that_cannot_be_created_fail_before_any_frame(self):
        """Without a Vulkan driver and without a display, so that a check made after opening the device
        would exit 3 and the window's after opening its window 4: exit 1 with the sentence shows that it
        comes first, before any frame, and that nothing is left behind."""
        env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
        env.update(VK_DRIVER_FILES="/nonexistent/icd.json", VK_ICD_FILENAMES="/nonexistent/icd.json")
        with tempfile.TemporaryDirectory() as d:
            ro = unwritable_folder(d)
            if ro is None:
                self.skipTest("no folder here refuses this user a new file")
            a_file, missing = os.path.join(d, "file"), os.path.join(d, "missing")
            open(a_file, "w").close()
            not_writable = f"the folder {ro} is not writable ("
            does_not_exist = f"the folder {missing} does not exist"
            cases = [
                (["render", "--frames", "0:480:1", "--out", f"{ro}/v.mp4"], f"--out {ro}/v.mp4: {not_writable}"),
                (["render", "--frames", "0:480:1", "--out", f"{missing}/v.mp4"],
                 f"--out {missing}/v.mp4: {does_not_exist}; create it first (mkdir -p {missing})"),
                (["render", "--frames", "0:4:1", "--out", f"{ro}/seq"], f"--out {ro}/seq: {not_writable}"),
                (["render", "--frames", "0:4:1", "--out", f"{ro}/new/seq"], f"--out {ro}/new/seq: {not_writable}"),
                (["render", "--frames", "0:4:1", "--out", f"{a_file}/seq"],
                 f"--out {a_file}/seq: the folder {a_file} does not exist ({a_file} is not a folder)"),
                (["render", "--time", "0", "--out", f"{ro}/x.png"], f"--out {ro}/x.png: {not_writable}"),
                (["render", "--time", "0", "--out", f"{missing}/x.png"], f"--out {missing}/x.png: {does_not_exist}"),
                (["render", "--frames", "0:4:1", "--contact-sheet", f"{ro}/s.png"],
                 f"--contact-sheet {ro}/s.png: {not_writable}"),
                (["--screenshot", f"{missing}/x.png", "--frames", "3"],
                 f"quatskull: --screenshot {missing}/x.png: {does_not_exist}"),
                (["--screenshot-with-overlay", f"{ro}/x.png"],
                 f"quatskull: --screenshot-with-overlay {ro}/x.png: {not_writable}"),
                (["--report", f"{a_file}/r.json"],
                 f"quatskull: --report {a_file}/r.json: the folder {a_file} does not exist"),
            ]
            for args, words in cases:
                p = subprocess.run([QS, *args], capture_output=True, text=True, env=env, timeout=60)
                self.assertEqual(p.returncode, 1, (args, p.stderr))
                self.assertIn(words, p.stderr, args)
                self.assertEqual(p.stdout, "", args)
            self.assertEqual(sorted(os.listdir(d)), sorted(["file"] + (["ro"] if ro.startswith(d) else [])))
            if ro.startswith(d):
                self.assertEqual(os.listdir(ro), [])
                os.chmod(ro, 0o755)

    def test_render_out_mistakes_say_what_to_give(self):
        with tempfile.TemporaryDirectory() as d:
            # A name of the wrong kind is a usage error (2); a path that does not suit the disk, bad input (1).
            cases = [
                (["--frames", "0:2:1", "--out", os.path.join(d, "seq.png")], "give a directory name", 2),
                (["--time", "0", "--out", os.path.join(d, "x.jpg")], "ending in .png", 2),
                (["--time", "0", "--out", d], "for one frame give a file name", 1),
                (["--time", "0", "--out", os.path.join(d, "no", "such", "x.png")], "does not exist; create it", 1),
            ]
            for args, words, want in cases:
                code, out, err = run("render", *args)
                self.assertEqual(code, want, (args, err))
                self.assertIn(words, err, args)
            self.assertEqual(os.listdir(d), [])  # nothing created, not even a directory named seq.png


class RenderTest(Helpers):
    """`render` as CI runs it: no TTY, frame-numbered files, a progress and a summary line (lavapipe)."""

    def render(self, *args, stdin=subprocess.DEVNULL):
        p = subprocess.run([QS, "render", "--size", "64x48", *args], stdin=stdin, capture_output=True,
                           text=True, timeout=120)
        return p.returncode, p.stdout, p.stderr

    def test_sequence_creates_its_missing_folders(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "new", "deeper")
            code, _, err = self.render("--frames", "0:2:1", "--out", out)
            self.assertEqual(code, 0, err)
            self.assertEqual(sorted(os.listdir(out)), ["frame_0000.png", "frame_0001.png"])
            self.assertEqual(os.listdir(d), ["new"])  # and no probe file left where it was tried

    def test_sequence_without_tty_logs_progress_and_summary(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "frames")
            with open(os.path.join(d, "log"), "w") as log:
                p = subprocess.run([QS, "render", "--frames", "0:12:1", "--size", "64x48", "--out", out],
                                   stdin=subprocess.DEVNULL, stderr=log, stdout=subprocess.DEVNULL, timeout=120)
            self.assertEqual(p.returncode, 0)
            with open(os.path.join(d, "log")) as log:
                lines = log.read().splitlines()
            self.assertRegex(lines[-1], r"^wrote 12 frames \(64x48\) to " + re.escape(out) + r" in [0-9]+\.[0-9] s$")
            progress = [l for l in lines if l.startswith("rendered ")]
            self.assertGreaterEqual(len(progress), 5, lines)  # every 10 %: 2/12, 3/12, ... at least
            self.assertIn("rendered 6/12 frames (50 %)", progress)
            self.assertEqual(sorted(os.listdir(out)), [f"frame_{i:04d}.png" for i in range(12)])

    def test_files_are_numbered_by_frame_and_stale_ones_reported(self):
        with tempfile.TemporaryDirectory() as d:
            code, _, err = self.render("--frames", "0:4:1", "--out", d)
            self.assertEqual(code, 0, err)
            code, _, err = self.render("-k", SKULL, "--frames", "120:122:1", "--out", d)
            self.assertEqual(code, 0, err)
            self.assertEqual(sorted(os.listdir(d)), ["frame_0000.png", "frame_0001.png", "frame_0002.png",
                                                     "frame_0003.png", "frame_0120.png", "frame_0121.png"])
            self.assertIn(f"warning: {d} already holds 4 frame_*.png files outside this range "
                          "(e.g. frame_0000.png)", err)
            self.assertIn("--clean", err)
            code, _, err = self.render("--frames", "120:124:2", "--clean", "--out", d)
            self.assertEqual(code, 0, err)
            self.assertEqual(sorted(os.listdir(d)), ["frame_0120.png", "frame_0122.png"])
            self.assertIn("removed 5 old frame_*.png files", err)
            self.assertRegex(err.splitlines()[-1], r"^wrote 2 frames \(64x48\) to ")

    def test_single_frame_with_short_options(self):
        with tempfile.TemporaryDirectory() as d:
            f = os.path.join(d, "one.png")
            code, _, err = self.render("-t", "2", "-k", SKULL, "-o", f)
            self.assertEqual(code, 0, err)
            self.assertTrue(os.path.getsize(f) > 0)
            self.assertRegex(err, r"wrote 1 frame \(64x48\) to " + re.escape(f) + r" in ")

    def test_no_such_device_is_a_usage_error(self):
        code, _, err = self.render("--device", "5", "--time", "0", "--out", "/tmp/qs-never.png")
        self.assertEqual(code, 2, err)
        self.assertIn("there is no Vulkan device 5", err)
        self.assertIn("--list-devices", err)

    def render_to(self, out):
        """`render --out OUT` of a small frame on lavapipe; returns the process (stdout as bytes)."""
        lvp = "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
        if not os.path.exists(lvp):
            self.skipTest("lavapipe is not installed")
        env = dict(os.environ, VK_DRIVER_FILES=lvp, VK_ICD_FILENAMES=lvp)
        return subprocess.run([QS, "render", "--time", "1", "--size", "32x24", "--out", out],
                              env=env, capture_output=True, timeout=120)

    def test_render_out_keeps_links_fifos_and_streams_to_stdout(self):
        """Issue 11: the output path is written through what it is, never replaced by a plain file."""
        png = b"\x89PNG\r\n\x1a\n"
        with tempfile.TemporaryDirectory() as d:
            real, link = os.path.join(d, "real.png"), os.path.join(d, "link.png")
            with open(real, "wb") as f:
                f.write(b"old")
            os.symlink("real.png", link)
            p = self.render_to(link)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertTrue(os.path.islink(link))
            with open(real, "rb") as f:
                self.assertEqual(f.read(8), png)
            self.assertEqual(sorted(os.listdir(d)), ["link.png", "real.png"])  # no temporary left

            fifo = os.path.join(d, "pipe.png")
            os.mkfifo(fifo)
            got = []
            reader = threading.Thread(target=lambda: got.append(open(fifo, "rb").read()))
            reader.start()
            p = self.render_to(fifo)
            reader.join(timeout=120)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertTrue(stat.S_ISFIFO(os.stat(fifo).st_mode))
            self.assertEqual(got[0][:8], png)

        p = self.render_to("/dev/stdout")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(p.stdout[:8], png)
        self.assertTrue(p.stdout.endswith(b"IEND\xaeB`\x82"))

    def test_render_out_directory_is_refused(self):
        with tempfile.TemporaryDirectory() as d:
            p = self.render_to(d)
            self.assertEqual(p.returncode, 1, p.stderr)
            self.assertIn(b"is a directory", p.stderr)


if __name__ == "__main__":
    QS, DATA, SKULL = sys.argv[1:4]
    unittest.main(argv=[sys.argv[0], "-v", *sys.argv[4:]])

#!/usr/bin/env python3
"""Writes the bad-rig corpus (tests/gltf/bad/*.gltf): one small skinned glTF (two joints, a triangle,
an animation) spoiled one way per file, and expected.txt: each file with the words its refusal must
contain. cli_gltf_test.py's SkinBadInputTest runs `quatskull check --animation all FILE` on each
(exit 1, the message on stderr); the skin fuzz target replays them. Rerun after changing a case:
  tests/gltf/bad/make_bad.py tests/gltf/bad
"""
import base64
import copy
import json
import math
import pathlib
import struct
import sys

IDENTITY = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]


def pack(fmt, values):
    return struct.pack("<" + fmt * len(values), *values)


def base(weights=None, joints=None, ibm=None, positions=None):
    """The good file, with optional replacement data (lists of numbers)."""
    positions = positions or [0, 0, 0, 1, 0, 0, 0, 1, 0]
    joints = joints or [0, 1, 0, 0] * 3
    weights = weights or [0.5, 0.5, 0, 0] * 3
    ibm = ibm or IDENTITY * 2
    parts = [pack("f", positions), pack("B", joints), pack("f", weights), pack("f", ibm), pack("f", [0, 1]),
             pack("f", [0, 0, 0, 1, 0, 0.7071068, 0, 0.7071068])]
    views, offset = [], 0
    for p in parts:
        views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(p)})
        offset += len(p)
    data = b"".join(parts)
    return {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0, 2]}],
        "nodes": [{"name": "root", "children": [1]}, {"name": "bone", "translation": [0, 1, 0]},
                  {"name": "mesh", "mesh": 0, "skin": 0}],
        "skins": [{"joints": [0, 1], "inverseBindMatrices": 3}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "JOINTS_0": 1, "WEIGHTS_0": 2}}]}],
        "animations": [{"name": "bend", "channels": [{"sampler": 0, "target": {"node": 1, "path": "rotation"}}],
                        "samplers": [{"input": 4, "output": 5}]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(positions) // 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5121, "count": len(joints) // 4, "type": "VEC4"},
            {"bufferView": 2, "componentType": 5126, "count": len(weights) // 4, "type": "VEC4"},
            {"bufferView": 3, "componentType": 5126, "count": len(ibm) // 16, "type": "MAT4"},
            {"bufferView": 4, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0], "max": [1]},
            {"bufferView": 5, "componentType": 5126, "count": 2, "type": "VEC4"}],
        "bufferViews": views,
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
    }


def edit(f, **kw):
    g = base(**kw)
    f(g)
    return g


def many_primitives():
    """20 primitives over one 999-vertex buffer view: a small file, 20× the vertices to allocate. Each
    element's 16 bytes are the floats 1, 0, 0, 0: position (1, 0, 0), weights (1, 0, 0, 0) and joints
    (0, 0, 128, 63) whose last two have no weight, so only the memory limit refuses it."""
    g = base()
    n = 999
    data = pack("f", [1, 0, 0, 0] * n)
    g["buffers"].append({"byteLength": len(data),
                         "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()})
    g["bufferViews"].append({"buffer": 1, "byteLength": len(data), "byteStride": 16})
    g["accessors"] += [{"bufferView": 6, "componentType": 5126, "count": n, "type": "VEC3"},
                       {"bufferView": 6, "componentType": 5121, "count": n, "type": "VEC4"},
                       {"bufferView": 6, "componentType": 5126, "count": n, "type": "VEC4"}]
    g["meshes"][0]["primitives"] = [{"attributes": {"POSITION": 6, "JOINTS_0": 7, "WEIGHTS_0": 8}}] * 20
    return g


def second_set(joints1, weights1, drop=None):
    """The good file with a JOINTS_1 / WEIGHTS_1 pair (more than 4 influences); `drop` leaves one out."""
    def f(g):
        data = pack("B", joints1) + pack("f", weights1)
        g["buffers"].append({"byteLength": len(data),
                             "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()})
        g["bufferViews"] += [{"buffer": 1, "byteLength": len(joints1)},
                             {"buffer": 1, "byteOffset": len(joints1), "byteLength": 4 * len(weights1)}]
        g["accessors"] += [{"bufferView": 6, "componentType": 5121, "count": 3, "type": "VEC4"},
                           {"bufferView": 7, "componentType": 5126, "count": 3, "type": "VEC4"}]
        attributes = g["meshes"][0]["primitives"][0]["attributes"]
        attributes.update({"JOINTS_1": 6, "WEIGHTS_1": 7})
        if drop:
            attributes.pop(drop)
    return f


def set_(path, value):
    def f(g):
        obj = g
        for k in path[:-1]:
            obj = obj[k]
        obj[path[-1]] = value
    return f


CASES = {
    "cycle": (set_(["nodes", 1, "children"], [0]), "node 0 'root' is its own ancestor"),
    "two_parents": (set_(["nodes", 2, "children"], [1]), "nodes[2].children[0]: node 1 'bone' already has a parent (node 0)"),
    "root_is_child": (set_(["scenes", 0, "nodes"], [0, 1, 2]), "scenes[0].nodes[1]: node 1 'bone' is a child of node 0"),
    "joint_outside_skin": ({"joints": [0, 7, 0, 0] * 3}, "meshes[0].primitives[0] vertex 0 JOINTS_0[1]: joint 7 (weight 0.5) is not in the skin (2 joints)"),
    "negative_weight": ({"weights": [1.5, -0.5, 0, 0] * 3}, "vertex 0 WEIGHTS_0[1]: -0.5 is negative"),
    "nan_weight": ({"weights": [float("nan"), 1, 0, 0] * 3}, "vertex 0 WEIGHTS_0[0]: is not finite"),
    "zero_weights": ({"weights": [0, 0, 0, 0] * 3}, "vertex 0 WEIGHTS_0: the weights sum to 0"),
    "ibm_count": ({"ibm": IDENTITY}, "skins[0].inverseBindMatrices: accessor 3 has 1 matrices, expected 2 (one per joint)"),
    "ibm_singular": ({"ibm": IDENTITY + [0] * 16}, "skins[0].inverseBindMatrices[1]: is not invertible (determinant 0)"),
    "ibm_type": (set_(["accessors", 3, "type"], "MAT3"), "skins[0].inverseBindMatrices: accessor 3 has type MAT3, expected MAT4"),
    "skin_too_big": (set_(["skins", 0, "joints"], [0, 1] * 513), "skins[0].joints: has 1026 joints, expected 1 to 1024"),
    "skin_empty": (set_(["skins", 0, "joints"], []), "skins[0].joints: has 0 joints, expected 1 to 1024"),
    "joint_not_in_scene": (lambda g: (g["nodes"].append({"name": "loose"}), g["skins"][0]["joints"].append(3)),
                           "skins[0].joints[2]: node 3 is not in the scene"),
    "joints_signed": (set_(["accessors", 1, "componentType"], 5120), "JOINTS_0: accessor 1 has BYTE (5120), expected UNSIGNED_BYTE (5121) or UNSIGNED_SHORT (5123)"),
    "weights_count": (set_(["accessors", 2, "count"], 2), "meshes[0].primitives[0] WEIGHTS_0: has 2 elements, expected 3 (one per POSITION)"),
    "no_weights": (lambda g: g["meshes"][0]["primitives"][0]["attributes"].pop("WEIGHTS_0"), "meshes[0].primitives[0]: has no WEIGHTS_0 attribute"),
    "count_lie": (set_(["accessors", 0, "count"], 1000000), "POSITION: accessor 0 (1000000 elements) reaches past the end of its bufferView"),
    "shear_matrix": (set_(["nodes", 0, "matrix"], [1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]), "nodes[0].matrix: has shear"),
    "zero_scale": (set_(["nodes", 0, "scale"], [1, 0, 1]), "nodes[0].scale: has a component that is 0"),
    "joint1_outside_skin": (second_set([0, 0, 0, 0, 7, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0.25, 0, 0, 0, 0, 0, 0, 0]),
                            "meshes[0].primitives[0] vertex 1 JOINTS_1[0]: joint 7 (weight 0.25) is not in the skin (2 joints)"),
    "negative_weight1": (second_set([1] * 12, [0, -0.5, 0, 0] * 3), "vertex 0 WEIGHTS_1[1]: -0.5 is negative"),
    "no_weights1": (second_set([1] * 12, [0.1] * 12, drop="WEIGHTS_1"), "meshes[0].primitives[0]: has no WEIGHTS_1 attribute"),
    "two_animations_one_node": (lambda g: g["animations"].append(copy.deepcopy(g["animations"][0])),
                                "animation 1 'bend': channel 0 (node 1 'bone'): animation 0 animates this node too"),
}


def main():
    out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent)
    expected = []
    for name, (change, words) in CASES.items():
        g = edit(change) if callable(change) else base(**change)
        (out / f"{name}.gltf").write_text(json.dumps(g, separators=(",", ":")) + "\n")
        expected.append(f"{name}.gltf\t{words}")
    (out / "many_primitives.gltf").write_text(json.dumps(many_primitives(), separators=(",", ":")) + "\n")
    expected.append("many_primitives.gltf\tvertices: 999 elements would need more memory than a file of this size may take")
    (out / "expected.txt").write_text("\n".join(expected) + "\n")


main()

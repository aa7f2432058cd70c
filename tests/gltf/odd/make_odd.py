#!/usr/bin/env python3
"""Writes the odd-but-valid rig corpus (tests/gltf/odd/*.gltf), hand-made, nothing exported:
  six_influences.gltf: a triangle on a six-joint skin (a root and five children) whose vertices use
    JOINTS_1/WEIGHTS_1 too. Vertex 0 has six influences above 0 (0.3, 0.25, 0.2, 0.1 | 0.1, 0.05): the
    importer keeps the four largest (the first set's 0.1 before the second's) and drops 0.1 and 0.05;
    vertex 1 has one influence; vertex 2 has three, two of them in the second set (0.1 | 0.5, 0.4).
tests/assets/gltf_skin_test.cpp reads it. Rerun after changing a case:
  tests/gltf/odd/make_odd.py tests/gltf/odd
"""
import base64
import json
import pathlib
import struct
import sys


def pack(fmt, values):
    return struct.pack("<" + fmt * len(values), *values)


def six_influences():
    positions = [0, 0, 0, 1, 0, 0, 0, 1, 0]
    joints0 = [0, 1, 2, 3, 1, 0, 0, 0, 5, 0, 0, 0]
    weights0 = [0.3, 0.25, 0.2, 0.1, 1, 0, 0, 0, 0.1, 0, 0, 0]
    joints1 = [4, 5, 0, 0, 0, 0, 0, 0, 2, 3, 0, 0]
    weights1 = [0.1, 0.05, 0, 0, 0, 0, 0, 0, 0.5, 0.4, 0, 0]
    parts = [pack("f", positions), pack("B", joints0), pack("f", weights0), pack("B", joints1),
             pack("f", weights1)]
    views, offset = [], 0
    for p in parts:
        views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(p)})
        offset += len(p)
    data = b"".join(parts)
    children = [{"name": f"bone{k}", "translation": [0, k, 0]} for k in range(1, 6)]
    return {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0, 6]}],
        "nodes": [{"name": "root", "children": [1, 2, 3, 4, 5]}] + children + [{"name": "mesh", "mesh": 0, "skin": 0}],
        "skins": [{"joints": [0, 1, 2, 3, 4, 5]}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "JOINTS_0": 1, "WEIGHTS_0": 2,
                                                   "JOINTS_1": 3, "WEIGHTS_1": 4}}]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5121, "count": 3, "type": "VEC4"},
            {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC4"},
            {"bufferView": 3, "componentType": 5121, "count": 3, "type": "VEC4"},
            {"bufferView": 4, "componentType": 5126, "count": 3, "type": "VEC4"}],
        "bufferViews": views,
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
    }


def main():
    out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent)
    (out / "six_influences.gltf").write_text(json.dumps(six_influences(), separators=(",", ":")) + "\n")


main()

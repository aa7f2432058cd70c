#!/usr/bin/env python3
"""Writes the fuzz targets' seed corpora (tests/fuzz/corpus/<target>/seed_*) and dictionaries.

Run from anywhere: python3 tests/fuzz/make_corpus.py [QUATSKULL]. Seeds are small, valid or nearly
valid inputs that reach deep into each parser; issue11_* are the hostile inputs of issue 11's review
(each crashed, hung or over-allocated before its fix). Files named crash_* are inputs a fuzzer crashed
on, copied in by hand as regression tests; this script never touches them. The gltf_anim corpus also
holds export_*.glb: `quatskull export`s of small keyframes files (a triangle mesh, so they stay small),
rewritten only when the path of a built quatskull is given, and kept otherwise.
"""
import json
import os
import struct
import subprocess
import sys
import tempfile
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def write(target, name, data):
    d = os.path.join(HERE, "corpus", target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "seed_" + name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def write_issue(target, name, data):
    with open(os.path.join(HERE, "corpus", target, "issue11_" + name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def clear_generated():
    corpus = os.path.join(HERE, "corpus")
    for target in os.listdir(corpus) if os.path.isdir(corpus) else []:
        d = os.path.join(corpus, target)
        for f in os.listdir(d):
            if f.startswith("seed_") or f.startswith("issue11_"):
                os.remove(os.path.join(d, f))


def key(t, tr=(0, 0, 0), scale=1, rot=None, interp=None):
    k = {"time": t, "translation": list(tr), "scale": scale,
         "rotation": rot or {"quaternion": [0, 0, 0, 1]}}
    if interp:
        k["interpolation"] = interp
    return k


def keyframes_seeds():
    with open(os.path.join(ROOT, "assets/animations/skull.json"), "rb") as f:
        write("keyframes", "skull.json", f.read())
    for name in ("two_keys.json", "warn.json", "bad.json"):
        with open(os.path.join(ROOT, "tests/cli/data", name), "rb") as f:
            write("keyframes", name, f.read())
    doc = {"version": 1, "loop": False, "keyframes": [
        key(0, (1, 2, 3), [1, 2, 4]),
        key(0.5, (-8.5e37, 0, 8.5e37), 0.25, {"axis": [1, 1, 0], "degrees": 90}, "step"),
        key(2, (0, 0, 0), 3, {"quaternion": [0, 0.7071068, 0, 0.7071068]})]}
    write("keyframes", "mixed.json", json.dumps(doc, indent=1))
    write("keyframes", "one.json", json.dumps({"version": 1, "keyframes": [key(0)]}))
    write("keyframes", "errors.json", '{"version": 1, "lop": true, "keyframes": [{"time": -1, "scale": 0,'
          ' "rotation": {"quaternion": [0, 0, 0, 2]}, "interpolation": "lineer"}]}')


def json_seeds():
    write("json", "values.json", '{"a": [1, -2.5e1, true, false, null, "x\\n\\u00e9\\ud83d\\ude00"], "b": {}}')
    write("json", "numbers.json", "[0, -0, 1e308, 1e309, 2e-324, 18446744073709551616, 0.1e-1]")
    write("json", "strings.json", '["\\"\\\\\\/\\b\\f\\n\\r\\t", "\xc3\xa9\xe2\x82\xac\xf0\x9f\x98\x80", ""]')
    write("json", "deep.json", "[" * 64 + "]" * 64)
    write("json", "dupes.json", '{"a": 1, "a": [2], "\\u0061": {"b": null}}')
    write("json", "bom.json", "\xef\xbb\xbf {\n\t\"k\" : [ ]\r\n}")


OBJ_TRI = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"


def obj_seeds():
    write("obj", "triangle.obj", OBJ_TRI + "f 1 2 3\n")
    write("obj", "quad.obj", "o quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
          "vn 0 0 1\nf 1/1/1 2/2/1 3/3/1 4/4/1\n")
    write("obj", "negative.obj", OBJ_TRI + "f -3 -2 -1\ng g1\nv 0 0 1\nf 1 2 -1\n")
    write("obj", "materials.obj", "mtllib m.mtl\nusemtl red\n" + OBJ_TRI + "s 1\nf 1//1 2//1 3//1\nvn 0 0 1\n")
    write("obj", "unused.obj", OBJ_TRI + "vw 0 1 0.5\nt crease 2/1/0 1 2 0.5\nl 1 2\np 3\nvp 0.5\nf 1 2 3\n")
    write("obj", "badnormals.obj", OBJ_TRI + "vn 0 0 0\nvn 0 0 1\nvn 1e999 0 0\nf 1//1 2//2 3//3\r\n")
    write("obj", "polygon.obj", "v 0 0 0\nv 2 0 0\nv 3 1 0\nv 2 2 0\nv 0 2 0\nv -1 1 0\nf 1 2 3 4 5 6\n")


def gltf_doc(bin_bytes, uri, rest):
    buf = {"byteLength": len(bin_bytes)}
    if uri == "data":
        import base64
        buf["uri"] = "data:application/octet-stream;base64," + base64.b64encode(bin_bytes).decode()
    elif uri:
        buf["uri"] = uri
    doc = {"asset": {"version": "2.0"}, "buffers": [buf]}
    doc.update(rest)
    return doc


def triangle_model():
    pos = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    nrm = struct.pack("<9f", 0, 0, 1, 0, 0, 1, 0, 0, 1)
    uv = struct.pack("<6H", 0, 0, 65535, 0, 0, 65535)
    idx = struct.pack("<3H", 0, 1, 2) + b"\0\0"
    bin_bytes = pos + nrm + uv + b"\0\0\0\0" + idx
    views = [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
             {"buffer": 0, "byteOffset": 36, "byteLength": 36},
             {"buffer": 0, "byteOffset": 72, "byteLength": 12},
             {"buffer": 0, "byteOffset": 88, "byteLength": 6}]
    accessors = [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                  "min": [0, 0, 0], "max": [1, 1, 0]},
                 {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
                 {"bufferView": 2, "componentType": 5123, "count": 3, "type": "VEC2", "normalized": True},
                 {"bufferView": 3, "componentType": 5123, "count": 3, "type": "SCALAR"}]
    rest = {"bufferViews": views, "accessors": accessors,
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                                        "indices": 3, "mode": 4}]}],
            "nodes": [{"rotation": [0, 0.7071068, 0, 0.7071068], "children": [1], "extras": {"a": [[1], {}]}},
                      {"mesh": 0, "translation": [0, 0, 5], "scale": [-2, 1, 1]}],
            "scenes": [{"nodes": [0]}], "scene": 0}
    return bin_bytes, rest


def glb(doc, bin_bytes):
    j = json.dumps(doc, separators=(",", ":")).encode()
    j += b" " * (-len(j) % 4)
    b = bin_bytes + b"\0" * (-len(bin_bytes) % 4)
    bin_chunk = struct.pack("<I", len(b)) + b"BIN\0" + b if b else b""
    total = 12 + 8 + len(j) + len(bin_chunk)
    return b"glTF" + struct.pack("<II", 2, total) + struct.pack("<I", len(j)) + b"JSON" + j + bin_chunk


def gltf_seeds():
    bin_bytes, rest = triangle_model()
    write("gltf", "triangle.gltf", json.dumps(gltf_doc(bin_bytes, "data", rest)))
    matrix = dict(rest, nodes=[{"mesh": 0, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1]}])
    write("gltf", "matrix.gltf", json.dumps(gltf_doc(bin_bytes, "data", matrix), indent=1))
    sparse = json.loads(json.dumps(rest))
    sparse["accessors"][0]["sparse"] = {"count": 1, "indices": {"bufferView": 3, "componentType": 5123},
                                        "values": {"bufferView": 0}}
    write("gltf", "sparse.gltf", json.dumps(gltf_doc(bin_bytes, "data", sparse)))
    ext = dict(rest, extensionsUsed=["KHR_draco_mesh_compression"], extensionsRequired=["KHR_materials_unlit"],
               images=[{"uri": "data:image/png;base64,AAAA"}], textures=[{"source": 0}])
    write("gltf", "extensions.gltf", json.dumps(gltf_doc(bin_bytes, "data", ext)))
    write("gltf", "external.gltf", json.dumps(gltf_doc(bin_bytes, "model.bin", rest)))
    write("gltf", "v1.gltf", '{"asset":{"version":"1.0"},"scenes":{"s":{"nodes":["n"]}},"nodes":{"n":{}}}')
    doc = gltf_doc(bin_bytes, "", rest)
    write("glb", "triangle.glb", glb(doc, bin_bytes))
    write("glb", "nobin.glb", glb({"asset": {"version": "2.0"}, "scenes": [{"nodes": []}]}, b""))
    with open(os.path.join(ROOT, "assets/models/skull.glb"), "rb") as f:
        skull = f.read()
    if len(skull) < 200000:
        write("glb", "skull.glb", skull)


def skull_txt_seeds():
    head = "VertexCount: 3\nTriangleCount: 1\nVertexList (pos, normal)\n{\n"
    verts = "0 0 0 0 0 -1\n0 1 0 0 0 -1\n1 0 0 0 0 -1\n}\n"
    tris = "TriangleList\n{\n0 1 2\n}\n"
    write("skull_txt", "triangle.txt", head + verts + tris)
    write("skull_txt", "crlf.txt", (head + "\t0.5 -2.0857e-005 +1 0 0 -1\n0 1 0 0 0 0\n1 0 0 nan 0 1\n}\n" +
                                    tris).replace("\n", "\r\n"))
    write("skull_txt", "two.txt", "VertexCount: 4\nTriangleCount: 2\nVertexList (pos, normal)\n{\n"
          "0 0 0 0 0 1\n1 0 0 0 0 1\n1 1 0 0 0 1\n0 1 0 0 0 1\n}\nTriangleList\n{\n0 1 2\n0 2 3\n}\n")


def m3d_seeds():
    # The project's own hand-made .m3d files (tests/data/m3d; nothing from Luna's book) and two cut-downs.
    data = os.path.join(ROOT, "tests/data/m3d")
    for name in ("three_bone.m3d", "three_bone_crlf.m3d", "static_quad.m3d"):
        with open(os.path.join(data, name), "rb") as f:
            write("m3d", name, f.read())
    with open(os.path.join(data, "three_bone.m3d")) as f:
        three = f.read()
    write("m3d", "one_clip.m3d", three[:three.index("AnimationClip Still")].replace("#AnimationClips 2",
                                                                                  "#AnimationClips 1"))
    write("m3d", "billion_bones.m3d", three.replace("#Bones 3", "#Bones 1000000000"))


def png(width, height, depth, color, rows, interlace=0, extra=b""):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    ihdr = struct.pack(">IIBBBBB", width, height, depth, color, 0, 0, interlace)
    raw = b"".join(b"\0" + r for r in rows)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + extra + chunk(b"IDAT", zlib.compress(raw)) + \
        chunk(b"IEND", b"")


def png_seeds():
    write("png", "rgba_2x2.png", png(2, 2, 8, 6, [b"\xff\0\0\xff\0\xff\0\x80", b"\0\0\xff\xff\xff\xff\xff\0"]))
    write("png", "gray1_8x2.png", png(8, 2, 1, 0, [b"\xa5", b"\x5a"]))
    palette = struct.pack(">I", 6) + b"PLTE" + b"\xff\0\0\0\xff\0" + struct.pack(">I", zlib.crc32(b"PLTE\xff\0\0\0\xff\0"))
    trns = struct.pack(">I", 1) + b"tRNS\x80" + struct.pack(">I", zlib.crc32(b"tRNS\x80"))
    write("png", "palette_4x1.png", png(4, 1, 8, 3, [b"\0\1\0\1"], extra=palette + trns))
    write("png", "rgb16_1x1.png", png(1, 1, 16, 2, [b"\x12\x34\x56\x78\x9a\xbc"]))
    write("png", "interlaced_1x1.png", png(1, 1, 8, 4, [b"\x80\xff"], interlace=1))  # Adam7: pass 1 only


DICTS = {
    "json.dict": ['"{"', '"}"', '"["', '"]"', '","', '":"', '"\\""', '"true"', '"false"', '"null"', '"-"',
                  '"0"', '"e+"', '"E-"', '"."', '"\\\\u"', '"\\\\ud83d\\\\ude00"', '"\\xc3\\xa9"',
                  '"\\xef\\xbb\\xbf"', '"1e999"', '"version"', '"loop"', '"keyframes"', '"time"',
                  '"translation"', '"scale"', '"rotation"', '"quaternion"', '"axis"', '"degrees"',
                  '"interpolation"', '"linear"', '"step"', '"8.5e37"', '"3e38"'],
    "gltf.dict": ['"{"', '"}"', '"["', '"]"', '","', '":"', '"asset"', '"version"', '"2.0"', '"1.0"',
                  '"buffers"', '"bufferViews"', '"accessors"', '"meshes"', '"primitives"', '"attributes"',
                  '"POSITION"', '"NORMAL"', '"TEXCOORD_0"', '"indices"', '"mode"', '"nodes"', '"children"',
                  '"mesh"', '"matrix"', '"translation"', '"rotation"', '"scale"', '"scenes"', '"scene"',
                  '"buffer"', '"byteOffset"', '"byteLength"', '"byteStride"', '"bufferView"',
                  '"componentType"', '"count"', '"type"', '"SCALAR"', '"VEC2"', '"VEC3"', '"normalized"',
                  '"sparse"', '"extras"', '"extensions"', '"extensionsRequired"', '"extensionsUsed"',
                  '"KHR_draco_mesh_compression"', '"uri"', '"data:application/octet-stream;base64,"',
                  '"images"', '"5126"', '"5123"', '"5125"', '"5121"', '"glTF"', '"JSON"', '"BIN\\x00"',
                  '"\\x02\\x00\\x00\\x00"'],
    "gltf_anim.dict": ['"{"', '"}"', '"["', '"]"', '","', '":"', '"asset"', '"version"', '"2.0"', '"buffers"',
                       '"bufferViews"', '"accessors"', '"nodes"', '"scenes"', '"scene"', '"buffer"',
                       '"byteOffset"', '"byteLength"', '"byteStride"', '"bufferView"', '"componentType"',
                       '"count"', '"type"', '"SCALAR"', '"VEC3"', '"VEC4"', '"normalized"', '"sparse"',
                       '"matrix"', '"translation"', '"rotation"', '"scale"', '"weights"', '"pointer"',
                       '"animations"', '"channels"', '"samplers"', '"sampler"', '"target"', '"node"',
                       '"path"', '"input"', '"output"', '"interpolation"', '"LINEAR"', '"STEP"',
                       '"CUBICSPLINE"', '"extras"', '"quatskull"', '"loop"', '"keyframes"', '"time"',
                       '"linear"', '"step"', '"cubic"', '"keyframes_json"', '"KHR_animation_pointer"',
                       '"extensions"', '"name"', '"5126"', '"5122"', '"5123"', '"5120"', '"5121"',
                       '"data:application/octet-stream;base64,"', '"glTF"', '"JSON"', '"BIN\\x00"',
                       '"\\x00\\x00\\x80\\x3f"', '"\\x00\\x00\\xc0\\x7f"'],
    "obj.dict": ['"v "', '"vn "', '"vt "', '"f "', '"o "', '"g "', '"s "', '"l "', '"p "', '"mtllib "',
                 '"usemtl "', '"vw "', '"t "', '"/"', '"//"', '"-1"', '"1e308"', '"nan"', '"\\x0d\\x0a"'],
    "skull_txt.dict": ['"VertexCount:"', '"TriangleCount:"', '"VertexList"', '"(pos, normal)"',
                       '"TriangleList"', '"{"', '"}"', '"e-005"', '"nan"', '"inf"', '"4294967295"'],
    "m3d.dict": ['"***************m3d-File-Header***************"', '"#Materials"', '"#Vertices"',
                 '"#Triangles"', '"#Bones"', '"#AnimationClips"', '"***Materials***"', '"***SubsetTable***"',
                 '"***Vertices***"', '"***Triangles***"', '"***BoneOffsets***"', '"***BoneHierarchy***"',
                 '"***AnimationClips***"', '"Name:"', '"Diffuse:"', '"Fresnel0:"', '"Roughness:"',
                 '"AlphaClip:"', '"MaterialTypeName:"', '"DiffuseMap:"', '"NormalMap:"', '"SubsetID:"',
                 '"VertexStart:"', '"VertexCount:"', '"FaceStart:"', '"FaceCount:"', '"Position:"',
                 '"Tangent:"', '"Normal:"', '"Tex-Coords:"', '"BlendWeights:"', '"BlendIndices:"',
                 '"BoneOffset0"', '"BoneOffset1"', '"ParentIndexOfBone1:"', '"AnimationClip"', '"Bone0"',
                 '"Bone1"', '"#Keyframes:"', '"Time:"', '"Pos:"', '"Scale:"', '"Quat:"', '"{"', '"}"', '"-1"',
                 '"nan"', '"1e38"', '"\\x0d\\x0a"'],
    "png.dict": ['"\\x89PNG\\x0d\\x0a\\x1a\\x0a"', '"IHDR"', '"IDAT"', '"IEND"', '"PLTE"', '"tRNS"',
                 '"gAMA"', '"iCCP"', '"zTXt"', '"\\x00\\x00\\x40\\x00"'],
}


def issue11_inputs():
    bin_bytes, rest = triangle_model()
    deep = dict(rest)
    deep["nodes"] = [dict(rest["nodes"][0], extras="@DEEP@"), rest["nodes"][1]]
    text = json.dumps(gltf_doc(bin_bytes, "data", deep)).replace('"@DEEP@"', "[" * 15000 + "]" * 15000)
    write_issue("gltf", "deep_extras.gltf", text)
    good = glb(gltf_doc(bin_bytes, "", rest), bin_bytes)
    (json_len,) = struct.unpack_from("<I", good, 12)
    bin_at = 20 + json_len
    overrun = bytearray(good)
    struct.pack_into("<I", overrun, bin_at, len(good) - bin_at)  # BIN chunk claiming its own header too
    write_issue("glb", "bin_chunk_overrun.glb", bytes(overrun))
    write_issue("obj", "vw_1e308.obj", OBJ_TRI + "vw 0 1e308 1\nf 1 2 3\n")
    write_issue("obj", "mtllib_dev_zero.obj", "mtllib ../../../../dev/zero\n" + OBJ_TRI + "f 1 2 3\n")
    header = png(16384, 16384, 8, 6, [])[:33]
    write_issue("png", "16384x16384_in_69_bytes.png", header + b"\0" * (69 - len(header)))
    write_issue("keyframes", "translation_3e38.json",
                json.dumps({"version": 1, "keyframes": [key(0, (3e38, 0, 0)), key(1, (-3e38, 0, 0))]}))
    write_issue("keyframes", "top_level_array.json", "[" + "0," * 2000 + "0]")


class AnimBuilder:
    """An animated glTF as tests/assets/gltf_anim_builder.h writes it: channels given as key times and
    flat output floats, one buffer; any accessor can be replaced afterwards to break the file."""

    def __init__(self):
        self.bin = b""
        self.views = []
        self.accessors = []

    def add(self, floats, component=5126, count=None, type_="SCALAR", extra=None):
        self.bin += b"\0" * (-len(self.bin) % 4)
        data = struct.pack("<%df" % len(floats), *floats)
        self.views.append({"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)})
        self.bin += data
        comps = {"SCALAR": 1, "VEC3": 3, "VEC4": 4}[type_]
        acc = {"bufferView": len(self.views) - 1, "componentType": component,
               "count": count if count is not None else len(floats) // comps, "type": type_}
        acc.update(extra or {})
        self.accessors.append(acc)
        return len(self.accessors) - 1

    def doc(self, anims, nodes=None, extras=None):
        """anims: [(name, [(path, interpolation, times, outputs[, node])])]."""
        out = []
        for name, channels in anims:
            chans, samplers = [], []
            for i, c in enumerate(channels):
                path, interp, times, values = c[:4]
                type_ = "VEC4" if path == "rotation" else "SCALAR" if path == "weights" else "VEC3"
                samplers.append({"input": self.add(times), "output": self.add(values, type_=type_),
                                 "interpolation": interp})
                chans.append({"sampler": i, "target": {"node": c[4] if len(c) > 4 else 0, "path": path}})
            a = {"name": name, "channels": chans, "samplers": samplers}
            if extras is not None:
                a["extras"] = extras
            out.append(a)
        return {"nodes": nodes or [{"name": "skull"}], "scenes": [{"nodes": [0]}], "scene": 0,
                "animations": out, "bufferViews": self.views, "accessors": self.accessors}

    def gltf(self, rest):
        return json.dumps(gltf_doc(self.bin, "data", rest))

    def glb(self, rest):
        return glb(gltf_doc(self.bin, "", rest), self.bin)


T2, V2, Q2 = [0, 1], [0, 0, 0, 1, 0, 0], [0, 0, 0, 1, 0, 0, 0, 1]


def anim_file(target, name, anims, nodes=None, extras=None, patch=None):
    b = AnimBuilder()
    rest = b.doc(anims, nodes, extras)
    if patch:
        patch(b)
    write(target, name, b.glb(rest) if name.endswith(".glb") else b.gltf(rest))


def gltf_anim_seeds():
    s = 0.70710677
    trs = [("translation", "LINEAR", [0, 1, 2.5], [0, 0, 0, 1, 2, 3, -4, 0, 5]),
           ("rotation", "LINEAR", [0, 2], [0, 0, 0, 1, 0, -s, 0, s]),
           ("scale", "STEP", [0.5, 1, 3], [1, 1, 1, 2, 2, 2, 0.5, 1, 4])]
    anim_file("gltf_anim", "trs.gltf", [("move", trs)])
    anim_file("gltf_anim", "trs.glb", [("move", trs)])
    cubic = [("translation", "CUBICSPLINE", [0, 1], [0, 0, 0, 1, 2, 3, 1, 0, 0, 0, 1, 0, 4, 5, 6, 0, 0, 1]),
             ("rotation", "CUBICSPLINE", [0, 2], [0] * 4 + [0, 0, 0, 1] + [0, 0.1, 0, 0] +
              [0, 0.1, 0, 0] + [0, s, 0, s] + [0] * 4)]
    anim_file("gltf_anim", "cubicspline.gltf", [("spin", cubic)])
    two = [("a", [("translation", "LINEAR", T2, V2, 0)]),
           ("b", [("translation", "STEP", T2, V2, 1), ("scale", "LINEAR", T2, [1, 1, 1, 2, 2, 2], 0)])]
    anim_file("gltf_anim", "two_animations.gltf", two, nodes=[{"name": "left"}, {"name": "right", "scale": [2, 2, 2]}])
    extras = {"quatskull": {"version": 1, "loop": False, "keyframes": [
        {"time": 0, "interpolation": "step"}, {"time": 1, "interpolation": "linear"}],
        "keyframes_json": '{"version": 1, "loop": false, "keyframes": [{"time": 0}, {"time": 1}]}'}}
    anim_file("gltf_anim", "extras.gltf", [("move", [("translation", "LINEAR", T2, V2)])], extras=extras)

    def normalized_short(b):  # the rotation as normalized SHORTs: identity, then 90 degrees about Y
        b.views.append({"buffer": 0, "byteOffset": len(b.bin), "byteLength": 16})
        b.bin += struct.pack("<8h", 0, 0, 0, 32767, 0, 23170, 0, 23170)
        b.accessors[1] = {"bufferView": len(b.views) - 1, "componentType": 5122, "count": 2, "type": "VEC4",
                          "normalized": True}
    anim_file("gltf_anim", "short_rotation.gltf", [("turn", [("rotation", "LINEAR", T2, Q2)])],
              patch=normalized_short)
    # Some of tests/assets/gltf_animation_test.cpp's bad-file corpus (each refused in words there).
    anim_file("gltf_anim", "bad_weights.gltf", [("move", [("translation", "LINEAR", T2, V2),
                                                           ("weights", "LINEAR", T2, [0, 1])])])
    anim_file("gltf_anim", "bad_not_increasing.gltf", [("move", [("translation", "LINEAR", [0, 1, 1], V2 + V2[:3])])])
    anim_file("gltf_anim", "bad_count_cubic.glb", [("move", [("rotation", "CUBICSPLINE", T2, Q2)])])
    anim_file("gltf_anim", "bad_duplicate_path.gltf", [("move", [("rotation", "LINEAR", T2, Q2),
                                                                 ("rotation", "STEP", T2, Q2)])])
    anim_file("gltf_anim", "bad_zero_quaternion.gltf", [("move", [("rotation", "LINEAR", T2, [0, 0, 0, 1, 0, 0, 0, 0])])])
    anim_file("gltf_anim", "bad_huge_translation.gltf", [("move", [("translation", "STEP", T2, [0, 0, 0, 3e38, 0, 0])])])
    anim_file("gltf_anim", "bad_matrix_node.gltf", [("move", [("translation", "LINEAR", T2, V2)])],
              nodes=[{"name": "skull", "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}])

    def sparse(b):
        b.accessors[1]["sparse"] = {"count": 1, "indices": {"bufferView": 0, "componentType": 5125},
                                    "values": {"bufferView": 1}}
    anim_file("gltf_anim", "bad_sparse.gltf", [("move", [("translation", "LINEAR", T2, V2)])], patch=sparse)

    def huge_count(b):
        b.accessors[0]["count"] = 4000000000000
    anim_file("gltf_anim", "bad_huge_count.gltf", [("move", [("translation", "LINEAR", T2, V2)])], patch=huge_count)


EXPORT_KEYFRAMES = {
    "linear": os.path.join(ROOT, "assets/animations/skull.json"),
    "step": json.dumps({"version": 1, "loop": False, "keyframes": [
        key(0, (1, 2, 3), [1, 2, 4], None, "step"),
        key(1.5, (0, 0, 0), 0.5, {"axis": [1, 1, 0], "degrees": 90}, "step"), key(2, (0, 1, 0))]}),
    "cubic": json.dumps({"version": 1, "keyframes": [
        key(0, (0, 0, 0), 1, None, "cubic"), key(1, (2, 1, 0), 2, {"axis": [0, 1, 0], "degrees": 120}, "cubic"),
        key(2.5, (0, 3, -1), [1, 2, 3], {"axis": [1, 0, 0], "degrees": -60}, "cubic"), key(3, (1, 1, 1))]}),
}


def export_seeds(quatskull):
    """`quatskull export` of each EXPORT_KEYFRAMES clip, with the triangle mesh as the model."""
    d = os.path.join(HERE, "corpus", "gltf_anim")
    with tempfile.TemporaryDirectory() as tmp:
        model = os.path.join(tmp, "triangle.obj")
        with open(model, "w") as f:
            f.write(OBJ_TRI + "f 1 2 3\n")
        for name, spec in EXPORT_KEYFRAMES.items():
            keys = spec
            if not os.path.isfile(spec):
                keys = os.path.join(tmp, name + ".json")
                with open(keys, "w") as f:
                    f.write(spec)
            out = os.path.join(d, "export_" + name + ".glb")
            subprocess.run([quatskull, "export", "--model", model, "--keyframes", keys, "--out", out],
                           check=True, stdout=subprocess.DEVNULL)


def dictionaries():
    for name, tokens in DICTS.items():
        with open(os.path.join(HERE, name), "w") as f:
            f.write("# libFuzzer dictionary, written by make_corpus.py\n")
            f.write("\n".join(tokens) + "\n")


if __name__ == "__main__":
    clear_generated()
    keyframes_seeds()
    json_seeds()
    obj_seeds()
    gltf_seeds()
    skull_txt_seeds()
    m3d_seeds()
    png_seeds()
    gltf_anim_seeds()
    issue11_inputs()
    dictionaries()
    if len(sys.argv) > 1:
        export_seeds(sys.argv[1])

"""Blender script: the skinning test rigs and the project's demonstration rig (issue 22).

  blender -b --factory-startup --python tools/make-test-rigs.py -- OUT_DIR

writes, with Blender 3.4's glTF exporter (export_skins=True, export_force_sampling=False):
  OUT_DIR/twist_linear.glb   a tube of radius 0.5 on a three-bone chain (automatic weights): the middle
                             bone bends 60°, the tip bone twists 170° about its own axis; LINEAR keys
  OUT_DIR/twist_bezier.glb   the same clip with Bezier keys (the exporter writes CUBICSPLINE)
  OUT_DIR/twist_rig.glb      the demonstration rig: a finer tube, the LINEAR clip (assets/models/)
  OUT_DIR/hier.glb           two parented cubes, each with its own action (two glTF animations)
Everything is made here from numbers; nothing is imported.
"""
import math
import os
import sys

import bpy
import numpy

if not hasattr(numpy, "bool"):  # Blender 3.4's glTF importer/exporter still says numpy.bool
    numpy.bool = bool

FPS = 24


def empty_scene():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps = FPS
    scene.frame_start, scene.frame_end = 1, 49
    return scene


def tube(rings, segments, length=3.0, radius=0.5):
    """An open tube along +z (Blender's up) from 0 to length: `rings` rings of `segments` vertices."""
    verts, faces = [], []
    for r in range(rings):
        z = length * r / (rings - 1)
        for s in range(segments):
            a = 2 * math.pi * s / segments
            verts.append((radius * math.cos(a), radius * math.sin(a), z))
    for r in range(rings - 1):
        for s in range(segments):
            a, b = r * segments + s, r * segments + (s + 1) % segments
            faces.append((a, b, b + segments, a + segments))
    mesh = bpy.data.meshes.new("tube")
    mesh.from_pydata(verts, [], faces)
    for poly in mesh.polygons:  # smooth: one vertex per position (flat shading would split them)
        poly.use_smooth = True
    mesh.update()
    obj = bpy.data.objects.new("tube", mesh)
    bpy.context.scene.collection.objects.link(obj)
    return obj


def chain(length=3.0):
    """A three-bone armature along +z: root, mid, tip, each a third of the tube."""
    arm = bpy.data.armatures.new("chain")
    obj = bpy.data.objects.new("chain", arm)
    bpy.context.scene.collection.objects.link(obj)
    bpy.context.view_layer.objects.active = obj
    bpy.ops.object.mode_set(mode="EDIT")
    parent = None
    for i, name in enumerate(["root", "mid", "tip"]):
        b = arm.edit_bones.new(name)
        b.head, b.tail = (0, 0, length * i / 3), (0, 0, length * (i + 1) / 3)
        if parent:
            b.parent, b.use_connect = parent, True
        parent = b
    bpy.ops.object.mode_set(mode="OBJECT")
    return obj


def quat(axis, degrees):
    h = math.radians(degrees) / 2
    n = math.sqrt(sum(c * c for c in axis))
    return (math.cos(h),) + tuple(math.sin(h) * c / n for c in axis)  # Blender: w first


def key_clip(arm, interpolation):
    """mid bends about x (0 → 60° → 30°), tip twists about its own axis (bone y: 0 → 170° → 90°)."""
    arm.animation_data_create()
    arm.animation_data.action = bpy.data.actions.new("twist")
    keys = {"mid": [(1, 0), (25, 60), (49, 30)], "tip": [(1, 0), (25, 170), (49, 90)]}
    axes = {"mid": (1, 0, 0), "tip": (0, 1, 0)}
    for name, ks in keys.items():
        pb = arm.pose.bones[name]
        pb.rotation_mode = "QUATERNION"
        for frame, deg in ks:
            pb.rotation_quaternion = quat(axes[name], deg)
            pb.keyframe_insert("rotation_quaternion", frame=frame)
    for fc in arm.animation_data.action.fcurves:
        for k in fc.keyframe_points:
            k.interpolation = interpolation


def skin(mesh, arm):
    bpy.ops.object.select_all(action="DESELECT")
    mesh.select_set(True)
    arm.select_set(True)
    bpy.context.view_layer.objects.active = arm
    bpy.ops.object.parent_set(type="ARMATURE_AUTO")


def export(path):
    bpy.ops.export_scene.gltf(filepath=path, export_format="GLB", export_skins=True,
                              export_force_sampling=False, export_animations=True, export_yup=True,
                              export_materials="NONE", export_texcoords=False)
    print(f"{path}: {os.path.getsize(path)} bytes")


def twist(path, interpolation, rings, segments):
    empty_scene()
    mesh, arm = tube(rings, segments), chain()
    skin(mesh, arm)
    key_clip(arm, interpolation)
    export(path)


def hierarchy(path):
    """Two parented cubes, each with its own action: Blender exports one glTF animation per action."""
    empty_scene()
    objs = []
    for name, size in (("parent", 0.6), ("child", 0.3)):
        bpy.ops.mesh.primitive_cube_add(size=size)
        o = bpy.context.active_object
        o.name = name
        objs.append(o)
    parent, child = objs
    parent.location = (1, 0, 0.5)
    child.parent = parent
    child.location = (0, 2, 0)
    for o in objs:
        o.rotation_mode = "QUATERNION"
        o.animation_data_create()
        o.animation_data.action = bpy.data.actions.new(o.name + "_action")
    # The parent turns about Blender's z (glTF y) and rises; the child spins about its x and slides.
    for frame, deg, z in ((1, 0, 0.5), (25, 120, 1.0), (49, 200, 0.5)):
        parent.rotation_quaternion, parent.location = quat((0, 0, 1), deg), (1, 0, z)
        parent.keyframe_insert("rotation_quaternion", frame=frame)
        parent.keyframe_insert("location", frame=frame)
    for frame, deg, y in ((1, 0, 2), (13, 90, 2.5), (37, 170, 1.5)):
        child.rotation_quaternion, child.location = quat((1, 0, 0), deg), (0, y, 0)
        child.keyframe_insert("rotation_quaternion", frame=frame)
        child.keyframe_insert("location", frame=frame)
    export(path)


def main():
    out = sys.argv[sys.argv.index("--") + 1]
    os.makedirs(out, exist_ok=True)
    twist(os.path.join(out, "twist_linear.glb"), "LINEAR", 13, 12)
    twist(os.path.join(out, "twist_bezier.glb"), "BEZIER", 13, 12)
    twist(os.path.join(out, "twist_rig.glb"), "LINEAR", 31, 24)
    hierarchy(os.path.join(out, "hier.glb"))


main()

# Blender side of the scene test: builds a small character the way riggers' files look (a body
# rotated and scaled non-uniformly, two eyes parented to it sharing one mesh — the right one a
# linked duplicate mirrored by a negative scale — and a hat with no shape keys), with UVs and a
# material per part and shape keys on the body and the eye mesh only; exports it as glTF.
# The transfer target is the same export with the body node turned, moved and scaled uniformly
# (the file's vertex layout stays, so the two characters have the same connectivity).
# Prints the world-space box and each part's centre and front-most vertex (glTF axes) for the
# app's screenshot test.
# Usage: blender -b --factory-startup --python export_scene.py -- OUT.glb TARGET.glb
import json
import math
import struct
import sys

import numpy as np
np.bool = bool  # Debian's numpy dropped np.bool, Blender 3.4's glTF add-on still uses it

import bpy
from mathutils import Quaternion

out, target_out = sys.argv[sys.argv.index("--") + 1:][:2]


def material(name, color):
    m = bpy.data.materials.new(name)
    m.diffuse_color = color
    return m


def build(body_rotation_z, body_scale):
    """The character; every part's transform as described at the top."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.mesh.primitive_uv_sphere_add(segments=16, ring_count=8, radius=1.0, calc_uvs=True)
    body = bpy.context.object
    body.name, body.data.name = "Body", "BodyMesh"
    body.location = (0.0, 0.0, 1.0)
    body.rotation_euler = (0.0, 0.0, body_rotation_z)
    body.scale = body_scale
    body.data.materials.append(material("Skin", (0.8, 0.6, 0.5, 1)))
    body.shape_key_add(name="Basis")
    smile = body.shape_key_add(name="Smile")
    for v, k in zip(body.data.vertices, smile.data):
        k.co = (v.co.x, v.co.y, v.co.z + 0.3 * max(v.co.z, 0.0) ** 2)
    puff = body.shape_key_add(name="Puff")
    for v, k in zip(body.data.vertices, puff.data):
        k.co = v.co * 1.1

    bpy.ops.mesh.primitive_ico_sphere_add(subdivisions=2, radius=0.2, calc_uvs=True)
    eye = bpy.context.object
    eye.name, eye.data.name = "EyeL", "EyeMesh"
    eye.data.materials.append(material("Iris", (0.1, 0.2, 0.8, 1)))
    eye.shape_key_add(name="Basis")
    blink = eye.shape_key_add(name="Blink")
    for v, k in zip(eye.data.vertices, blink.data):
        k.co = (v.co.x, v.co.y, v.co.z * (0.2 if v.co.z > 0 else 1.0))
    eye.parent = body
    eye.location = (0.35, -0.8, 0.4)
    eye.rotation_euler = (0.3, 0.0, 0.2)
    eye_r = bpy.data.objects.new("EyeR", eye.data)  # linked duplicate: the same mesh
    bpy.context.scene.collection.objects.link(eye_r)
    eye_r.parent = body
    eye_r.location = (-0.35, -0.8, 0.4)
    eye_r.scale = (-1.0, 1.0, 1.0)

    bpy.ops.mesh.primitive_cone_add(vertices=12, radius1=0.8, depth=0.8, calc_uvs=True)
    hat = bpy.context.object
    hat.name, hat.data.name = "Hat", "HatMesh"
    hat.location = (0.1, 0.0, 2.8)
    hat.rotation_euler = (0.0, 0.2, 0.0)
    hat.scale = (1.0, 1.3, 0.7)
    hat.data.materials.append(material("Felt", (0.2, 0.2, 0.2, 1)))
    bpy.context.view_layer.update()


def export(path):
    bpy.ops.export_scene.gltf(filepath=path, export_format="GLB", export_morph=True,
                              export_morph_normal=False, export_apply=False, export_texcoords=True,
                              export_materials="EXPORT")
    print("exported", path)


def write_moved_body(source, path):
    """Copies a GLB, turning the Body node 50° about glTF y, scaling it by 1.1 and moving it."""
    data = open(source, "rb").read()
    length = struct.unpack_from("<I", data, 12)[0]
    gltf = json.loads(data[20:20 + length])
    node = next(n for n in gltf["nodes"] if n.get("name") == "Body")
    x, y, z, w = node.get("rotation", [0, 0, 0, 1])
    turned = Quaternion((0, 1, 0), math.radians(50)) @ Quaternion((w, x, y, z))
    node["rotation"] = [turned.x, turned.y, turned.z, turned.w]
    node["scale"] = [1.1 * s for s in node.get("scale", [1, 1, 1])]
    node["translation"] = [0.5, 1.1, -0.2]
    text = json.dumps(gltf).encode()
    text += b" " * (-len(text) % 4)
    rest = data[20 + length:]
    header = struct.pack("<III", 0x46546C67, 2, 12 + 8 + len(text) + len(rest))
    open(path, "wb").write(header + struct.pack("<II", len(text), 0x4E4F534A) + text + rest)
    print("wrote", path)


def report_world_space():
    """The scene as Blender places it, in glTF axes (x, z, −y): the world box of every mesh
    vertex, and per object its box centre and its front-most vertex (largest glTF z)."""
    everything = []
    for obj in sorted((o for o in bpy.context.scene.objects if o.type == "MESH"), key=lambda o: o.name):
        points = [obj.matrix_world @ v.co for v in obj.data.vertices]
        points = [(p.x, p.z, -p.y) for p in points]
        everything += points
        lo = [min(p[k] for p in points) for k in range(3)]
        hi = [max(p[k] for p in points) for k in range(3)]
        centre = [(a + b) / 2 for a, b in zip(lo, hi)]
        front = max(points, key=lambda p: p[2])
        print("part %s centre %.6f %.6f %.6f front %.6f %.6f %.6f" % (obj.name, *centre, *front))
    lo = [min(p[k] for p in everything) for k in range(3)]
    hi = [max(p[k] for p in everything) for k in range(3)]
    print("world box min %.6f %.6f %.6f max %.6f %.6f %.6f" % (*lo, *hi))


build(math.radians(30), (1.2, 0.8, 1.5))
report_world_space()
export(out)
write_moved_body(out, target_out)

# Blender side of the pose test: builds a skinned arm the way a rigger's file looks (a tube along
# +X with quad rings, an armature of two bones, smooth elbow weights, a "Bulge" shape key at 0.3)
# and an action "Bend" that turns the forearm about Blender's Z from 0° at frame 0 to 135° at
# frame 24 (1 s at 24 fps); exports it as glTF with the skin, the shape key and the action.
# Usage: blender -b --factory-startup --python export_skinned_arm.py -- OUT.glb
import math
import sys

import numpy as np
np.bool = bool  # Debian's numpy dropped np.bool, Blender 3.4's glTF add-on still uses it

import bpy
from mathutils import Euler

out = sys.argv[sys.argv.index("--") + 1]
RINGS, SEGMENTS, LENGTH, RADIUS, ELBOW = 41, 24, 4.0, 0.3, 2.0

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps = 24
scene.frame_start, scene.frame_end = 0, 24

verts = [(LENGTH * r / (RINGS - 1), RADIUS * math.cos(2 * math.pi * s / SEGMENTS),
          RADIUS * math.sin(2 * math.pi * s / SEGMENTS)) for r in range(RINGS) for s in range(SEGMENTS)]
faces = [(r * SEGMENTS + s, r * SEGMENTS + (s + 1) % SEGMENTS, (r + 1) * SEGMENTS + (s + 1) % SEGMENTS,
          (r + 1) * SEGMENTS + s) for r in range(RINGS - 1) for s in range(SEGMENTS)]
faces.append(tuple(reversed(range(SEGMENTS))))
faces.append(tuple((RINGS - 1) * SEGMENTS + s for s in range(SEGMENTS)))
mesh = bpy.data.meshes.new("ArmMesh")
mesh.from_pydata(verts, [], faces)
mesh.update()
arm = bpy.data.objects.new("Arm", mesh)
scene.collection.objects.link(arm)

armature = bpy.data.armatures.new("Rig")
rig = bpy.data.objects.new("Rig", armature)
scene.collection.objects.link(rig)
bpy.context.view_layer.objects.active = rig
bpy.ops.object.mode_set(mode="EDIT")
upper = armature.edit_bones.new("Upper")
upper.head, upper.tail = (0, 0, 0), (ELBOW, 0, 0)
lower = armature.edit_bones.new("Lower")
lower.head, lower.tail = (ELBOW, 0, 0), (LENGTH, 0, 0)
lower.parent = upper
bpy.ops.object.mode_set(mode="OBJECT")

groups = {name: arm.vertex_groups.new(name=name) for name in ("Upper", "Lower")}
for v in mesh.vertices:
    t = min(max((v.co.x - (ELBOW - 0.4)) / 0.8, 0.0), 1.0)
    t = t * t * (3 - 2 * t)
    if t < 1: groups["Upper"].add([v.index], 1 - t, "REPLACE")
    if t > 0: groups["Lower"].add([v.index], t, "REPLACE")
arm.parent = rig
arm.modifiers.new("Armature", "ARMATURE").object = rig

arm.shape_key_add(name="Basis")
bulge = arm.shape_key_add(name="Bulge")
for v, k in zip(mesh.vertices, bulge.data):
    swell = 0.15 * math.exp(-((v.co.x - 1.0) / 0.4) ** 2)
    k.co = (v.co.x, v.co.y * (1 + swell), v.co.z * (1 + swell))
bulge.value = 0.3

rig.animation_data_create()
rig.animation_data.action = bpy.data.actions.new("Bend")
forearm = rig.pose.bones["Lower"]
forearm.rotation_mode = "QUATERNION"
for frame, angle in ((0, 0.0), (24, 135.0)):
    # The bone's local Z is Blender's Z for a bone along +X with roll 0.
    forearm.rotation_quaternion = Euler((0, 0, math.radians(angle))).to_quaternion()
    forearm.keyframe_insert("rotation_quaternion", frame=frame)
scene.frame_set(0)

bpy.ops.export_scene.gltf(filepath=out, export_format="GLB", export_morph=True, export_morph_normal=False,
                          export_skins=True, export_animations=True, export_apply=False,
                          export_texcoords=False, export_normals=False, export_materials="NONE")
print("exported", out)

# Blender side of the rigged write-back test: builds a skinned character the way riggers' files
# look (a subdivided cylinder bound to a two-bone armature through vertex groups, two shape keys)
# with two actions, a bone rotation (a TRS animation) and a shape-key action (a `weights`
# animation), and exports it as glTF with skin, morph targets and animations.
# Usage: blender -b --factory-startup --python export_rigged.py -- OUT.glb
import sys

import numpy as np
np.bool = bool  # Debian's numpy dropped np.bool, Blender 3.4's glTF add-on still uses it

import bpy

out = sys.argv[sys.argv.index("--") + 1:][0]

bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.mesh.primitive_cylinder_add(vertices=12, radius=0.3, depth=2.0, location=(0.0, 0.0, 1.0))
body = bpy.context.object
body.name, body.data.name = "Arm", "ArmMesh"
bpy.ops.object.mode_set(mode="EDIT")
bpy.ops.mesh.subdivide(number_cuts=6)
bpy.ops.object.mode_set(mode="OBJECT")

bpy.ops.object.armature_add(location=(0.0, 0.0, 0.0))
rig = bpy.context.object
rig.name = "Rig"
bpy.ops.object.mode_set(mode="EDIT")
upper = rig.data.edit_bones[0]
upper.name, upper.head, upper.tail = "Upper", (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)
lower = rig.data.edit_bones.new("Lower")
lower.head, lower.tail, lower.parent, lower.use_connect = (0.0, 0.0, 1.0), (0.0, 0.0, 2.0), upper, True
bpy.ops.object.mode_set(mode="OBJECT")

# Vertex groups by height: weights blend across the elbow.
groups = {name: body.vertex_groups.new(name=name) for name in ("Upper", "Lower")}
for v in body.data.vertices:
    t = min(max((v.co.z + 1.0 - 0.7) / 0.6, 0.0), 1.0)  # local z: -1 … 1
    groups["Upper"].add([v.index], 1.0 - t, "REPLACE")
    groups["Lower"].add([v.index], t, "REPLACE")
body.parent = rig
modifier = body.modifiers.new("Armature", "ARMATURE")
modifier.object = rig

body.shape_key_add(name="Basis")
bulge = body.shape_key_add(name="Bulge")
for v in bulge.data:
    if abs(v.co.z) < 0.4:
        v.co.x *= 1.3
        v.co.y *= 1.3
flat = body.shape_key_add(name="Flat")
for v in flat.data:
    v.co.y *= 0.6

# TRS animation: the lower bone bends; weights animation: Bulge rises and falls.
bend = bpy.data.actions.new("Bend")
rig.animation_data_create().action = bend
pose = rig.pose.bones["Lower"]
pose.rotation_mode = "XYZ"
for frame, angle in ((1, 0.0), (12, 1.2), (24, 0.0)):
    pose.rotation_euler = (angle, 0.0, 0.0)
    pose.keyframe_insert("rotation_euler", frame=frame)
keys = body.data.shape_keys
keys.animation_data_create()
for frame, value in ((1, 0.0), (12, 1.0), (24, 0.0)):
    bulge.value = value
    bulge.keyframe_insert("value", frame=frame)
keys.animation_data.action.name = "BulgeAction"

bpy.ops.export_scene.gltf(filepath=out, export_format="GLB", export_skins=True, export_morph=True,
                          export_animations=True, export_apply=False)
print("exported", out)

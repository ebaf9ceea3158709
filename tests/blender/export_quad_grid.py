# Blender side of test (a): builds a quad grid with two shape keys, flat shading on half of the
# faces (so the exporter splits vertices), and exports it as glTF.
# Usage: blender -b --factory-startup --python export_quad_grid.py -- OUT.glb
import sys

import numpy as np
np.bool = bool  # Debian's numpy dropped np.bool, Blender 3.4's glTF add-on still uses it

import bpy

out = sys.argv[sys.argv.index("--") + 1]
NX, NY, STEP = 6, 5, 0.1

bpy.ops.wm.read_factory_settings(use_empty=True)
verts = [(i * STEP, j * STEP, 0.0) for j in range(NY + 1) for i in range(NX + 1)]
faces = [(j * (NX + 1) + i, j * (NX + 1) + i + 1, (j + 1) * (NX + 1) + i + 1, (j + 1) * (NX + 1) + i)
         for j in range(NY) for i in range(NX)]
mesh = bpy.data.meshes.new("grid")
mesh.from_pydata(verts, [], faces)
mesh.update()
for k, poly in enumerate(mesh.polygons):
    poly.use_smooth = k % 2 == 0
obj = bpy.data.objects.new("grid", mesh)
bpy.context.scene.collection.objects.link(obj)

obj.shape_key_add(name="Basis")
smile = obj.shape_key_add(name="Smile")
for v, key in zip(mesh.vertices, smile.data):
    key.co = (v.co.x, v.co.y, v.co.z + v.co.x * v.co.y)
frown = obj.shape_key_add(name="Frown")
for v, key in zip(mesh.vertices, frown.data):
    key.co = (v.co.x + 0.5 * v.co.y, v.co.y, v.co.z)

bpy.ops.export_scene.gltf(filepath=out, export_format="GLB", export_morph=True,
                          export_morph_normal=False, export_apply=False)
print("exported", out)

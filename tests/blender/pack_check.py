# Blender side of test (d): imports a file made by `sculptkit-cli pack` from an OBJ sculpt set and
# checks it against the OBJ files themselves: the shape-key names (the sculpt files' stems, in
# order), every vertex of every key within 1e-5 of its OBJ vertex, a UV layer whose UV at every
# loop is one of the `vt` values the OBJ gives that vertex, and one material slot per `usemtl`
# group holding that group's faces.
# Usage: blender -b --factory-startup --python pack_check.py -- OUT.glb REST.obj SCULPT.obj ...
import os
import sys

import numpy as np
np.bool = bool  # Debian's numpy dropped np.bool, Blender 3.4's glTF add-on still uses it

import bpy
from mathutils import Vector
from mathutils.kdtree import KDTree

TOLERANCE = 1e-5
UV_TOLERANCE = 1e-6


def read_obj(path):
    """Vertices (Blender axes: OBJ is Y-up like glTF), vt values, and faces as (material, corners)
    with corners (vertex, vt) 0-based."""
    vertices, texcoords, faces, materials = [], [], [], []
    material = None
    for line in open(path):
        fields = line.split()
        if not fields:
            continue
        if fields[0] == "v":
            x, y, z = map(float, fields[1:4])
            vertices.append(Vector((x, -z, y)))
        elif fields[0] == "vt":
            texcoords.append((float(fields[1]), float(fields[2]) if len(fields) > 2 else 0.0))
        elif fields[0] == "usemtl":
            material = fields[1]
            if material not in materials:
                materials.append(material)
        elif fields[0] == "f":
            corners = []
            for token in fields[1:]:
                parts = token.split("/")
                corners.append((int(parts[0]) - 1, int(parts[1]) - 1 if len(parts) > 1 and parts[1] else None))
            faces.append((material, corners))
    return vertices, texcoords, faces, materials


failures = []
args = sys.argv[sys.argv.index("--") + 1:]
glb, rest_path, sculpt_paths = args[0], args[1], args[2:]
rest, texcoords, faces, materials = read_obj(rest_path)
sculpts = [read_obj(p)[0] for p in sculpt_paths]
names = [os.path.splitext(os.path.basename(p))[0] for p in sculpt_paths]

bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=glb)
objects = [o for o in bpy.context.scene.objects if o.type == "MESH"]
if len(objects) != 1:
    print(f"FAIL: expected one mesh object, got {len(objects)}")
    sys.exit(1)
mesh = objects[0].data
keys = mesh.shape_keys.key_blocks if mesh.shape_keys else []
if [k.name for k in keys] != ["Basis"] + names:
    failures.append(f"shape keys {[k.name for k in keys]}, expected Basis + {names}")

# Blender vertex → the OBJ vertices at its basis position (coincident OBJ vertices all qualify).
tree = KDTree(len(rest))
for i, co in enumerate(rest):
    tree.insert(co, i)
tree.balance()
candidates = [[i for _, i, _ in tree.find_range(v.co, TOLERANCE)] for v in mesh.vertices]
unmatched = sum(1 for c in candidates if not c)
if unmatched:
    failures.append(f"{unmatched} Blender vertices are at no OBJ vertex of the rest")
covered = set(i for c in candidates for i in c)
if len(covered) != len(rest):
    failures.append(f"{len(rest) - len(covered)} OBJ vertices have no Blender vertex")

# Every key: each Blender vertex within 1e-5 of its OBJ vertex in that sculpt.
if not failures:
    for key, name, sculpt in zip(keys[1:], names, sculpts):
        worst = 0.0
        for v, options in enumerate(candidates):
            co = key.data[v].co
            worst = max(worst, min(max(abs(a - b) for a, b in zip(co, sculpt[i])) for i in options))
        if worst > TOLERANCE:
            failures.append(f"key {name} differs from {name}.obj by {worst}")
        else:
            print(f"key {name} ok (max error {worst:.2e})")

# UVs: every loop's UV is one of the vt values the OBJ gives its vertex.
uvs_of_vertex = {}
for _, corners in faces:
    for v, t in corners:
        if t is not None:
            uvs_of_vertex.setdefault(v, set()).add(texcoords[t])
if len(mesh.uv_layers) != 1:
    failures.append(f"{len(mesh.uv_layers)} UV layers, expected 1")
elif not failures:
    layer = mesh.uv_layers[0].data
    wrong = 0
    for loop in mesh.loops:
        uv = layer[loop.index].uv
        wrong += not any(abs(uv[0] - u) < UV_TOLERANCE and abs(uv[1] - w) < UV_TOLERANCE
                         for i in candidates[loop.vertex_index] for u, w in uvs_of_vertex.get(i, ()))
    if wrong:
        failures.append(f"{wrong} of {len(mesh.loops)} loops have a UV the OBJ does not give their vertex")
    else:
        print(f"UVs ok at all {len(mesh.loops)} loops")

# Materials: one slot per usemtl group, each holding its group's faces (as triangles).
slots = [m.name for m in mesh.materials]
if slots != materials:
    failures.append(f"material slots {slots}, expected {materials}")
else:
    want = {m: 0 for m in materials}
    for material, corners in faces:
        want[material] += len(corners) - 2
    have = {m: 0 for m in materials}
    for polygon in mesh.polygons:
        have[slots[polygon.material_index]] += len(polygon.vertices) - 2
    if have != want:
        failures.append(f"triangles per material {have}, expected {want}")
    else:
        print(f"material slots ok: {len(slots)}")

if failures:
    print("\n".join("FAIL: " + f for f in failures))
    sys.exit(1)
print("pack check passed")

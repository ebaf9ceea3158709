# Blender side of test (b): imports glTF files written by sculptkit and checks every shape key's
# name and vertex positions against the sidecar "<file>.expected" (lines "name x y z", glTF axes).
# Usage: blender -b --factory-startup --python import_check.py -- FILE.glb FILE.gltf ...
import sys

import numpy as np
np.bool = bool  # Debian's numpy dropped np.bool, Blender 3.4's glTF add-on still uses it

import bpy

TOLERANCE = 1e-5
failures = []
for path in sys.argv[sys.argv.index("--") + 1:]:
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=path)
    meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
    if len(meshes) != 1:
        failures.append(f"{path}: expected one mesh object, got {len(meshes)}")
        continue
    mesh = meshes[0].data
    expected = {}
    for line in open(path + ".expected"):
        name, x, y, z = line.split()
        expected.setdefault(name, []).append((float(x), -float(z), float(y)))  # glTF Y-up → Z-up
    keys = mesh.shape_keys.key_blocks if mesh.shape_keys else []
    names = [k.name for k in keys]
    if names != ["Basis"] + [n for n in expected if n != "rest"]:
        failures.append(f"{path}: shape keys {names}, expected Basis + {list(expected)[1:]}")
        continue
    for key in keys:
        want = expected["rest" if key.name == "Basis" else key.name]
        if len(key.data) != len(want):
            failures.append(f"{path}: {key.name} has {len(key.data)} vertices, expected {len(want)}")
            continue
        worst = max(max(abs(a - b) for a, b in zip(p.co, w)) for p, w in zip(key.data, want))
        if worst > TOLERANCE:
            failures.append(f"{path}: {key.name} differs by {worst}")
        else:
            print(f"{path}: {key.name} ok (max error {worst:.2e})")

if failures:
    print("\n".join("FAIL: " + f for f in failures))
    sys.exit(1)
print("all shape keys match")

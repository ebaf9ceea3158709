# Blender side of the transfer round trip: imports a glTF written by `sculptkit-cli transfer` and
# checks that the mesh carries exactly the expected shape keys (names from argv) with finite,
# non-identical positions.
# Usage: blender -b --factory-startup --python transfer_import_check.py -- FILE.glb NAME [NAME ...]
import math
import sys

import numpy as np
np.bool = bool  # Debian's numpy dropped np.bool, Blender 3.4's glTF add-on still uses it

import bpy

args = sys.argv[sys.argv.index("--") + 1:]
path, names = args[0], args[1:]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=path)
meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
failures = []
if len(meshes) != 1:
    failures.append(f"expected one mesh object, got {len(meshes)}")
else:
    keys = meshes[0].data.shape_keys.key_blocks if meshes[0].data.shape_keys else []
    got = [k.name for k in keys]
    if got != ["Basis"] + names:
        failures.append(f"shape keys {got}, expected Basis + {names}")
    for key in keys[1:]:
        moved = max((p.co - b.co).length for p, b in zip(key.data, keys[0].data))
        if not all(math.isfinite(c) for p in key.data for c in p.co) or moved == 0:
            failures.append(f"{key.name}: non-finite or unmoved (max motion {moved})")
        else:
            print(f"{key.name} ok (max motion {moved:.3f})")
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)

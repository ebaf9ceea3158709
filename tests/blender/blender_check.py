# Blender side of the GUI export check: imports the .glb the app exported and checks that Blender
# sees one mesh whose shape keys are Basis + the expected sculpts, in order, each moving its
# vertices as far as sculptkit-cli info reports (an independent reader of the same file).
# Usage: blender -b --factory-startup --python-exit-code 1 --python blender_check.py -- \
#            FILE.glb NAME=MAX_DISPLACEMENT ...
import sys

import numpy as np
np.bool = bool  # Debian's numpy dropped np.bool, Blender 3.4's glTF add-on still uses it

import bpy

RELATIVE_TOLERANCE = 1e-4  # the file stores float32; info prints 6 significant digits

args = sys.argv[sys.argv.index("--") + 1:]
path = args[0]
expected = [(name, float(value)) for name, value in (a.rsplit("=", 1) for a in args[1:])]
failures = []

bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=path)
meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
if len(meshes) != 1:
    failures.append(f"{path}: expected one mesh object, got {len(meshes)}")
else:
    mesh = meshes[0].data
    keys = mesh.shape_keys.key_blocks if mesh.shape_keys else []
    names = [k.name for k in keys]
    want_names = ["Basis"] + [name for name, _ in expected]
    if names != want_names:
        failures.append(f"{path}: shape keys {names}, expected {want_names}")
    else:
        count = len(keys[0].data)
        basis = np.empty(3 * count)
        keys[0].data.foreach_get("co", basis)
        for key, (name, want) in zip(keys[1:], expected):
            co = np.empty(3 * count)
            key.data.foreach_get("co", co)
            got = float(np.max(np.linalg.norm((co - basis).reshape(-1, 3), axis=1)))
            if abs(got - want) > RELATIVE_TOLERANCE * max(want, 1.0):
                failures.append(f"{path}: {name} moves up to {got}, sculptkit-cli info says {want}")
            else:
                print(f"{path}: {name} ok (max displacement {got:.6g}, info {want:.6g})")

if failures:
    print("\n".join("FAIL: " + f for f in failures))
    sys.exit(1)
print(f"blender_check: {len(expected)} shape keys match")

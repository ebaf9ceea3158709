# Blender side of the parts GUI test: imports the character Blender exported and the app's export
# of it after a Bandage of the body's Puff with the eyes locked and the hat hidden, and checks in
# Blender's own import that the eye mesh is unchanged (same keys, same positions) and has no Puff,
# that the hat is unchanged, and that the body's Puff changed.
# Usage: blender -b --factory-startup --python-exit-code 1 --python parts_check.py -- IN.glb OUT.glb
import sys

import numpy as np
np.bool = bool  # Debian's numpy dropped np.bool, Blender 3.4's glTF add-on still uses it

import bpy

source, exported = sys.argv[sys.argv.index("--") + 1:][:2]


def shapes(path):
    """Per mesh object: {key name: world positions (n, 3)} as Blender imports the file."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=path)
    out = {}
    for obj in bpy.context.scene.objects:
        if obj.type != "MESH":
            continue
        keys = obj.data.shape_keys.key_blocks if obj.data.shape_keys else []
        coords = {k.name: np.array([obj.matrix_world @ p.co for p in k.data]) for k in keys}
        if not keys:
            coords["Basis"] = np.array([obj.matrix_world @ v.co for v in obj.data.vertices])
        out[obj.name] = coords
    return out


before, after = shapes(source), shapes(exported)
failures = []
for name in ("EyeL", "EyeR", "Hat"):
    if sorted(after[name]) != sorted(before[name]):
        failures.append(f"{name}: keys {sorted(after[name])}, were {sorted(before[name])}")
        continue
    for key, coords in before[name].items():
        gap = np.abs(after[name][key] - coords).max()
        if gap > 1e-6:
            failures.append(f"{name}: key {key} moved by {gap}")
puff = np.abs(after["Body"]["Puff"] - before["Body"]["Puff"]).max(axis=1)
print(f"Body Puff: {int((puff > 1e-5).sum())} vertices changed, up to {puff.max():.4f}")
if not (puff > 1e-5).any():
    failures.append("the body's Puff did not change")
for f in failures:
    print("FAIL:", f)
print("parts_check:", "failed" if failures else "ok")
sys.exit(1 if failures else 0)

# Blender side of the scene test: imports a reference glTF (Blender's own export) and a file
# sculptkit wrote from it, and compares them object by object in world space (Blender Z-up).
#   edit KEY X Y Z R  every object keeps its world matrix, UV layers, materials and shape-key
#                     set; the basis and every other key are equal to 1e-5; KEY changed, and
#                     only at vertices whose KEY position lies within R of (X, Y, Z).
#   transfer KEYS...  the result is the reference (the transfer target, the source with its body
#                     turned, moved and scaled uniformly) with the listed keys (OBJECT=KEY,KEY)
#                     replaced by the transferred ones: world matrices, UVs, materials, the basis
#                     and the other keys equal to 1e-5; since the target is the source under a
#                     similarity, each transferred key equals the target's own to 1e-4.
# Usage: blender -b --factory-startup --python scene_check.py -- REFERENCE.glb RESULT.glb MODE ...
import sys

import numpy as np
np.bool = bool  # Debian's numpy dropped np.bool, Blender 3.4's glTF add-on still uses it

import bpy
from mathutils import Vector

TOLERANCE = 1e-5
args = sys.argv[sys.argv.index("--") + 1:]
reference_path, result_path, mode = args[:3]
failures = []


def snapshot(path):
    """Per mesh object: world matrix, UV layer names, materials, and world-space key shapes."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=path)
    bpy.context.view_layer.update()
    objects = {}
    for o in bpy.context.scene.objects:
        if o.type != "MESH":
            continue
        keys = o.data.shape_keys.key_blocks if o.data.shape_keys else []
        world = o.matrix_world.copy()
        shapes = {k.name: [world @ d.co for d in k.data] for k in keys}
        if not keys:
            shapes["Basis"] = [world @ v.co for v in o.data.vertices]
        objects[o.name] = {
            "world": world,
            "uvs": [uv.name for uv in o.data.uv_layers],
            "materials": [m.name if m else None for m in o.data.materials],
            "keys": [k.name for k in keys],
            "shapes": shapes,
        }
    return objects


def largest(a, b):
    return max((p - q).length for p, q in zip(a, b)) if a else 0.0


def compare_scene(reference, result):
    if sorted(reference) != sorted(result):
        failures.append(f"objects {sorted(result)}, expected {sorted(reference)}")
        return False
    for name, ref in reference.items():
        res = result[name]
        worst = max(abs(a - b) for ra, rb in zip(ref["world"], res["world"]) for a, b in zip(ra, rb))
        if worst > TOLERANCE:
            failures.append(f"{name}: world matrix differs by {worst}")
        for field in ("uvs", "materials"):
            if ref[field] != res[field]:
                failures.append(f"{name}: {field} {res[field]}, expected {ref[field]}")
        if not ref["uvs"]:
            failures.append(f"{name}: the reference has no UV layer")
        if len(ref["shapes"]["Basis"]) != len(res["shapes"]["Basis"]):
            failures.append(f"{name}: {len(res['shapes']['Basis'])} vertices, expected {len(ref['shapes']['Basis'])}")
            return False
        error = largest(ref["shapes"]["Basis"], res["shapes"]["Basis"])
        if error > TOLERANCE:
            failures.append(f"{name}: basis differs by {error}")
    return True


def check_edit(reference, result, key, center, radius):
    changed_total = 0
    for name, ref in reference.items():
        res = result[name]
        if ref["keys"] != res["keys"]:
            failures.append(f"{name}: shape keys {res['keys']}, expected {ref['keys']}")
            continue
        for k in ref["keys"]:
            a, b = ref["shapes"][k], res["shapes"][k]
            if k != key:
                error = largest(a, b)
                if error > TOLERANCE:
                    failures.append(f"{name}: untouched key {k} differs by {error}")
                continue
            for i, (p, q) in enumerate(zip(a, b)):
                if (p - q).length <= TOLERANCE:
                    continue
                changed_total += 1
                if (p - center).length > radius + TOLERANCE:
                    failures.append(f"{name}: {k} vertex {i} at {tuple(p)} changed outside the selection")
    if changed_total == 0:
        failures.append(f"{key} did not change anywhere")
    print(f"{key}: {changed_total} vertices changed, all inside the selection")


def check_transfer(reference, result, added):
    for name, ref in reference.items():
        res = result[name]
        if res["keys"] != ref["keys"]:
            failures.append(f"{name}: shape keys {res['keys']}, expected {ref['keys']}")
            continue
        for k in ref["keys"]:
            error = largest(ref["shapes"][k], res["shapes"][k])
            limit = 1e-4 if k in added.get(name, []) else TOLERANCE
            if error > limit:
                failures.append(f"{name}: key {k} differs by {error} (limit {limit})")
            else:
                print(f"{name}: {k} ok (max error {error:.2e})")
        for k in added.get(name, []):
            moved = largest(res["shapes"]["Basis"], res["shapes"][k])
            if moved < 1e-3:
                failures.append(f"{name}: transferred key {k} moves nothing ({moved})")


reference = snapshot(reference_path)
result = snapshot(result_path)
if compare_scene(reference, result):
    if mode == "edit":
        key = args[3]
        center = Vector(tuple(float(v) for v in args[4:7]))
        check_edit(reference, result, key, center, float(args[7]))
    elif mode == "transfer":
        added = {}
        for spec in args[3:]:
            name, keys = spec.split("=")
            added[name] = keys.split(",")
        check_transfer(reference, result, added)
    else:
        failures.append(f"unknown mode {mode}")

for failure in failures:
    print("FAIL:", failure)
if failures:
    sys.exit(1)
print("scene check passed:", result_path)

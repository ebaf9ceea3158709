# Blender side of the write-back test: each sculptkit output must import as its input does.
# For every (input, output) pair, both are imported into an empty scene and compared per mesh
# object: shape keys (the input's in their order, new ones only after them), vertex groups, UV
# layers; and the actions (names, and every F-curve of the input's actions still there).
# Prints "FAIL: …" lines (the ctest fails on them) and one "ok" line per pair.
# Usage: blender -b --factory-startup --python writeback_check.py -- IN1 OUT1 [IN2 OUT2 …]
import sys

import numpy as np
np.bool = bool  # Debian's numpy dropped np.bool, Blender 3.4's glTF add-on still uses it

import bpy

args = sys.argv[sys.argv.index("--") + 1:]


def imported(path):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=path)
    objects = {}
    for ob in bpy.data.objects:
        if ob.type != "MESH":
            continue
        keys = [k.name for k in ob.data.shape_keys.key_blocks] if ob.data.shape_keys else []
        objects[ob.name] = {
            "keys": keys,
            "groups": [g.name for g in ob.vertex_groups],
            "uvs": [uv.name for uv in ob.data.uv_layers],
        }
    actions = {a.name: sorted((f.data_path, f.array_index) for f in a.fcurves) for a in bpy.data.actions}
    return objects, actions


failures = 0


def fail(message):
    global failures
    failures += 1
    print("FAIL: " + message)


for source, written in zip(args[0::2], args[1::2]):
    before, before_actions = imported(source)
    after, after_actions = imported(written)
    if sorted(before) != sorted(after):
        fail(f"{written}: objects {sorted(after)} instead of {sorted(before)}")
    for name, b in before.items():
        a = after.get(name)
        if a is None:
            continue
        if a["keys"][:len(b["keys"])] != b["keys"]:
            fail(f"{written}: {name} shape keys {a['keys']} do not start with {b['keys']}")
        if a["groups"] != b["groups"]:
            fail(f"{written}: {name} vertex groups {a['groups']} instead of {b['groups']}")
        if a["uvs"] != b["uvs"]:
            fail(f"{written}: {name} UV layers {a['uvs']} instead of {b['uvs']}")
    for name, curves in before_actions.items():
        if name not in after_actions:
            fail(f"{written}: action {name} is missing")
        elif not set(curves) <= set(after_actions[name]):
            fail(f"{written}: action {name} lost F-curves {sorted(set(curves) - set(after_actions[name]))}")
    print(f"ok {written}: {len(after)} meshes, {len(after_actions)} actions")

sys.exit(1 if failures else 0)

# Blender side of the pose test: Blender is the judge of a corrective made in pose. Imports the
# written file, sets the frame to the end of the action (the bent pose the corrective was made
# in) and the corrective's key to 1: the evaluated mesh (armature modifier after shape keys) must
# equal sculptkit's fixed posed mesh to 1e-5 of its bounding-box diagonal. At the bind pose with
# the key at 0 it must equal the input file evaluated the same way, exactly. The key must come
# after the input's keys, which keep their values.
# Usage: blender -b --factory-startup --python pose_check.py -- INPUT.glb OUTPUT.glb FIXED.obj NAME
import sys

import numpy as np
np.bool = bool  # Debian's numpy dropped np.bool, Blender 3.4's glTF add-on still uses it

import bpy

source, output, fixed_path, name = sys.argv[sys.argv.index("--") + 1:][:4]
failures = []


def load(path):
    """Imports a file alone; returns its mesh object and its armature object."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=path)
    objects = bpy.context.scene.objects
    mesh = [o for o in objects if o.type == "MESH"]
    rig = [o for o in objects if o.type == "ARMATURE"]
    assert len(mesh) == 1 and len(rig) == 1, f"{path}: expected one mesh and one armature"
    return mesh[0], rig[0]


def evaluated(obj):
    """World positions of the evaluated mesh, in glTF axes (Y up)."""
    depsgraph = bpy.context.evaluated_depsgraph_get()
    ev = obj.evaluated_get(depsgraph)
    m = ev.to_mesh()
    world = np.array([tuple(ev.matrix_world @ v.co) for v in m.vertices])
    ev.to_mesh_clear()
    return np.stack([world[:, 0], world[:, 2], -world[:, 1]], axis=1)


def obj_positions(path):
    return np.array([[float(x) for x in line.split()[1:4]] for line in open(path) if line.startswith("v ")])


def bind(obj, rig, key_value):
    rig.data.pose_position = "REST"
    if name in obj.data.shape_keys.key_blocks:
        obj.data.shape_keys.key_blocks[name].value = key_value
    return evaluated(obj)


mesh, rig = load(source)
input_bind = bind(mesh, rig, 0.0)
input_keys = [(k.name, k.value) for k in mesh.data.shape_keys.key_blocks]

mesh, rig = load(output)
keys = [(k.name, k.value) for k in mesh.data.shape_keys.key_blocks]
if [k[0] for k in keys] != [k[0] for k in input_keys] + [name]:
    failures.append(f"shape keys {keys}: expected the input's {input_keys} then {name}")
elif any(abs(a[1] - b[1]) > 1e-7 for a, b in zip(keys, input_keys)):
    failures.append(f"shape key values {keys} differ from the input's {input_keys}")

action = rig.animation_data.action if rig.animation_data else None
if action is None:
    failures.append("the armature has no action after import")
else:
    frame = int(round(action.frame_range[1]))
    bpy.context.scene.frame_set(frame)
    mesh.data.shape_keys.key_blocks[name].value = 1.0
    posed = evaluated(mesh)
    fixed = obj_positions(fixed_path)
    diagonal = np.linalg.norm(fixed.max(axis=0) - fixed.min(axis=0))
    # Blender may split vertices (one per glTF vertex): each is matched to its nearest fixed vertex;
    # the fixed vertices lie much further apart than the tolerance, so a match is unambiguous.
    distance = np.sqrt(((posed[:, None, :] - fixed[None, :, :]) ** 2).sum(axis=2))
    nearest = distance.argmin(axis=1)
    worst = distance[np.arange(len(posed)), nearest].max()
    spacing = np.sort(np.sqrt(((fixed[:, None, :] - fixed[None, :, :]) ** 2).sum(axis=2)), axis=1)[:, 1].min()
    print(f"frame {frame}: max distance to the fixed posed mesh {worst:.3e} = {worst / diagonal:.3e} of the "
          f"diagonal; closest fixed vertices {spacing:.3e} apart")
    if worst > 1e-5 * diagonal:
        failures.append(f"posed mesh differs from sculptkit's fixed mesh by {worst / diagonal:.3e} of the diagonal")
    if len(set(nearest.tolist())) != len(fixed) or spacing < 100 * 1e-5 * diagonal:
        failures.append("the match to the fixed mesh is not one to one")

rest = bind(mesh, rig, 0.0)
if rest.shape != input_bind.shape:
    failures.append(f"bind pose has {len(rest)} vertices, the input {len(input_bind)}")
else:
    difference = np.abs(rest - input_bind).max()
    print(f"bind pose, key at 0: max difference to the input {difference:.3e}")
    if difference != 0:
        failures.append(f"bind pose with the key at 0 differs from the input by {difference:.3e}")

if failures:
    print("\n".join("FAIL: " + f for f in failures))
    sys.exit(1)
print("pose check ok")

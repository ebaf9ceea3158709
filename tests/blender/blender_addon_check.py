# Headless Blender 3.4 drives the sculptkit add-on the way a rigger would and compares every result
# with sculptkit-cli on the same inputs: install + enable from the zip, import the sample arm,
# select the elbow by a vertex group, Bandage, Relax, Live (re-solves on a weight change, with the
# cached factor), Transfer onto the sample target, a connectivity mismatch, and undo.
# The CLI gets Blender's own mesh (its polygons, vertex order and key values, written as exact OBJ),
# so both solve the same problem; keys are float32, so results are compared to 1e-6 relative.
# Undo: operators run from a background script push no undo step of their own, so the test pushes
# the steps the UI pushes around a REGISTER/UNDO operator and checks that undo restores the key.
# Usage: blender -b --factory-startup --python blender_addon_check.py -- ZIP ASSETS CLI WORKDIR
import os
import subprocess
import sys

import numpy as np
np.bool = bool  # Debian's numpy dropped np.bool, Blender 3.4's glTF add-on still uses it

import bpy

ZIP, ASSETS, CLI, WORK = sys.argv[sys.argv.index("--") + 1:]
ARM = os.path.join(ASSETS, "sample_arm.glb")
TARGET = os.path.join(ASSETS, "sample_arm_target.glb")
failures = []


def check(condition, message):
    print(("ok: " if condition else "FAIL: ") + message)
    if not condition:
        failures.append(message)


def cli(*args):
    done = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(done.stderr)


def key_array(key):
    flat = np.empty(len(key.data) * 3, np.float32)
    key.data.foreach_get("co", flat)
    return flat.reshape(-1, 3).astype(np.float64)


def close(blender, cli_output, what):
    expected = sk.load(cli_output).rest
    error = np.abs(blender - expected) / np.maximum(1.0, np.abs(expected))
    check(error.max() <= 1e-6, f"{what} equals the CLI's (max relative error {error.max():.2e})")


def shape_file(obj, positions, name):
    """An OBJ of the object's polygons with these positions (shortest round-trip decimals, so
    exact): the CLI starts from exactly the values the add-on read."""
    path = os.path.join(WORK, name)
    with open(path, "w") as f:
        f.writelines(f"v {x!r} {y!r} {z!r}\n" for x, y, z in positions.tolist())
        f.writelines("f " + " ".join(str(v + 1) for v in p.vertices) + "\n" for p in obj.data.polygons)
    return path


def selection_file(weights, name):
    path = os.path.join(WORK, name)
    with open(path, "w") as f:
        f.writelines(f"{i} {weights[i]!r}\n" for i in np.flatnonzero(weights))
    return f"file:{path}"


def set_group(obj, name, weights):
    group = obj.vertex_groups.get(name) or obj.vertex_groups.new(name=name)
    group.remove(list(range(len(obj.data.vertices))))
    for i in np.flatnonzero(weights):
        group.add([int(i)], float(weights[i]), 'REPLACE')
    return group


def import_gltf(path):
    before = set(bpy.data.objects)
    bpy.ops.import_scene.gltf(filepath=path)
    return next(o for o in bpy.data.objects if o not in before and o.type == 'MESH')


def activate(obj, *selected):
    for o in bpy.context.view_layer.objects:
        o.select_set(o == obj or o in selected)
    bpy.context.view_layer.objects.active = obj


def set_active_key(obj, name):
    obj.active_shape_key_index = obj.data.shape_keys.key_blocks.find(name)


os.makedirs(WORK, exist_ok=True)
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.preferences.addon_install(filepath=ZIP, overwrite=True)
bpy.ops.preferences.addon_enable(module="sculptkit_blender")
import sculptkit_blender.engine as engine  # noqa: E402  (exists once installed)
import sculptkit_blender.live as live  # noqa: E402
sk = engine.sculptkit()
check(os.path.dirname(os.path.dirname(sk.__file__)) == os.path.dirname(engine.__file__),
      f"the package is the add-on's own copy ({sk.__file__})")
check(hasattr(bpy.types, "VIEW3D_PT_sculptkit"), "the Sculpt Processing panel is registered")

arm = import_gltf(ARM)
arm.name = "arm"
check(len(arm.data.vertices) == sk.load(ARM).num_vertices,
      f"Blender's import has sculptkit's {len(arm.data.vertices)} welded vertices")
rest = key_array(arm.data.shape_keys.reference_key)
rest_file = shape_file(arm, rest, "arm_rest.obj")
settings = bpy.context.scene.sculptkit
settings.selection = 'GROUP'
settings.vertex_group = "elbow"

# Bandage: the elbow of elbow_bend_135 as soft weights.
bent = key_array(arm.data.shape_keys.key_blocks["elbow_bend_135"])
distance = np.linalg.norm(bent - np.array([30.0, 0.0, 0.0]), axis=1)
set_group(arm, "elbow", np.clip(1 - distance / 9.0, 0, 1))
weights = engine.group_weights(arm, "elbow")  # as Blender stores them (float32)
check(np.count_nonzero(weights) > 100, f"the elbow group holds {np.count_nonzero(weights)} vertices")
selection = selection_file(weights, "elbow.txt")
activate(arm)
set_active_key(arm, "elbow_bend_135")
bpy.ops.ed.undo_push(message="before Bandage")
check(bpy.ops.sculptkit.bandage() == {'FINISHED'}, "Bandage finished")
bpy.ops.ed.undo_push(message="Bandage")
bandaged = key_array(arm.data.shape_keys.key_blocks["elbow_bend_135"])
bent_file = shape_file(arm, bent, "bent.obj")
cli("bandage", "--mesh", bent_file, "--rest", rest_file, "--select", selection,
    "-o", os.path.join(WORK, "bandage.obj"))
close(bandaged, os.path.join(WORK, "bandage.obj"), "Bandage")
check(np.abs(bandaged - bent).max() > 0.1, "Bandage moved the elbow")

bpy.ops.ed.undo()
arm = bpy.data.objects["arm"]  # undo reloads the data: fetch everything again
settings = bpy.context.scene.sculptkit
check(np.array_equal(key_array(arm.data.shape_keys.key_blocks["elbow_bend_135"]), bent),
      "undo restores the bandaged key")

# No group named: the active vertex group, named in the report line.
settings.vertex_group = ""
arm.vertex_groups.active_index = arm.vertex_groups["elbow"].index
check(engine.selection_label(arm, settings) == " with the active vertex group 'elbow'",
      f"the report names the active group: '{engine.selection_label(arm, settings)}'")
check(bpy.ops.sculptkit.bandage() == {'FINISHED'}, "Bandage with the active group finished")
check(np.array_equal(key_array(arm.data.shape_keys.key_blocks["elbow_bend_135"]), bandaged),
      "Bandage with the active group equals Bandage with the group named")
bpy.ops.ed.undo_push(message="Bandage with the active group")
bpy.ops.ed.undo()
arm = bpy.data.objects["arm"]
settings = bpy.context.scene.sculptkit
check(np.array_equal(key_array(arm.data.shape_keys.key_blocks["elbow_bend_135"]), bent),
      "undo restores the key bandaged with the active group")
settings.vertex_group = "elbow"

# A failing solve (the selection covers the whole arm) reports and leaves the key bit for bit.
set_group(arm, "everything", np.ones(len(arm.data.vertices)))
settings.vertex_group = "everything"
try:
    bpy.ops.sculptkit.bandage()
    check(False, "Bandage of the whole arm must fail")
except RuntimeError as error:
    check("selection" in str(error), f"failure reported: {str(error).strip()}")
check(np.array_equal(key_array(arm.data.shape_keys.key_blocks["elbow_bend_135"]), bent),
      "the failed Bandage left the key untouched")
settings.vertex_group = "elbow"

# Relax on elbow_bend_90, same group, explicit and implicit.
settings.iterations = 10
for solver in ('EXPLICIT', 'IMPLICIT'):
    settings.relax_solver = solver
    set_active_key(arm, "elbow_bend_90")
    before = key_array(arm.data.shape_keys.key_blocks["elbow_bend_90"])
    check(bpy.ops.sculptkit.relax() == {'FINISHED'}, f"Relax ({solver}) finished")
    relaxed = key_array(arm.data.shape_keys.key_blocks["elbow_bend_90"])
    out = os.path.join(WORK, f"relax_{solver}.obj")
    cli("relax", "--rest", rest_file, "--mesh", shape_file(arm, before, f"relax_in_{solver}.obj"),
        "--select", selection, "--iterations", 10, "--solver", solver.lower(), "-o", out)
    close(relaxed, out, f"Relax ({solver})")
    check(np.abs(relaxed - before).max() > 1e-4, f"Relax ({solver}) moved the elbow")

# Bandage in edit mode on the selected vertices (weight 1): the operator syncs the selection,
# writes the key outside edit mode and returns to edit mode.
settings.selection = 'SELECTED'
set_active_key(arm, "elbow_bend_90_shoulder_45")
posed = key_array(arm.data.shape_keys.key_blocks["elbow_bend_90_shoulder_45"])
hard = (weights > 0).astype(np.float64)
for elements in (arm.data.polygons, arm.data.edges):  # the import selects everything
    elements.foreach_set("select", np.zeros(len(elements), bool))
arm.data.vertices.foreach_set("select", hard.astype(bool))
bpy.ops.object.mode_set(mode='EDIT')
check(bpy.ops.sculptkit.bandage() == {'FINISHED'} and arm.mode == 'EDIT',
      "Bandage on the edit-mode selection finished, still in edit mode")
bpy.ops.object.mode_set(mode='OBJECT')
cli("bandage", "--mesh", shape_file(arm, posed, "posed.obj"), "--rest", rest_file,
    "--select", selection_file(hard, "selected.txt"), "-o", os.path.join(WORK, "selected.obj"))
close(key_array(arm.data.shape_keys.key_blocks["elbow_bend_90_shoulder_45"]),
      os.path.join(WORK, "selected.obj"), "Bandage of the selected vertices")
settings.selection = 'GROUP'

# Live: on, it solves once; a weight change (a brush stroke) re-solves with the cached factor.
set_active_key(arm, "elbow_bend_135")
settings.live_tool = 'BANDAGE'
settings.live = True
check(live.solves() == 1, f"Live solved when switched on ({live.status()})")
solver_before = engine.solvers_for(sk, arm).bandage
painted = weights.copy()
inside = np.flatnonzero(weights > 0.2)
painted[inside] = np.minimum(1.0, weights[inside] * 1.5)  # same free set, new soft weights
set_group(arm, "elbow", painted)
bpy.context.view_layer.update()  # what a paint stroke triggers: the depsgraph update handler
check(live.solves() == 2, f"Live re-solved after the weight change ({live.status()})")
check(engine.solvers_for(sk, arm).bandage is solver_before, "Live kept the cached solver")
check("solve_only" in live.status(), f"the re-solve reused the factor: {live.status()}")
bpy.context.view_layer.update()
check(live.solves() == 2, "no re-solve without a weight change")
live_key = key_array(arm.data.shape_keys.key_blocks["elbow_bend_135"])
cli("bandage", "--mesh", bent_file, "--rest", rest_file,
    "--select", selection_file(engine.group_weights(arm, "elbow"), "painted.txt"),
    "-o", os.path.join(WORK, "live.obj"))
close(live_key, os.path.join(WORK, "live.obj"), "Live Bandage")
settings.live = False
set_group(arm, "elbow", weights)
bpy.context.view_layer.update()
check(live.solves() == 0 and np.array_equal(
    key_array(arm.data.shape_keys.key_blocks["elbow_bend_135"]), live_key),
    "Live off: weight changes leave the key alone")

# Transfer every arm key onto the sample target.
target = import_gltf(TARGET)
target.name = "target"
arm_keys = [k.name for k in arm.data.shape_keys.key_blocks][1:]
shapes = {k: key_array(arm.data.shape_keys.key_blocks[k]) for k in arm_keys}
target_rest = engine.rest_positions(target.data)
activate(target, arm)
check(bpy.ops.sculptkit.transfer() == {'FINISHED'}, "Transfer finished")
got = [k.name for k in target.data.shape_keys.key_blocks]
check(all(name in got for name in arm_keys), f"the target has the transferred keys {got}")
sculpt_args = []
for name, shape in shapes.items():
    sculpt_args += ["--sculpt", shape_file(arm, shape, f"{name}.obj")]
cli("transfer", "--source-rest", rest_file, *sculpt_args,
    "--target-rest", shape_file(target, target_rest, "target_rest.obj"),
    "--out-dir", os.path.join(WORK, "transferred"))
for name in arm_keys:
    close(key_array(target.data.shape_keys.key_blocks[name]),
          os.path.join(WORK, "transferred", f"{name}.obj"), f"Transfer of {name}")

# A connectivity mismatch is reported with the CLI's message and writes nothing.
bpy.ops.mesh.primitive_cube_add()
cube = bpy.context.active_object
cube.shape_key_add(name="Basis")
cube.shape_key_add(name="bump")
keys_before = [k.name for k in target.data.shape_keys.key_blocks]
activate(target, cube)
try:
    bpy.ops.sculptkit.transfer()
    check(False, "Transfer from a cube must fail")
except RuntimeError as error:
    check(f"{cube.name}: connectivity differs from {target.name}" in str(error),
          f"mismatch reported: {str(error).strip()}")
check([k.name for k in target.data.shape_keys.key_blocks] == keys_before,
      "the failed Transfer added no key")

print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)

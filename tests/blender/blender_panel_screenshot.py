# Blender (with a window, under Xvfb) takes a screenshot of the Sculpt Processing panel: the add-on
# installed from the zip, the sample arm with its elbow group in weight paint mode after a Bandage
# of elbow_bend_135, the panel (its tab visible in the sidebar) opened as a popup.
# Usage: xvfb-run -s "-screen 0 1600x1000x24" blender --factory-startup --python
#        blender_panel_screenshot.py -- ZIP ARM.glb OUT.png
import sys

import numpy as np
np.bool = bool  # Debian's numpy dropped np.bool, Blender 3.4's glTF add-on still uses it

import bpy

ZIP, ARM, OUT = sys.argv[sys.argv.index("--") + 1:]


def setup():
    bpy.ops.preferences.addon_install(filepath=ZIP, overwrite=True)
    bpy.ops.preferences.addon_enable(module="sculptkit_blender")
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    bpy.ops.import_scene.gltf(filepath=ARM)
    arm = next(o for o in bpy.data.objects if o.type == 'MESH')
    bpy.context.view_layer.objects.active = arm
    arm.select_set(True)
    arm.show_only_shape_key = True  # show the active key, not the mix
    keys = arm.data.shape_keys.key_blocks
    arm.active_shape_key_index = keys.find("elbow_bend_135")
    flat = np.empty(len(arm.data.vertices) * 3, np.float32)
    keys["elbow_bend_135"].data.foreach_get("co", flat)
    distance = np.linalg.norm(flat.reshape(-1, 3) - np.array([30.0, 0.0, 0.0]), axis=1)
    group = arm.vertex_groups.new(name="elbow")
    for i in np.flatnonzero(distance < 9.0):
        group.add([int(i)], float(1 - distance[i] / 9.0), 'REPLACE')
    settings = bpy.context.scene.sculptkit
    settings.selection = 'GROUP'
    settings.vertex_group = "elbow"
    bpy.ops.sculptkit.bandage()
    return arm


def frame(arm):
    window = bpy.context.window_manager.windows[0]
    area = max((a for a in window.screen.areas), key=lambda a: a.width * a.height)
    area.type = 'VIEW_3D'
    space = area.spaces.active
    space.show_region_ui = True
    region = next(r for r in area.regions if r.type == 'WINDOW')
    with bpy.context.temp_override(window=window, area=area, region=region):
        bpy.ops.view3d.view_axis(type='FRONT')
        bpy.ops.view3d.view_selected()
        bpy.ops.object.mode_set(mode='WEIGHT_PAINT')
    return window, area


def open_panel(window, area):
    """Blender 3.4 has no API to pick the sidebar's tab, and a background-less Xvfb session gets
    no pointer events, so the panel is opened as Blender's own popup of the same panel class."""
    region = next(r for r in area.regions if r.type == 'WINDOW')
    with bpy.context.temp_override(window=window, area=area, region=region):
        bpy.ops.wm.call_panel(name="VIEW3D_PT_sculptkit", keep_open=True)


def shoot(window, area):
    with bpy.context.temp_override(window=window, area=area):
        bpy.ops.screen.screenshot(filepath=OUT)
    print("wrote", OUT)
    bpy.ops.wm.quit_blender()


def start():
    arm = setup()
    window, area = frame(arm)
    bpy.app.timers.register(lambda: open_panel(window, area), first_interval=1.0)
    bpy.app.timers.register(lambda: shoot(window, area), first_interval=4.0)


bpy.context.preferences.view.show_splash = False
bpy.app.timers.register(start, first_interval=1.0)

"""Live Bandage / Relax: while on, every change of the selection weights (painting the vertex
group in weight paint mode, or selecting in object mode) re-solves the active key from the shape
it had when Live was switched on, with the cached factor."""
import bpy
import numpy as np
from bpy.app.handlers import persistent

from . import engine, tools


class LiveState:
    def __init__(self, obj, key, tool):
        self.object_name, self.key_name, self.tool = obj.name, key.name, tool
        self.input = engine.key_positions(key)  # the shape every live solve starts from
        self.weights = None
        self.solves = 0
        self.note = "waiting for a weight change"


_state = None


def status():
    """One line for the panel: what Live is doing."""
    if _state is None:
        return ""
    return f"{_state.tool.title()} on '{_state.key_name}': {_state.note} ({_state.solves} solves)"


def solves():
    return _state.solves if _state else 0


def start(context):
    global _state
    obj = context.active_object
    try:
        key = tools.active_key(obj)
    except ValueError as error:
        _state = None
        context.scene.sculptkit.live_note = str(error)
        return
    _state = LiveState(obj, key, context.scene.sculptkit.live_tool)
    context.scene.sculptkit.live_note = ""
    if on_depsgraph_update not in bpy.app.handlers.depsgraph_update_post:
        bpy.app.handlers.depsgraph_update_post.append(on_depsgraph_update)
    update(context.scene)


def stop():
    global _state
    _state = None
    if on_depsgraph_update in bpy.app.handlers.depsgraph_update_post:
        bpy.app.handlers.depsgraph_update_post.remove(on_depsgraph_update)


def update(scene):
    """Re-solves when the weights differ from the last solve's; returns True when it solved."""
    state = _state
    obj = scene.objects.get(state.object_name) if state else None
    if obj is None or obj.mode == 'EDIT' or obj.data.shape_keys is None:
        return False  # edit mode keeps its own copy of the keys: wait until it is left
    key = obj.data.shape_keys.key_blocks.get(state.key_name)
    settings = scene.sculptkit
    try:
        weights = engine.selection_weights(obj, settings)
        if state.weights is not None and np.array_equal(weights, state.weights):
            return False
        state.weights = weights
        sk = engine.sculptkit(tools.addon_module_path(bpy.context))
        result, state.note = tools.solve(sk, obj, settings, state.tool, state.input, weights)
    except Exception as error:  # a handler must not raise: show it in the panel instead
        state.note = f"error: {error}"
        return False
    engine.set_key_positions(key, result)
    state.solves += 1
    return True


@persistent
def on_depsgraph_update(scene, _depsgraph):
    update(scene)


def toggled(settings, context):
    """Update callback of the Live property."""
    if settings.live:
        start(context)
    else:
        stop()

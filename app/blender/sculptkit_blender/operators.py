"""The add-on's operators: Bandage, Relax and Transfer. Each is undoable, reports failures with
self.report and writes keys only after every solve succeeded."""
import bpy

from . import engine, tools


class _ObjectMode:
    """Leaves edit mode for the block (syncing the selection, keeping the written key) and
    returns to it afterwards."""

    def __init__(self, obj):
        self.obj = obj
        self.was_edit = obj is not None and obj.mode == 'EDIT'

    def __enter__(self):
        if self.was_edit:
            bpy.ops.object.mode_set(mode='OBJECT')

    def __exit__(self, *exc):
        if self.was_edit:
            bpy.ops.object.mode_set(mode='EDIT')
        return False


def _run_shape_tool(operator, context, tool):
    obj = context.active_object
    settings = context.scene.sculptkit
    with _ObjectMode(obj):
        try:
            sk = engine.sculptkit(tools.addon_module_path(context))
            key = tools.active_key(obj)
            shape = engine.key_positions(key)
            weights = engine.selection_weights(obj, settings)
            label = engine.selection_label(obj, settings)
            if not weights.any():
                raise ValueError("nothing selected: select vertices or paint the vertex group")
            result, note = tools.solve(sk, obj, settings, tool, shape, weights)
        except Exception as error:  # the UI boundary: every failure becomes one report line
            operator.report({'ERROR'}, str(error))
            return {'CANCELLED'}
        engine.set_key_positions(key, result)
    operator.report({'INFO'}, f"{tool.title()} on '{key.name}'{label}: {note}")
    return {'FINISHED'}


def _mesh_poll(context):
    obj = context.active_object
    return obj is not None and obj.type == 'MESH'


class _ShapeToolOperator:
    """The shared part of the shape-key tools: `tool` names the one _run_shape_tool runs"""
    bl_options = {'REGISTER', 'UNDO'}
    tool = ''

    @classmethod
    def poll(cls, context):
        return _mesh_poll(context)

    def execute(self, context):
        return _run_shape_tool(self, context, self.tool)


class SCULPTKIT_OT_bandage(_ShapeToolOperator, bpy.types.Operator):
    """Replace the selection of the active shape key by the smooth fill of Pixar's Bandage"""
    bl_idname = "sculptkit.bandage"
    bl_label = "Bandage"
    tool = 'BANDAGE'


class SCULPTKIT_OT_relax(_ShapeToolOperator, bpy.types.Operator):
    """Relax the selection of the active shape key towards the rest shape's detail and spans"""
    bl_idname = "sculptkit.relax"
    bl_label = "Relax"
    tool = 'RELAX'


class SCULPTKIT_OT_transfer(bpy.types.Operator):
    """Transfer the shape keys of the selected object onto the active one (same connectivity)"""
    bl_idname = "sculptkit.transfer"
    bl_label = "Transfer Shape Keys"
    bl_options = {'REGISTER', 'UNDO'}

    @classmethod
    def poll(cls, context):
        return _mesh_poll(context) and context.mode == 'OBJECT'

    def execute(self, context):
        target = context.active_object
        sources = [o for o in context.selected_objects if o != target and o.type == 'MESH']
        if len(sources) != 1:
            self.report({'ERROR'}, "select exactly one source mesh besides the active target")
            return {'CANCELLED'}
        try:
            sk = engine.sculptkit(tools.addon_module_path(context))
            shapes = tools.transfer(sk, sources[0], target, context.scene.sculptkit)
        except Exception as error:  # the UI boundary: every failure becomes one report line
            self.report({'ERROR'}, str(error))
            return {'CANCELLED'}
        tools.write_keys(target, shapes)
        self.report({'INFO'}, f"transferred {len(shapes)} shape keys from '{sources[0].name}' "
                              f"onto '{target.name}'")
        return {'FINISHED'}


classes = (SCULPTKIT_OT_bandage, SCULPTKIT_OT_relax, SCULPTKIT_OT_transfer)

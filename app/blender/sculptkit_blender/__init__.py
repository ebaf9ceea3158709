"""sculptkit in Blender: Pixar's Sculpt Transfer, Bandage and Relax on shape keys, in the 3D
Viewport's sidebar ("Sculpt Processing" tab). The sculptkit module ships inside this add-on's
folder (build/blender/sculptkit_blender.zip) or is found through the add-on preferences."""
bl_info = {
    "name": "sculptkit: Sculpt Processing",
    "author": "sculptkit",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Sidebar > Sculpt Processing",
    "description": "Sculpt Transfer, Bandage and Relax (Pixar, SIGGRAPH 2020) on shape keys",
    "category": "Rigging",
}

import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, IntProperty, StringProperty

from . import engine, live, operators, tools


class SculptkitPreferences(bpy.types.AddonPreferences):
    bl_idname = __package__

    module_path: StringProperty(
        name="Module folder", subtype='DIR_PATH',
        update=lambda self, _context: register_settings(self.module_path),
        description="Folder holding the sculptkit package, used when the add-on does not carry its own "
                    "copy (e.g. a sculptkit build's build/python)")

    def draw(self, _context):
        self.layout.prop(self, "module_path")


# The add-on's own properties; the tool settings are added from sculptkit.tool_settings().
class SculptkitSettings(bpy.types.PropertyGroup):
    selection: EnumProperty(
        name="Selection", default='GROUP',
        items=[('SELECTED', "Selected Vertices", "Selected vertices, weight 1 (edit mode)"),
               ('GROUP', "Vertex Group", "A vertex group as soft weights (weight paint mode)")])
    vertex_group: StringProperty(name="Group",
                                 description="Vertex group holding the weights (none: the active group)")
    live: BoolProperty(name="Live", update=live.toggled,
                       description="Re-solve the active key whenever the weights change")
    live_tool: EnumProperty(name="Live Tool", default='BANDAGE',
                            items=[('BANDAGE', "Bandage", ""), ('RELAX', "Relax", "")])
    live_note: StringProperty()
    only_checked: BoolProperty(name="Only Checked Keys",
                               description="Transfer only the source keys whose checkbox is on")
    mask_group: StringProperty(name="Mask", description="Target vertex group blending with its rest")


# (property, tool, setting, label): the tool settings the panel shows, their defaults, ranges and
# help read from the sculptkit module when the add-on is registered.
TOOL_PROPERTIES = (
    ("power", "bandage", "power", "Power"),
    ("laplacian", "bandage", "laplacian", "Laplacian"),
    ("keep_volume", "bandage", "keep_volume", "Keep Volume"),
    ("iterations", "relax", "iterations", "Iterations"),
    ("alpha", "relax", "alpha", "Rest Influence"),
    ("step", "relax", "step", "Step"),
    ("volume", "relax", "volume", "Volume"),
    ("relax_solver", "relax", "solver", "Solver"),
    ("pin_border", "relax", "pin_border", "Pin Border"),
    ("method", "transfer", "method", "Method"),
)
_INT_LIMIT = 2 ** 31 - 1


def tool_property(setting, label):
    """The bpy property of a sculptkit setting: its default and range (the soft range as the
    slider's), enum items named by the setting's choices in upper case."""
    kind, help_text = setting["type"], setting["help"][:1].upper() + setting["help"][1:]
    if kind == "bool":
        return BoolProperty(name=label, default=setting["default"], description=help_text)
    if kind == "str":
        items = [(c.upper(), c.capitalize(), help_text) for c in setting["choices"]]
        return EnumProperty(name=label, default=setting["default"].upper(), items=items,
                            description=help_text)
    # Blender's bounds are inclusive: an open lower end takes the slider's lower end.
    low = setting["soft_min"] if setting["min_exclusive"] else setting["min"]
    if kind == "int":
        bounds = [int(max(-_INT_LIMIT, min(_INT_LIMIT, x)))
                  for x in (low, setting["max"], setting["soft_min"], setting["soft_max"])]
        return IntProperty(name=label, default=setting["default"], min=bounds[0], max=bounds[1],
                           soft_min=bounds[2], soft_max=bounds[3], description=help_text)
    return FloatProperty(name=label, default=setting["default"], min=low, max=setting["max"],
                         soft_min=setting["soft_min"], soft_max=setting["soft_max"],
                         description=help_text)


def add_tool_properties(sk):
    """Adds the TOOL_PROPERTIES to SculptkitSettings from the module's settings tables."""
    tables = {tool: {s["name"]: s for s in settings} for tool, settings in sk.tool_settings().items()}
    for prop, tool, name, label in TOOL_PROPERTIES:
        SculptkitSettings.__annotations__[prop] = tool_property(tables[tool][name], label)


class VIEW3D_PT_sculptkit(bpy.types.Panel):
    bl_space_type = 'VIEW_3D'
    bl_region_type = 'UI'
    bl_category = "Sculpt Processing"
    bl_label = "Sculpt Processing"

    def draw(self, context):
        layout = self.layout
        settings = context.scene.sculptkit
        obj = context.active_object
        if "power" not in SculptkitSettings.__annotations__:
            layout.label(text="sculptkit module not found: set its folder in the add-on preferences")
            return
        layout.prop(settings, "selection")
        if settings.selection == 'GROUP' and obj is not None:
            layout.prop_search(settings, "vertex_group", obj, "vertex_groups")

        box = layout.box()
        box.label(text="Bandage")
        row = box.row(align=True)
        row.prop(settings, "power")
        row.prop(settings, "laplacian", text="")
        box.prop(settings, "keep_volume")
        box.operator("sculptkit.bandage")

        box = layout.box()
        box.label(text="Relax")
        box.prop(settings, "relax_solver")
        col = box.column(align=True)
        col.prop(settings, "iterations")
        col.prop(settings, "alpha")
        col.prop(settings, "step")
        col.prop(settings, "volume")
        box.prop(settings, "pin_border")
        box.operator("sculptkit.relax")

        box = layout.box()
        row = box.row()
        row.prop(settings, "live", toggle=True)
        row.prop(settings, "live_tool", text="")
        line = live.status() or settings.live_note
        if line:
            box.label(text=line)

        box = layout.box()
        box.label(text="Transfer (selected → active)")
        box.prop(settings, "method")
        box.prop(settings, "only_checked")
        if obj is not None:
            box.prop_search(settings, "mask_group", obj, "vertex_groups")
        box.operator("sculptkit.transfer")


classes = (SculptkitPreferences, SculptkitSettings, VIEW3D_PT_sculptkit) + operators.classes


def register_settings(module_path):
    """(Re)registers SculptkitSettings with the tool properties of the sculptkit module found
    beside the add-on or in `module_path`; without one only the add-on's own properties, until
    the preferences' module folder names one."""
    try:
        add_tool_properties(engine.sculptkit(module_path))
    except ImportError as error:
        print(f"sculptkit: {error}")
    if SculptkitSettings.is_registered:
        bpy.utils.unregister_class(SculptkitSettings)
    bpy.utils.register_class(SculptkitSettings)
    bpy.types.Scene.sculptkit = bpy.props.PointerProperty(type=SculptkitSettings)


def register():
    bpy.utils.register_class(SculptkitPreferences)
    register_settings(tools.addon_module_path(bpy.context))
    for cls in classes[2:]:
        bpy.utils.register_class(cls)


def unregister():
    live.stop()
    engine.forget_solvers()
    del bpy.types.Scene.sculptkit
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)

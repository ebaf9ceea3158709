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

from . import engine, live, operators


class SculptkitPreferences(bpy.types.AddonPreferences):
    bl_idname = __package__

    module_path: StringProperty(
        name="Module folder", subtype='DIR_PATH',
        description="Folder holding the sculptkit package, used when the add-on does not carry its own "
                    "copy (e.g. a sculptkit build's build/python)")

    def draw(self, _context):
        self.layout.prop(self, "module_path")


class SculptkitSettings(bpy.types.PropertyGroup):
    selection: EnumProperty(
        name="Selection", default='GROUP',
        items=[('SELECTED', "Selected Vertices", "Selected vertices, weight 1 (edit mode)"),
               ('GROUP', "Vertex Group", "A vertex group as soft weights (weight paint mode)")])
    vertex_group: StringProperty(name="Group",
                                 description="Vertex group holding the weights (none: the active group)")
    power: IntProperty(name="Power", default=2, min=1, max=3,
                       description="1 membrane, 2 thin plate, 3 minimal variation")
    laplacian: EnumProperty(
        name="Laplacian", default='POLYGON',
        items=[('POLYGON', "Polygon", "Bunge et al. 2020 polygon Laplacian (cotan on triangles)"),
               ('UNIFORM', "Uniform", "Graph Laplacian over polygon edges")])
    keep_volume: BoolProperty(name="Keep Volume",
                              description="Give every closed part the fill touches its rest volume")
    iterations: IntProperty(name="Iterations", default=20, min=0, max=1000)
    alpha: FloatProperty(name="Rest Influence", default=1.0, min=0.0, max=1.0,
                         description="1 restores the rest detail, 0 is span-aware smoothing")
    step: FloatProperty(name="Step", default=0.5, min=0.01, max=1.0)
    volume: FloatProperty(name="Volume", default=0.0, min=0.0, max=1.0,
                          description="Blend of the surface-constrained step that keeps volume")
    relax_solver: EnumProperty(
        name="Solver", default='EXPLICIT',
        items=[('EXPLICIT', "Explicit", "Jacobi sweeps, best against noise"),
               ('IMPLICIT', "Implicit", "Converged local/global solve, for slid edge loops")])
    pin_border: BoolProperty(name="Pin Border", default=True,
                             description="Hold selected vertices next to unselected ones")
    live: BoolProperty(name="Live", update=live.toggled,
                       description="Re-solve the active key whenever the weights change")
    live_tool: EnumProperty(name="Live Tool", default='BANDAGE',
                            items=[('BANDAGE', "Bandage", ""), ('RELAX', "Relax", "")])
    live_note: StringProperty()
    method: EnumProperty(
        name="Method", default='PIXAR',
        items=[('PIXAR', "Pixar", "Rest-aligned transfer F = R F̄ Rᵀ"),
               ('SP04', "SP04", "Sumner-Popović 2004 (ignores the target's orientation)")])
    only_checked: BoolProperty(name="Only Checked Keys",
                               description="Transfer only the source keys whose checkbox is on")
    mask_group: StringProperty(name="Mask", description="Target vertex group blending with its rest")


class VIEW3D_PT_sculptkit(bpy.types.Panel):
    bl_space_type = 'VIEW_3D'
    bl_region_type = 'UI'
    bl_category = "Sculpt Processing"
    bl_label = "Sculpt Processing"

    def draw(self, context):
        layout = self.layout
        settings = context.scene.sculptkit
        obj = context.active_object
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


def register():
    for cls in classes:
        bpy.utils.register_class(cls)
    bpy.types.Scene.sculptkit = bpy.props.PointerProperty(type=SculptkitSettings)


def unregister():
    live.stop()
    engine.forget_solvers()
    del bpy.types.Scene.sculptkit
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)

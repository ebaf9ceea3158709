"""Blender meshes and shape keys as sculptkit arrays, and one cached solver set per object.

Blender's mesh is already welded and its shape keys are absolute positions, so a mesh maps to a
sculptkit.Topology (polygons as they are) and a key to a float64 (n, 3) array directly. Solvers
are kept per object while its connectivity and rest (the reference key) are unchanged, so a
repeated or live Bandage reuses its factor the way the sculptkit app does.
"""
import importlib
import os
import sys

import bpy
import numpy as np

_module = None


def sculptkit(module_path=""):
    """The sculptkit module: the copy inside this add-on, else one in `module_path`, else one on
    sys.path. Raises ImportError naming where it looked."""
    global _module
    if _module is not None:
        return _module
    try:
        _module = importlib.import_module(__package__ + ".sculptkit")
        return _module
    except ImportError:
        pass
    if module_path:
        folder = os.path.abspath(bpy.path.abspath(module_path))
        if folder not in sys.path:
            sys.path.insert(0, folder)
    try:
        _module = importlib.import_module("sculptkit")
    except ImportError as error:
        raise ImportError("sculptkit module not found beside the add-on, in the add-on preferences' "
                          f"module folder '{module_path}' or on sys.path ({error})") from error
    return _module


def mesh_topology_arrays(mesh):
    """CSR arrays (face_start, face_vertices) of the mesh's polygons, in Blender's order."""
    count = len(mesh.polygons)
    loop_start = np.empty(count, np.int64)
    loop_total = np.empty(count, np.int64)
    mesh.polygons.foreach_get("loop_start", loop_start)
    mesh.polygons.foreach_get("loop_total", loop_total)
    loop_vertex = np.empty(len(mesh.loops), np.int64)
    mesh.loops.foreach_get("vertex_index", loop_vertex)
    face_start = np.zeros(count + 1, np.int64)
    np.cumsum(loop_total, out=face_start[1:])
    loops = np.repeat(loop_start - face_start[:-1], loop_total) + np.arange(face_start[-1])
    return face_start, loop_vertex[loops]


def key_positions(key):
    """The shape key's absolute positions as float64 (n, 3)."""
    flat = np.empty(len(key.data) * 3, np.float32)
    key.data.foreach_get("co", flat)
    return flat.reshape(-1, 3).astype(np.float64)


def mesh_positions(mesh):
    flat = np.empty(len(mesh.vertices) * 3, np.float32)
    mesh.vertices.foreach_get("co", flat)
    return flat.reshape(-1, 3).astype(np.float64)


def set_key_positions(key, positions):
    """Writes every position of the key in one call (the key is never left half-written)."""
    key.data.foreach_set("co", np.ascontiguousarray(positions, np.float32).ravel())
    key.id_data.update_tag()


def rest_positions(mesh):
    """The rest shape: the reference (basis) key, or the mesh's vertices when it has no keys."""
    keys = mesh.shape_keys
    return key_positions(keys.reference_key) if keys else mesh_positions(mesh)


def selected_weights(mesh):
    """1 for every selected vertex, 0 elsewhere."""
    flags = np.zeros(len(mesh.vertices), bool)
    mesh.vertices.foreach_get("select", flags)
    return flags.astype(np.float64)


def chosen_group(obj, group_name):
    """The vertex group named `group_name`, or with no name the object's active one (as Blender's
    own operators take it). Raises ValueError if there is none."""
    group = obj.vertex_groups.get(group_name) if group_name else obj.vertex_groups.active
    if group is None and group_name:
        raise ValueError(f"{obj.name}: has no vertex group named '{group_name}'")
    if group is None:
        raise ValueError(f"{obj.name}: has no active vertex group: add one or name it in Group")
    return group


def group_weights(obj, group_name):
    """The vertex group's weights (0 for vertices outside it); see chosen_group."""
    weights = np.zeros(len(obj.data.vertices), np.float64)
    index = chosen_group(obj, group_name).index
    for vertex in obj.data.vertices:
        for element in vertex.groups:
            if element.group == index:
                weights[vertex.index] = element.weight
    return weights


def selection_weights(obj, settings):
    """The weights the tools use: selected vertices, or a vertex group as soft weights."""
    if settings.selection == 'GROUP':
        return group_weights(obj, settings.vertex_group)
    return selected_weights(obj.data)


def selection_label(obj, settings):
    """How the report line names the weights: '' for the selection, else the vertex group used."""
    if settings.selection != 'GROUP':
        return ""
    active = "" if settings.vertex_group else "active "
    return f" with the {active}vertex group '{chosen_group(obj, settings.vertex_group).name}'"


class Solvers:
    """sculptkit solvers for one object, valid while its connectivity and rest are unchanged."""

    def __init__(self, sk, face_start, face_vertices, rest):
        self.face_start, self.face_vertices, self.rest = face_start, face_vertices, rest
        self.topology = sk.Topology.from_csr(face_start, face_vertices, len(rest))
        self.bandage = None
        self.relax = None

    def matches(self, face_start, face_vertices, rest):
        return (np.array_equal(self.face_start, face_start)
                and np.array_equal(self.face_vertices, face_vertices)
                and np.array_equal(self.rest, rest))

    def bandage_solver(self, sk, power, laplacian, keep_volume):
        """The Bandage solver with these settings; sculptkit decides whether its factor is kept
        (Bandage.reconfigure, the rule of the app's live tool)."""
        if self.bandage is None:
            self.bandage = sk.Bandage(self.topology, self.rest, power=power, laplacian=laplacian,
                                      keep_volume=keep_volume)
        else:
            self.bandage.reconfigure(power=power, laplacian=laplacian, keep_volume=keep_volume)
        return self.bandage

    def relax_solver(self, sk):
        if self.relax is None:
            self.relax = sk.Relax(self.topology, self.rest)
        return self.relax


_solvers = {}


def solvers_for(sk, obj):
    """The cached Solvers of the object, rebuilt when its mesh or rest changed."""
    mesh = obj.data
    face_start, face_vertices = mesh_topology_arrays(mesh)
    rest = rest_positions(mesh)
    cached = _solvers.get(obj.name)
    if cached is None or not cached.matches(face_start, face_vertices, rest):
        cached = Solvers(sk, face_start, face_vertices, rest)
        _solvers[obj.name] = cached
    return cached


def forget_solvers():
    _solvers.clear()

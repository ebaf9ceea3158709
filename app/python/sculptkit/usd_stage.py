"""USD characters for sculptkit on Pixar's own `pxr` (usd-core): read every UsdGeomMesh with its
UsdSkel blend shapes into world-space arrays, and write edited shapes back as a sparse edit of the
original stage (or as an override layer that sublayers it).

Pure Python on pxr and numpy (no sculptkit extension), so the C++ front ends can run it in a
helper process (usd_helper.py) and scripts can import it as `sculptkit.usd_stage`.
"""
import os
import re

import numpy as np
from pxr import Gf, Sdf, Tf, Usd, UsdGeom, UsdSkel, UsdUtils, Vt

USD_EXTENSIONS = (".usd", ".usda", ".usdc", ".usdz")


class UsdError(Exception):
    """A bad stage: the message is one line naming the file, the prim path and the problem."""


class Shape:
    """One bound blend shape of a mesh: offsets (k, 3) float32, point indices (k,) or None."""

    def __init__(self, name, prim, offsets, indices, inbetweens):
        self.name, self.prim = name, prim
        self.offsets, self.indices, self.inbetweens = offsets, indices, inbetweens


class Part:
    """One mesh instance: its prim, local points (n, 3) float32, faces, local-to-world (4, 4)."""

    def __init__(self, prim, points, counts, indices, matrix, shapes):
        self.prim, self.points, self.counts, self.indices = prim, points, counts, indices
        self.matrix, self.shapes = matrix, shapes
        self.first = 0

    def to_world(self, local):
        if np.array_equal(self.matrix, np.eye(4)):
            return local.copy()
        return local @ self.matrix[:3, :3] + self.matrix[3, :3]

    def to_local(self, world):
        return (world - self.matrix[3, :3]) @ np.linalg.inv(self.matrix[:3, :3])


def _value(attr):
    """The attribute's default value, else its earliest time sample (None when unauthored)."""
    value = attr.Get()
    return attr.Get(Usd.TimeCode.EarliestTime()) if value is None else value


def open_stage(path):
    """Opens the stage at `path`; UsdError for a missing/unreadable layer or composition errors."""
    if not os.path.isfile(path):
        raise UsdError(f"{path}: no such file")
    try:
        cached = Sdf.Layer.Find(path)
        if cached:  # in a long-lived process: the file may have been written since
            cached.Reload()
        Sdf.Layer.FindOrOpen(path)
        stage = Usd.Stage.Open(path, Usd.Stage.LoadAll)
    except Tf.ErrorException as e:
        raise UsdError(f"{path}: cannot open the stage: {_first_line(e)}") from None
    for error in stage.GetCompositionErrors():
        raise UsdError(f"{path}: prim <{error.rootSite.path}>: {_first_line(str(error))}")
    return stage


def _first_line(text):
    """The message of a Tf error ("Error in 'f' at line N in file F : 'message'"), else the
    last non-empty line."""
    lines = [line.strip() for line in str(text).splitlines() if line.strip()]
    match = re.search(r" in file \S+ : '(.*?)'?$", " ".join(lines))
    if match:
        return match.group(1).strip()
    return lines[-1] if lines else "unknown error"


def _bind_matrix(prim, cache):
    """World matrix of a mesh's points: bind space (geomBindTransform · skeleton) when skinned."""
    binding = UsdSkel.BindingAPI(prim)
    skeleton = binding.GetInheritedSkeleton()
    bind = binding.GetGeomBindTransformAttr()
    if skeleton and bind and bind.HasAuthoredValue():
        world = Gf.Matrix4d(_value(bind)) * cache.GetLocalToWorldTransform(skeleton.GetPrim())
    else:
        world = cache.GetLocalToWorldTransform(prim)
    return np.array(world, dtype=np.float64).reshape(4, 4)


def _read_shapes(path, prim, num_points):
    binding = UsdSkel.BindingAPI(prim)
    names = list(_value(binding.GetBlendShapesAttr()) or [])
    targets = binding.GetBlendShapeTargetsRel().GetForwardedTargets() if names else []
    where = f"{path}: prim <{prim.GetPath()}>"
    if len(names) != len(targets):
        raise UsdError(f"{where}: skel:blendShapes has {len(names)} names but "
                       f"skel:blendShapeTargets {len(targets)} targets")
    shapes = []
    for name, target in zip(names, targets):
        shape_prim = prim.GetStage().GetPrimAtPath(target)
        if not shape_prim or not shape_prim.IsA(UsdSkel.BlendShape):
            raise UsdError(f"{where}: blend shape target <{target}> is not a UsdSkelBlendShape")
        shapes.append(_read_shape(f"{path}: prim <{target}>", name, shape_prim, num_points))
    return shapes


def _read_shape(where, name, prim, num_points):
    schema = UsdSkel.BlendShape(prim)
    offsets = np.array(_value(schema.GetOffsetsAttr()) or [], dtype=np.float32).reshape(-1, 3)
    raw = _value(schema.GetPointIndicesAttr())
    indices = None if raw is None else np.array(raw, dtype=np.int64)
    expected = num_points if indices is None else len(indices)
    if len(offsets) != expected:
        what = f"{len(indices)} pointIndices" if indices is not None else f"{num_points} points"
        raise UsdError(f"{where}: {len(offsets)} offsets do not match its {what}")
    if indices is not None and len(indices) and (indices.min() < 0 or indices.max() >= num_points):
        raise UsdError(f"{where}: pointIndices out of range for a mesh of {num_points} points")
    inbetweens = [(ib.GetAttr().GetBaseName(), ib.GetWeight()) for ib in schema.GetInbetweens()]
    return Shape(name, prim, offsets, indices, inbetweens)


def _read_part(path, prim, cache):
    mesh = UsdGeom.Mesh(prim)
    where = f"{path}: prim <{prim.GetPath()}>"
    points = np.array(_value(mesh.GetPointsAttr()) or [], dtype=np.float32).reshape(-1, 3)
    counts = np.array(_value(mesh.GetFaceVertexCountsAttr()) or [], dtype=np.int32)
    indices = np.array(_value(mesh.GetFaceVertexIndicesAttr()) or [], dtype=np.int32)
    if counts.sum() != len(indices) or (len(indices) and indices.max() >= len(points)):
        raise UsdError(f"{where}: faceVertexCounts/faceVertexIndices do not match its points")
    matrix = _bind_matrix(prim, cache)
    if (np.linalg.det(matrix[:3, :3]) < 0) != (_value(mesh.GetOrientationAttr()) == "leftHanded"):
        indices = _reverse_faces(counts, indices)
    return Part(prim, points, counts, indices, matrix, _read_shapes(path, prim, len(points)))


def _reverse_faces(counts, indices):
    out = indices.copy()
    start = 0
    for count in counts:
        out[start:start + count] = indices[start:start + count][::-1]
        start += count
    return out


class Character:
    """A stage read as sculptkit sees it: parts in traversal order, world rest, named sculpts."""

    def __init__(self, path, stage, parts):
        self.path, self.stage, self.parts = path, stage, parts
        first = 0
        for part in parts:
            part.first, first = first, first + len(part.points)
        self.rest = np.concatenate([p.to_world(p.points.astype(np.float64)) for p in parts])
        self.names = []
        for part in parts:
            self.names += [s.name for s in part.shapes if s.name not in self.names]
        self.moved = {name: self._moved(name) for name in self.names}

    def sculpt(self, name):
        """The sculpt's full world positions: the rest, with the rows its offsets move."""
        positions = self.rest.copy()
        rows, world = self.moved[name]
        positions[rows] = world
        return positions

    def _moved(self, name):
        """(rows, world positions of those rows) of a sculpt: the vertices its offsets move on
        every mesh that has it (the others stay exactly at rest)."""
        all_rows, all_world = [np.zeros(0, dtype=np.int64)], [np.zeros((0, 3))]
        for part in self.parts:
            for shape in part.shapes:
                if shape.name == name:
                    rows = shape.indices
                    offsets = shape.offsets
                    if rows is None:
                        rows = np.nonzero(np.any(offsets != 0, axis=1))[0]
                        offsets = offsets[rows]
                    local = part.points[rows].astype(np.float64) + offsets.astype(np.float64)
                    all_rows.append(part.first + rows)
                    all_world.append(part.to_world(local))
        return np.concatenate(all_rows), np.concatenate(all_world)

    def notes(self):
        """One line per inbetween: kept untouched, the tools edit the full-weight shape."""
        return [f"{self.path}: prim <{s.prim.GetPath()}>: blend shape '{s.name}' inbetween "
                f"'{name}' (weight {weight:g}) kept untouched"
                for p in self.parts for s in p.shapes for name, weight in s.inbetweens]


def read_character(path):
    """Every UsdGeomMesh under the default prim (the whole stage without one), instance proxies
    included, with its bound blend shapes. Raises UsdError."""
    stage = open_stage(path)
    root = stage.GetDefaultPrim() or stage.GetPseudoRoot()
    cache = UsdGeom.XformCache()
    parts = [_read_part(path, prim, cache)
             for prim in Usd.PrimRange(root, Usd.TraverseInstanceProxies())
             if prim.IsA(UsdGeom.Mesh)]
    if not parts:
        raise UsdError(f"{path}: prim <{root.GetPath()}>: no UsdGeomMesh under it")
    return Character(path, stage, parts)


# ---------------------------------------------------------------------------------------------
# Writing


def _temp_path(out_path):
    """A sibling of out_path with the same extension, so pxr picks the same file format."""
    head, tail = os.path.split(os.path.abspath(out_path))
    stem, ext = os.path.splitext(tail)
    return os.path.join(head, f".{stem}.sk{os.getpid()}{ext}")


def _check_writable_extension(out_path):
    ext = os.path.splitext(out_path)[1].lower()
    if ext == ".usdz":
        raise UsdError(f"{out_path}: writing .usdz is not supported (write .usdc and package it "
                       "with usdzip)")
    if ext not in USD_EXTENSIONS:
        raise UsdError(f"{out_path}: not a USD file name (expected .usd, .usda or .usdc)")


def _editable_prim(stage, path):
    """The prim at `path` of `stage` to author on: an instance proxy's instance is made
    non-instanceable (in the edit target only), so the edit is an override over that prim path,
    never on the prototype."""
    prim = stage.GetPrimAtPath(path)
    if prim.IsInstanceProxy():
        ancestor = prim.GetParent()
        while ancestor.IsInstanceProxy():
            ancestor = ancestor.GetParent()
        ancestor.SetInstanceable(False)
        prim = stage.GetPrimAtPath(path)
    return prim


def _changed_rows(a, b):
    return np.any(a != b, axis=1)


def _stored_offsets(part, sculpt, rest):
    """float32 offsets of world rows `sculpt` over `rest` in the part's space, by the glTF
    writer's rule (stored_delta in core/io/gltf/write.cpp): over a float rest the displacement
    itself, so offsets read from a file go back bit for bit; over a double rest (from OBJ) the
    step between the float sculpt and the float rest."""
    sculpt, rest = part.to_local(sculpt), part.to_local(rest)
    rest32 = rest.astype(np.float32).astype(np.float64)
    step = sculpt.astype(np.float32).astype(np.float64) - rest32
    return np.where(rest32 == rest, sculpt - rest, step).astype(np.float32)


def _edit_offsets(shape, part, old_sculpt, new_sculpt, old_rest, new_rest):
    """New (offsets, indices) of an existing shape: unchanged vertices keep their float32 offset
    bit for bit; None when nothing changed."""
    changed = _changed_rows(old_sculpt, new_sculpt) | _changed_rows(old_rest, new_rest)
    if not changed.any():
        return None
    n = len(part.points)
    dense = np.zeros((n, 3), dtype=np.float32)
    dense[slice(None) if shape.indices is None else shape.indices] = shape.offsets
    dense[changed] = _stored_offsets(part, new_sculpt[changed], new_rest[changed])
    if shape.indices is None:
        return dense, None
    keep = np.zeros(n, dtype=bool)
    keep[shape.indices] = True
    keep |= changed & np.any(dense != 0, axis=1)
    rows = np.nonzero(keep)[0]
    return dense[rows], rows


def _new_offsets(part, sculpt, rest):
    """Offsets of a new blend shape, sparse when that is smaller (16 bytes a moved point against
    12 a point); None when the sculpt leaves the part at rest."""
    changed = _changed_rows(sculpt, rest)
    if not changed.any():
        return None
    dense = np.zeros((len(part.points), 3), dtype=np.float32)
    dense[changed] = _stored_offsets(part, sculpt[changed], rest[changed])
    rows = np.nonzero(changed)[0]
    if 16 * len(rows) < 12 * len(dense):
        return dense[rows], rows
    return dense, None


def _set_shape(schema, offsets, indices, old_indices):
    schema.CreateOffsetsAttr().Set(Vt.Vec3fArray.FromNumpy(offsets))
    if indices is not None and (old_indices is None or not np.array_equal(indices, old_indices)):
        schema.CreatePointIndicesAttr().Set(Vt.IntArray.FromNumpy(indices.astype(np.int32)))


def _unique_child(prim, name):
    base = Tf.MakeValidIdentifier(name)
    child, k = base, 1
    while prim.GetChild(child):
        child, k = f"{base}_{k}", k + 1
    return prim.GetPath().AppendChild(child)


def _apply_edits(character, stage, rest, sculpts):
    """Authors the changes of (rest, sculpts) against `character` on the stage's edit target."""
    for part in character.parts:
        rows = slice(part.first, part.first + len(part.points))
        old_rest, new_rest = character.rest[rows], rest[rows]
        prim = None
        if _changed_rows(old_rest, new_rest).any():
            prim = _editable_prim(stage, part.prim.GetPath())
            points = part.points.copy()
            changed = _changed_rows(old_rest, new_rest)
            points[changed] = part.to_local(new_rest[changed]).astype(np.float32)
            UsdGeom.Mesh(prim).GetPointsAttr().Set(Vt.Vec3fArray.FromNumpy(points))
        for shape in part.shapes:
            if shape.name not in sculpts:
                continue
            edit = _edit_offsets(shape, part, character.sculpt(shape.name)[rows],
                                 sculpts[shape.name][rows], old_rest, new_rest)
            if edit is not None:
                prim = prim or _editable_prim(stage, part.prim.GetPath())
                target = _editable_prim(stage, shape.prim.GetPath())
                _set_shape(UsdSkel.BlendShape(target), edit[0], edit[1], shape.indices)
        _append_new_shapes(part, stage, prim, sculpts, rows, new_rest)


def _append_new_shapes(part, stage, prim, sculpts, rows, new_rest):
    known = {s.name for s in part.shapes}
    for name, positions in sculpts.items():
        if name in known:
            continue
        new = _new_offsets(part, positions[rows], new_rest)
        if new is None:
            continue
        prim = prim or _editable_prim(stage, part.prim.GetPath())
        path = _unique_child(prim, name)
        _set_shape(UsdSkel.BlendShape.Define(stage, path), new[0], new[1], None)
        binding = UsdSkel.BindingAPI(prim) if prim.HasAPI(UsdSkel.BindingAPI) \
            else UsdSkel.BindingAPI.Apply(prim)
        names = list(_value(binding.GetBlendShapesAttr()) or [])
        binding.CreateBlendShapesAttr().Set(Vt.TokenArray(names + [name]))
        binding.CreateBlendShapeTargetsRel().AddTarget(path, Usd.ListPositionBackOfAppendList)


def _check_sizes(character, rest, where):
    if rest.shape != character.rest.shape:
        raise UsdError(f"{where}: the document has {len(rest)} vertices but "
                       f"{character.path} has {len(character.rest)}")


def _reanchor(layer, old_dir, new_dir):
    """Rewrites the relative asset paths of a layer moved from old_dir to new_dir."""
    if os.path.abspath(old_dir) == os.path.abspath(new_dir):
        return

    def move(asset):
        if not asset or os.path.isabs(asset) or "://" in asset \
                or not os.path.exists(os.path.join(old_dir, asset)):
            return asset
        return os.path.relpath(os.path.join(old_dir, asset), new_dir)

    UsdUtils.ModifyAssetPaths(layer, move)


def write_edit(in_path, out_path, rest, sculpts):
    """Writes the stage at in_path with the edits of (rest, sculpts) to out_path (atomic). The
    edits go to a copy of the root layer (in out_path's format, asset paths re-anchored), never
    to the input's layers."""
    _check_writable_extension(out_path)
    character = read_character(in_path)
    _check_sizes(character, rest, out_path)
    temp = _temp_path(out_path)
    try:
        if not character.stage.GetRootLayer().Export(temp):
            raise UsdError(f"{out_path}: cannot write the layer")
        layer = Sdf.Layer.FindOrOpen(temp)
        _reanchor(layer, os.path.dirname(os.path.abspath(in_path)),
                  os.path.dirname(os.path.abspath(out_path)))
        _apply_edits(character, Usd.Stage.Open(layer), rest, sculpts)
        layer.Save()
        os.replace(temp, out_path)
    finally:
        if os.path.exists(temp):
            os.remove(temp)


def _copy_stage_metadata(source, layer):
    """Stage metadata (defaultPrim, time codes, upAxis, metersPerUnit, ...) is read from the root
    layer only, so the override layer repeats the input's."""
    for key in source.pseudoRoot.ListInfoKeys():
        if key not in ("subLayers", "subLayerOffsets", "primChildren", "documentation"):
            layer.pseudoRoot.SetInfo(key, source.pseudoRoot.GetInfo(key))


def write_layer(in_path, out_path, rest, sculpts):
    """Writes the edits as a sparse override layer at out_path that sublayers in_path (atomic)."""
    _check_writable_extension(out_path)
    character = read_character(in_path)
    _check_sizes(character, rest, out_path)
    temp = _temp_path(out_path)
    try:
        layer = Sdf.Layer.CreateNew(temp)
        layer.subLayerPaths.append(os.path.relpath(os.path.abspath(in_path),
                                                   os.path.dirname(os.path.abspath(out_path))))
        _copy_stage_metadata(character.stage.GetRootLayer(), layer)
        stage = Usd.Stage.Open(layer)
        _apply_edits(character, stage, rest, sculpts)
        layer.Save()
        os.replace(temp, out_path)
    finally:
        if os.path.exists(temp):
            os.remove(temp)


def write_new(out_path, rest, sculpts, parts, counts, indices):
    """A new stage: one UsdGeomMesh per part (name, first, count) under a SkelRoot /Root, each
    sculpt a UsdSkelBlendShape bound to the meshes it moves (sparse where smaller). Atomic."""
    _check_writable_extension(out_path)
    temp = _temp_path(out_path)
    try:
        stage = Usd.Stage.CreateNew(temp)
        UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.y)  # glTF: +Y up, metres
        UsdGeom.SetStageMetersPerUnit(stage, 1.0)
        root = UsdSkel.Root.Define(stage, "/Root")
        stage.SetDefaultPrim(root.GetPrim())
        face_parts = _face_parts(parts, counts, indices)
        for k, (name, first, count) in enumerate(parts):
            _define_mesh(stage, root.GetPrim(), name, first, count, counts, indices,
                         face_parts == k, rest, sculpts)
        stage.GetRootLayer().Save()
        os.replace(temp, out_path)
    finally:
        if os.path.exists(temp):
            os.remove(temp)


def _face_parts(parts, counts, indices):
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(np.int64)
    first_vertex = indices[starts] if len(starts) else np.zeros(0, dtype=np.int64)
    bounds = np.array([first for _, first, _ in parts])
    return np.searchsorted(bounds, first_vertex, side="right") - 1


def _define_mesh(stage, parent, name, first, count, counts, indices, faces, rest, sculpts):
    mesh = UsdGeom.Mesh.Define(stage, _unique_child(parent, name))
    rows = slice(first, first + count)
    starts = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
    corner = np.concatenate([np.arange(starts[f], starts[f + 1]) for f in np.nonzero(faces)[0]]) \
        if faces.any() else np.zeros(0, dtype=np.int64)
    mesh.CreatePointsAttr().Set(Vt.Vec3fArray.FromNumpy(rest[rows].astype(np.float32)))
    mesh.CreateFaceVertexCountsAttr().Set(Vt.IntArray.FromNumpy(counts[faces].astype(np.int32)))
    mesh.CreateFaceVertexIndicesAttr().Set(
        Vt.IntArray.FromNumpy((indices[corner] - first).astype(np.int32)))
    mesh.CreateSubdivisionSchemeAttr().Set(UsdGeom.Tokens.none)
    identity = np.diag([1.0, 1.0, 1.0, 1.0])
    part = Part(mesh.GetPrim(), rest[rows].astype(np.float32), None, None, identity, [])
    _append_new_shapes(part, stage, None, sculpts, rows, rest[rows])

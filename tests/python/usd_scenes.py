"""USD test stages built with pxr itself, and the comparison of two stages that the write-back
tests rely on (every attribute value and time sample, relationships, metadata, layer stack)."""
import os

import numpy as np
from pxr import Gf, Sdf, Usd, UsdGeom, UsdSkel, Vt

GRID = 12  # quads per side of the body grid


def grid(n, size, bump):
    """An (n+1)² point grid in the XY plane, x symmetric about 0, with a smooth z bump."""
    t = np.linspace(-size, size, n + 1)
    x, y = np.meshgrid(t, t)
    z = bump * np.cos(x / size * 1.5) * np.cos(y / size * 1.5)
    points = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1).astype(np.float32)
    faces = [[j * (n + 1) + i, j * (n + 1) + i + 1, (j + 1) * (n + 1) + i + 1, (j + 1) * (n + 1) + i]
             for j in range(n) for i in range(n)]
    return points, faces


def define_mesh(stage, path, points, faces):
    mesh = UsdGeom.Mesh.Define(stage, path)
    mesh.CreatePointsAttr(Vt.Vec3fArray.FromNumpy(points))
    mesh.CreateFaceVertexCountsAttr([len(f) for f in faces])
    mesh.CreateFaceVertexIndicesAttr([i for f in faces for i in f])
    mesh.CreateSubdivisionSchemeAttr(UsdGeom.Tokens.none)
    return mesh


def add_blend_shape(stage, mesh_path, name, offsets, indices=None):
    shape = UsdSkel.BlendShape.Define(stage, mesh_path.AppendChild(name))
    shape.CreateOffsetsAttr(Vt.Vec3fArray.FromNumpy(offsets.astype(np.float32)))
    if indices is not None:
        shape.CreatePointIndicesAttr(Vt.IntArray.FromNumpy(np.asarray(indices, dtype=np.int32)))
    return shape


def bind_shapes(prim, names, paths):
    binding = UsdSkel.BindingAPI.Apply(prim)
    binding.CreateBlendShapesAttr(Vt.TokenArray(names))
    binding.CreateBlendShapeTargetsRel().SetTargets(paths)
    return binding


def write_hat(path):
    """An asset referenced by the character: a small mesh with one blend shape."""
    stage = Usd.Stage.CreateNew(path)
    hat = UsdGeom.Xform.Define(stage, "/Hat")
    stage.SetDefaultPrim(hat.GetPrim())
    points, faces = grid(4, 0.3, 0.1)
    mesh = define_mesh(stage, "/Hat/HatMesh", points, faces)
    flop = np.zeros_like(points)
    flop[:, 2] = 0.05 * (points[:, 0] + 0.3)
    add_blend_shape(stage, mesh.GetPath(), "hatFlop", flop)
    bind_shapes(mesh.GetPrim(), ["hatFlop"], [mesh.GetPath().AppendChild("hatFlop")])
    stage.GetRootLayer().Save()


def body_shapes(points):
    """The body's three blend shapes: smile (dense), blink (sparse), jaw (with an inbetween)."""
    smile = np.zeros_like(points)
    smile[:, 2] = 0.2 * np.exp(-((points[:, 0] ** 2 + (points[:, 1] + 0.5) ** 2) / 0.2))
    blink_rows = np.nonzero((points[:, 1] > 0.4) & (points[:, 1] < 0.8))[0]
    blink = np.zeros((len(blink_rows), 3), dtype=np.float32)
    blink[:, 1] = -0.1
    jaw = np.zeros_like(points)
    jaw[:, 1] = np.minimum(points[:, 1], 0) * 0.3
    jaw[:, 2] = np.where(points[:, 1] < -0.3, 0.15, 0.0)
    return smile, (blink, blink_rows), jaw


def write_character(directory, name="character.usda"):
    """The character stage: SkelRoot with a skinned body (three blend shapes, one sparse, one
    with an inbetween) under nested transforms, two instances of a prop, a variant set, a
    referenced hat asset, time samples; mirror-symmetric about x = 0. Returns its path."""
    hat_path = os.path.join(directory, "hat.usda")
    write_hat(hat_path)
    path = os.path.join(directory, name)
    stage = Usd.Stage.CreateNew(path)
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.y)
    stage.SetStartTimeCode(1)
    stage.SetEndTimeCode(10)
    root = UsdSkel.Root.Define(stage, "/Character")
    stage.SetDefaultPrim(root.GetPrim())
    root.AddTranslateOp().Set(Gf.Vec3d(0, 2, 0))

    skel = UsdSkel.Skeleton.Define(stage, "/Character/Skel")
    skel.CreateJointsAttr(["root"])
    skel.CreateBindTransformsAttr(Vt.Matrix4dArray([Gf.Matrix4d(1)]))
    skel.CreateRestTransformsAttr(Vt.Matrix4dArray([Gf.Matrix4d(1)]))
    anim = UsdSkel.Animation.Define(stage, "/Character/Skel/Anim")
    anim.CreateBlendShapesAttr(["smile", "blink", "jaw"])
    weights = anim.CreateBlendShapeWeightsAttr()
    for frame in (1, 5, 10):
        weights.Set(Vt.FloatArray([frame / 10, 0.0, 1 - frame / 10]), frame)
    UsdSkel.BindingAPI.Apply(skel.GetPrim()).CreateAnimationSourceRel().SetTargets([anim.GetPath()])

    body_xf = UsdGeom.Xform.Define(stage, "/Character/BodyGroup")
    body_xf.AddRotateYOp().Set(30.0)
    body_xf.AddScaleOp().Set(Gf.Vec3f(2, 2, 2))
    points, faces = grid(GRID, 1.0, 0.3)
    body = define_mesh(stage, "/Character/BodyGroup/Body", points, faces)
    body.AddTranslateOp().Set(Gf.Vec3d(0.5, 0, 0))
    st = UsdGeom.PrimvarsAPI(body).CreatePrimvar("st", Sdf.ValueTypeNames.TexCoord2fArray,
                                                 UsdGeom.Tokens.faceVarying)
    st.Set(Vt.Vec2fArray([Gf.Vec2f(float(i % 7) / 7, float(i % 5) / 5) for i in range(4 * GRID * GRID)]))
    color = body.CreateDisplayColorPrimvar()
    for frame, c in ((1, 0.2), (10, 0.8)):
        color.Set(Vt.Vec3fArray([Gf.Vec3f(c, c, c)]), frame)
    smile, (blink, blink_rows), jaw = body_shapes(points)
    add_blend_shape(stage, body.GetPath(), "smile", smile)
    add_blend_shape(stage, body.GetPath(), "blink", blink, blink_rows)
    jaw_shape = add_blend_shape(stage, body.GetPath(), "jaw", jaw)
    jaw_shape.CreateInbetween("half").SetOffsets(Vt.Vec3fArray.FromNumpy((0.4 * jaw).astype(np.float32)))
    jaw_shape.GetInbetween("half").SetWeight(0.5)
    binding = bind_shapes(body.GetPrim(), ["smile", "blink", "jaw"],
                          [body.GetPath().AppendChild(n) for n in ("smile", "blink", "jaw")])
    binding.CreateSkeletonRel().SetTargets([skel.GetPath()])
    binding.CreateGeomBindTransformAttr(Gf.Matrix4d(1).SetTranslate(Gf.Vec3d(0, 0.25, 0)))
    binding.CreateJointIndicesPrimvar(constant=True).Set([0])
    binding.CreateJointWeightsPrimvar(constant=True).Set([1.0])

    variants = body.GetPrim().GetVariantSets().AddVariantSet("lod")
    for variant in ("high", "low"):
        variants.AddVariant(variant)
        variants.SetVariantSelection(variant)
        with variants.GetVariantEditContext():
            body.GetPrim().CreateAttribute("sk:lod", Sdf.ValueTypeNames.String).Set(variant)
    variants.SetVariantSelection("high")

    prop_points, prop_faces = grid(2, 0.1, 0.0)
    proto = UsdGeom.Xform.Define(stage, "/PropAsset")
    define_mesh(stage, "/PropAsset/Button", prop_points, prop_faces)
    stage.GetRootLayer().GetPrimAtPath("/PropAsset").specifier = Sdf.SpecifierClass
    for k in (1, 2):
        button = UsdGeom.Xform.Define(stage, f"/Character/Props/Button_{k}")
        button.AddTranslateOp().Set(Gf.Vec3d(1.5 if k == 1 else -1.5, 0.5, 0.2))
        button.GetPrim().GetReferences().AddInternalReference(proto.GetPath())
        button.GetPrim().SetInstanceable(True)

    hat = stage.DefinePrim("/Character/Hat")
    hat.GetReferences().AddReference("./hat.usda")
    UsdGeom.Xformable(hat).AddTranslateOp().Set(Gf.Vec3d(0, 2.5, 0))
    stage.GetRootLayer().Save()
    return path


# ---------------------------------------------------------------------------------------------
# Comparing stages


def _attribute_record(attr):
    samples = attr.GetTimeSamples()
    return (str(attr.GetTypeName()), _plain(attr.Get()),
            tuple((t, _plain(attr.Get(t))) for t in samples),
            tuple(sorted((k, str(v)) for k, v in attr.GetAllAuthoredMetadata().items())))


def _plain(value):
    if value is None:
        return None
    try:
        return np.asarray(value).tobytes() + str(type(value)).encode()
    except Exception:
        return str(value)


def stage_record(stage):
    """Everything a user sees in the composed stage: per prim (instance proxies included) its
    type, specifier, metadata, variant selections, every attribute's value and time samples,
    every relationship's targets; and the layer stack."""
    record = {}
    for prim in Usd.PrimRange.Stage(stage, Usd.TraverseInstanceProxies(Usd.PrimAllPrimsPredicate)):
        path = str(prim.GetPath())
        record[path] = ("prim", prim.GetTypeName(), str(prim.GetSpecifier()),
                        prim.IsInstanceable(), tuple(prim.GetAppliedSchemas()),
                        tuple(sorted(prim.GetVariantSets().GetAllVariantSelections().items())))
        for attr in prim.GetAttributes():
            record[str(attr.GetPath())] = _attribute_record(attr)
        for rel in prim.GetRelationships():
            record[str(rel.GetPath())] = ("rel", tuple(str(t) for t in rel.GetTargets()))
    record["<layers>"] = tuple(os.path.basename(layer.realPath) or layer.identifier
                               for layer in stage.GetLayerStack(includeSessionLayers=False))
    record["<stage>"] = (UsdGeom.GetStageUpAxis(stage), stage.GetStartTimeCode(),
                         stage.GetEndTimeCode(), str(stage.GetDefaultPrim().GetPath()))
    return record


def differences(before, after):
    """Keys whose records differ (present in one only, or different values)."""
    return sorted(k for k in set(before) | set(after) if before.get(k) != after.get(k))

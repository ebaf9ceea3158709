"""USD characters through the CLI and the module: stages built with pxr (usd_scenes.py), read in
world/bind space, edited by the tools and written back with everything but the edited blend
shapes unchanged (every attribute value and time sample, relationships, layer stack)."""
import os
import shutil

import numpy as np
import pytest
from pxr import Sdf, Usd, UsdGeom, UsdSkel, UsdUtils, UsdValidation

import sculptkit
import usd_scenes
from conftest import SAMPLE_ARM, SOURCE_DIR, cli_error_line, run_cli

BODY = "/Character/BodyGroup/Body"
NUM_VERTICES = 13 * 13 + 9 + 9 + 25  # body, two prop instances, referenced hat


@pytest.fixture
def character(tmp_path):
    return usd_scenes.write_character(str(tmp_path))


def record(path):
    return usd_scenes.stage_record(Usd.Stage.Open(path))


def offsets(path, shape):
    stage = Usd.Stage.Open(path)  # held: a prim of a released stage is invalid
    schema = UsdSkel.BlendShape(stage.GetPrimAtPath(f"{BODY}/{shape}"))
    return np.array(schema.GetOffsetsAttr().Get()), schema.GetPointIndicesAttr().Get()


def without_root_layer(rec):
    """The record with the root layer's own name left out of the layer stack."""
    rec = dict(rec)
    rec["<layers>"] = rec["<layers>"][1:]
    return rec


def test_load_reads_every_mesh_in_world_and_bind_space(character):
    doc = sculptkit.load(character)
    assert doc.format == "usd" and doc.num_vertices == NUM_VERTICES
    assert doc.sculpt_names == ["smile", "blink", "jaw", "hatFlop"]
    stage = Usd.Stage.Open(character)
    cache = UsdGeom.XformCache()
    # The hat comes through a reference under two nested transforms: its points in world space.
    hat = stage.GetPrimAtPath("/Character/Hat/HatMesh")
    hat_points = np.array(UsdGeom.Mesh(hat).GetPointsAttr().Get(), dtype=np.float64)
    world = cache.GetLocalToWorldTransform(hat)
    expected = np.array([world.Transform(p) for p in hat_points.tolist()])
    np.testing.assert_allclose(doc.rest[-25:], expected, rtol=0, atol=1e-12)
    # The skinned body is in bind space: geomBindTransform then the skeleton's world matrix
    # (its own rotate/scale/translate xform ops do not apply to skinned points).
    body = stage.GetPrimAtPath(BODY)
    points = np.array(UsdGeom.Mesh(body).GetPointsAttr().Get(), dtype=np.float64)
    np.testing.assert_array_equal(doc.rest[:169], points + [0, 2.25, 0])
    # The sparse blink moves exactly its pointIndices; two instances are two parts.
    blink, indices = offsets(character, "blink")
    moved = np.nonzero(np.any(doc.sculpt("blink") != doc.rest, axis=1))[0]
    np.testing.assert_array_equal(moved, np.array(indices))
    buttons = doc.rest[169:187]
    np.testing.assert_allclose(buttons[:9] - buttons[9:], np.tile([3.0, 0, 0], (9, 1)), atol=1e-12)


def test_info_lists_parts_instances_and_inbetweens(character):
    out = run_cli("info", character).stdout
    assert "(USD)" in out and f"vertices:        {NUM_VERTICES}" in out
    assert "/Character/Props/Button_1/Button  9 vertices (instance)" in out
    assert "/Character/Hat/HatMesh  25 vertices" in out
    assert "blend shape 'jaw' inbetween 'half' (weight 0.5) kept untouched" in out


def changed_keys(before, out_path):
    return usd_scenes.differences(without_root_layer(before), without_root_layer(record(out_path)))


def test_bandage_edits_only_that_blend_shape(character, tmp_path):
    before = record(character)
    source_bytes = open(character, "rb").read()
    out = str(tmp_path / "out" / "bandaged.usdc")
    os.makedirs(os.path.dirname(out))
    run_cli("bandage", "--mesh", character, "--sculpt", "smile", "--select", "sphere:0,1.75,0.1,0.45",
            "-o", out)
    assert changed_keys(before, out) == [f"{BODY}/smile.offsets"]
    assert open(character, "rb").read() == source_bytes
    old, _ = offsets(character, "smile")
    new, _ = offsets(out, "smile")
    doc = sculptkit.load(character)
    inside = np.linalg.norm(doc.sculpt("smile")[:169] - [0, 1.75, 0.1], axis=1) <= 0.45
    assert np.any(new[inside] != old[inside])
    np.testing.assert_array_equal(new[~inside], old[~inside])  # bit for bit outside
    # The referenced hat is still read from its asset after the output moved folders.
    assert sculptkit.load(out).num_vertices == NUM_VERTICES


def test_relax_as_override_layer(character, tmp_path):
    before = record(character)
    out = str(tmp_path / "jaw_fix.usda")
    run_cli("relax", "--rest", character, "--mesh", character, "--sculpt", "jaw",
            "--select", "sphere:0,1.5,0.1,0.5", "--layer", out)
    layer = Sdf.Layer.FindOrOpen(out)
    assert list(layer.subLayerPaths) == ["character.usda"]
    after = record(out)
    assert after["<layers>"] == ("jaw_fix.usda",) + before["<layers>"]
    assert usd_scenes.differences(before, without_root_layer(after)) == [f"{BODY}/jaw.offsets"]
    # Sparse: the layer holds the jaw's offsets and nothing else.
    specs = []
    layer.Traverse("/", lambda p: specs.append(str(p)) if p.IsPropertyPath() else None)
    assert specs == [f"{BODY}/jaw.offsets"]
    stage = Usd.Stage.Open(out)
    assert UsdSkel.BlendShape(stage.GetPrimAtPath(f"{BODY}/jaw")).HasInbetween("half")


def test_edit_of_referenced_mesh_is_an_override(character, tmp_path):
    hat_asset = os.path.join(os.path.dirname(character), "hat.usda")
    hat_bytes = open(hat_asset, "rb").read()
    before = record(character)
    out = str(tmp_path / "hat_fix.usda")
    run_cli("bandage", "--mesh", character, "--sculpt", "hatFlop", "--select", "sphere:0,4.5,0,0.2",
            "-o", out)
    assert open(hat_asset, "rb").read() == hat_bytes
    assert changed_keys(before, out) == ["/Character/Hat/HatMesh/hatFlop.offsets"]
    layer = Sdf.Layer.FindOrOpen(out)
    spec = layer.GetPrimAtPath("/Character/Hat/HatMesh/hatFlop")
    assert spec is not None and spec.specifier == Sdf.SpecifierOver


def test_symmetry_split_appends_bound_blend_shapes(character, tmp_path):
    before = record(character)
    out = str(tmp_path / "split.usda")
    run_cli("symmetry", "split", "--mesh", character, "--sculpt", "smile", "--by", "position", "-o", out)
    doc = sculptkit.load(out)
    # Sculpts are read mesh by mesh: the body's new shapes come before the hat's.
    assert doc.sculpt_names == ["smile", "blink", "jaw", "smile_L", "smile_R", "hatFlop"]
    stage = Usd.Stage.Open(out)
    binding = UsdSkel.BindingAPI(stage.GetPrimAtPath(BODY))
    names = list(binding.GetBlendShapesAttr().Get())
    targets = [str(t) for t in binding.GetBlendShapeTargetsRel().GetTargets()]
    assert names[:3] == ["smile", "blink", "jaw"] and targets[:3] == [f"{BODY}/{n}" for n in names[:3]]
    assert len(names) == len(targets)
    for name, target in zip(names, targets):
        assert stage.GetPrimAtPath(target).IsA(UsdSkel.BlendShape), name
    left = doc.sculpt("smile_L") - doc.rest
    right = doc.sculpt("smile_R") - doc.rest
    np.testing.assert_allclose(left + right, doc.sculpt("smile") - doc.rest, atol=1e-6)
    added = [k for k in changed_keys(before, out) if "/smile_" not in k]
    assert added == [f"{BODY}.skel:blendShapeTargets", f"{BODY}.skel:blendShapes"]


def scaled_copy(character, tmp_path, name, scale):
    """A second character: the same stage with the body points scaled (same connectivity)."""
    path = str(tmp_path / name)
    shutil.copy(character, path)
    stage = Usd.Stage.Open(path)
    points = UsdGeom.Mesh(stage.GetPrimAtPath(BODY)).GetPointsAttr()
    points.Set(np.array(points.Get()) * np.array(scale, dtype=np.float32))
    stage.GetRootLayer().Save()
    return path


def test_transfer_onto_many_usd_targets(character, tmp_path):
    targets = [scaled_copy(character, tmp_path, f"hero{k}.usda", (1 + 0.2 * k, 1, 1)) for k in (1, 2)]
    befores = [record(t) for t in targets]
    out_dir = tmp_path / "cast"
    run_cli("transfer", "--source", character, "--target", targets[0], "--target", targets[1],
            "--out-dir", out_dir)
    for target, before in zip(targets, befores):
        out = str(out_dir / os.path.basename(target))
        changed = changed_keys(before, out)
        assert changed and all(k.endswith((".offsets", ".pointIndices")) for k in changed), changed
        doc, source = sculptkit.load(out), sculptkit.load(character)
        assert doc.sculpt_names == source.sculpt_names
        # A sculpt that moves only the hat leaves the scaled body exactly at its rest.
        np.testing.assert_array_equal(doc.sculpt("hatFlop")[:169], doc.rest[:169])


def test_python_save_round_trips_and_edits(character, tmp_path):
    doc = sculptkit.load(character)
    same = str(tmp_path / "same.usda")
    doc.save(same)
    assert changed_keys(record(character), same) == []
    smile = doc.sculpt("smile")
    smile[10] += [0, 0, 0.05]
    doc.set_sculpt("smile", smile)
    edited = str(tmp_path / "edited.usda")
    doc.save(edited)
    assert changed_keys(record(character), edited) == [f"{BODY}/smile.offsets"]
    back = sculptkit.load(edited)
    np.testing.assert_allclose(back.sculpt("smile"), smile, rtol=0, atol=1e-7)
    with pytest.raises(sculptkit.Error, match="refusing to overwrite"):
        doc.save(character)


def compliance(path):
    """usd-core 26 replaced UsdUtils.ComplianceChecker by the UsdValidation validators that
    `usdchecker` runs: every registered validator, the root layer's name left out."""
    validators = UsdValidation.ValidationRegistry().GetOrLoadAllValidators()
    errors = UsdValidation.ValidationContext(validators).Validate(Usd.Stage.Open(path))
    name = os.path.basename(path)
    return {(e.GetName(), e.GetMessage().replace(name, "ROOT")) for e in errors}


def test_compliance_checker_reports_nothing_new(character, tmp_path):
    for args in (("symmetry", "split", "--by", "position"), ("bandage", "--select", "sphere:0,1.75,0.1,0.45")):
        out = str(tmp_path / f"{args[0]}.usda")
        run_cli(*args, "--mesh", character, "--sculpt", "smile", "-o", out)
        assert compliance(out) <= compliance(character)
    layer = str(tmp_path / "layer.usda")
    run_cli("bandage", "--select", "sphere:0,1.75,0.1,0.45", "--mesh", character, "--sculpt", "smile",
            "--layer", layer)
    assert compliance(layer) <= compliance(character)
    converted = str(tmp_path / "arm.usda")
    run_cli("convert", SAMPLE_ARM, converted)
    assert compliance(converted) == set()


def test_convert_gltf_usd_names_and_sparse(tmp_path):
    out = str(tmp_path / "arm.usdc")
    run_cli("convert", SAMPLE_ARM, out)
    arm, doc = sculptkit.load(SAMPLE_ARM), sculptkit.load(out)
    assert doc.sculpt_names == arm.sculpt_names
    np.testing.assert_array_equal(doc.rest, arm.rest)
    for name in arm.sculpt_names:
        np.testing.assert_array_equal(doc.sculpt(name) - doc.rest, arm.sculpt(name) - arm.rest)
    stage = Usd.Stage.Open(out)
    for prim in stage.Traverse():
        if prim.IsA(UsdSkel.BlendShape):
            schema = UsdSkel.BlendShape(prim)
            n = len(UsdGeom.Mesh(prim.GetParent()).GetPointsAttr().Get())
            indices = schema.GetPointIndicesAttr().Get()
            stored = len(indices) if indices is not None else n
            moved = np.count_nonzero(np.any(np.array(schema.GetOffsetsAttr().Get()) != 0, axis=1))
            assert (indices is not None) == (16 * moved < 12 * n), prim.GetPath()
            assert stored >= moved


def ict_dir():
    for path in (os.path.join(SOURCE_DIR, "..", "shared", "data", "ict-facekit"),
                 "/work/shared/data/ict-facekit"):
        if os.path.isdir(path):
            return path
    pytest.skip("ICT FaceKit data not found")


def test_ict_face_gltf_usd_gltf_bit_for_bit(tmp_path):
    ict = ict_dir()
    shapes = ["jawOpen", "eyeBlink_L", "mouthSmile_R", "browDown_R"]
    glb, packed = str(tmp_path / "face.glb"), str(tmp_path / "packed.usda")
    sculpt_args = [a for s in shapes for a in ("--sculpt", os.path.join(ict, s + ".obj"))]
    run_cli("pack", "--rest", os.path.join(ict, "generic_neutral_mesh.obj"), *sculpt_args, "-o", glb)
    run_cli("pack", "--rest", os.path.join(ict, "generic_neutral_mesh.obj"), *sculpt_args, "-o", packed)
    usd, back = str(tmp_path / "face.usdc"), str(tmp_path / "face_back.glb")
    run_cli("convert", glb, usd)
    run_cli("convert", usd, back)
    a, b, c = sculptkit.load(glb), sculptkit.load(usd), sculptkit.load(back)
    for doc in (b, c, sculptkit.load(packed)):
        assert doc.sculpt_names == shapes
        np.testing.assert_array_equal(doc.rest.astype(np.float32), a.rest.astype(np.float32))
        np.testing.assert_array_equal(doc.rest, a.rest)
        for name in shapes:
            np.testing.assert_array_equal((doc.sculpt(name) - doc.rest).astype(np.float32),
                                          (a.sculpt(name) - a.rest).astype(np.float32))
        assert doc.faces == a.faces


def test_usd_to_gltf_warns_about_dropped_inbetweens(character, tmp_path):
    out = str(tmp_path / "character.glb")
    done = run_cli("convert", character, out)
    assert "inbetween 'half'" in done.stderr and "dropped" in done.stderr
    assert sculptkit.load(out).sculpt_names == ["smile", "blink", "jaw", "hatFlop"]


def test_edit_of_an_instance_overrides_that_instance_only(character, tmp_path):
    doc = sculptkit.load(character)
    press = doc.rest.copy()
    press[169 + 9 + 4] += [0, 0, -0.05]  # the centre point of Button_2's instance
    doc.set_sculpt("press", press)
    out = str(tmp_path / "press.usda")
    doc.save(out)
    before, after = record(character), record(out)
    changed = usd_scenes.differences(without_root_layer(before), without_root_layer(after))
    assert changed and all(k.startswith("/Character/Props/Button_2") for k in changed), changed
    stage = Usd.Stage.Open(out)
    assert not stage.GetPrimAtPath("/Character/Props/Button_2").IsInstance()
    assert stage.GetPrimAtPath("/Character/Props/Button_1").IsInstance()
    layer = Sdf.Layer.FindOrOpen(out)
    assert layer.GetPrimAtPath("/Character/Props/Button_2/Button/press").specifier == Sdf.SpecifierDef
    prototype = layer.GetPrimAtPath("/PropAsset/Button")
    assert set(prototype.properties.keys()) == set(
        Sdf.Layer.FindOrOpen(character).GetPrimAtPath("/PropAsset/Button").properties.keys())
    back = sculptkit.load(out)
    np.testing.assert_allclose(back.sculpt("press"), press, rtol=0, atol=1e-7)


def test_refit_writes_the_new_rest_and_offsets(character, tmp_path):
    rest_obj, new_obj = str(tmp_path / "rest.obj"), str(tmp_path / "new_rest.obj")
    run_cli("convert", character, rest_obj)
    new_rest = sculptkit.load(rest_obj).rest.copy()
    new_rest[:169, 0] *= 1.25  # a wider body; props and hat stay
    doc = sculptkit.load(rest_obj)
    doc.rest = new_rest
    doc.save(new_obj)
    out = str(tmp_path / "refit.usda")
    run_cli("refit", "--document", character, "--new-rest", new_obj, "-o", out)
    changed = changed_keys(record(character), out)
    assert f"{BODY}.points" in changed
    # The hat keeps its points; its blend shape is refitted like the others.
    assert all(k.endswith((".offsets", ".pointIndices")) or k == f"{BODY}.points"
               for k in changed), changed
    back = sculptkit.load(out)
    np.testing.assert_allclose(back.rest, new_rest, rtol=0, atol=1e-6)
    assert back.sculpt_names == sculptkit.load(character).sculpt_names


def test_python_tools_on_a_usd_document(character, tmp_path):
    """Bandage, Relax and a transfer through the module, saved with Document.save: exactly the
    three edited blend shapes change, and they equal the module's results (float32)."""
    doc = sculptkit.load(character)
    weights = (np.linalg.norm(doc.rest - [0, 1.75, 0.1], axis=1) <= 0.45).astype(float)
    smile = sculptkit.Bandage(doc.topology, doc.rest).solve(doc.sculpt("smile"), weights)
    jaw = sculptkit.Relax(doc.topology, doc.rest).relax(doc.sculpt("jaw"), weights)
    wider = doc.rest.copy()
    wider[:169, 0] *= 1.1
    blink = sculptkit.TransferTarget(doc.topology, doc.rest).transfer(
        wider, {"blink": doc.sculpt("blink") + (wider - doc.rest)})["blink"]
    for name, shape in (("smile", smile), ("jaw", jaw), ("blink", blink)):
        assert np.abs(shape - doc.sculpt(name)).max() > 1e-4, name
        doc.set_sculpt(name, shape)
    out = str(tmp_path / "tools.usdc")
    doc.save(out)
    changed = changed_keys(record(character), out)
    assert {k for k in changed if not k.endswith(".pointIndices")} == \
        {f"{BODY}/{n}.offsets" for n in ("smile", "jaw", "blink")}, changed
    back = sculptkit.load(out)
    for name, shape in (("smile", smile), ("jaw", jaw), ("blink", blink)):
        np.testing.assert_allclose(back.sculpt(name), shape, rtol=0, atol=1e-6)


def test_usdz_package_reads_like_its_stage(character, tmp_path):
    package = str(tmp_path / "character.usdz")
    assert UsdUtils.CreateNewUsdzPackage(character, package)
    doc, usdz = sculptkit.load(character), sculptkit.load(package)
    assert usdz.sculpt_names == doc.sculpt_names
    np.testing.assert_array_equal(usdz.rest, doc.rest)
    for name in doc.sculpt_names:
        np.testing.assert_array_equal(usdz.sculpt(name), doc.sculpt(name))
    line = cli_error_line("bandage", "--mesh", package, "--sculpt", "smile", "--select",
                          "sphere:0,1.75,0.1,0.45", "-o", str(tmp_path / "out.usdz"))
    assert "writing .usdz is not supported" in line


def test_without_default_prim_the_whole_stage_is_read(tmp_path):
    path = str(tmp_path / "loose.usda")
    stage = Usd.Stage.CreateNew(path)
    points, faces = usd_scenes.grid(2, 1.0, 0.0)
    for k, name in enumerate(("/A/Left", "/B/Right")):
        UsdGeom.Xform.Define(stage, name.rsplit("/", 1)[0]).AddTranslateOp().Set((3.0 * k, 0, 0))
        usd_scenes.define_mesh(stage, name, points, faces)
    stage.GetRootLayer().Save()
    doc = sculptkit.load(path)
    assert doc.num_vertices == 18 and doc.sculpt_names == []
    np.testing.assert_array_equal(doc.rest[9:] - doc.rest[:9], np.tile([3.0, 0, 0], (9, 1)))

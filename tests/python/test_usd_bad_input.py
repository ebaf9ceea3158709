"""Bad USD input: one line naming the file, the prim path and the problem, exit 1, nothing written
(CLI), sculptkit.Error with the same line (module)."""
import os

import pytest
from pxr import Usd, UsdSkel

import sculptkit
import usd_scenes
from conftest import cli_error_line

BODY = "/Character/BodyGroup/Body"


def broken(tmp_path, edit):
    path = usd_scenes.write_character(str(tmp_path))
    stage = Usd.Stage.Open(path)
    edit(stage)
    stage.GetRootLayer().Save()
    return path


def mismatched_offsets(stage):
    shape = UsdSkel.BlendShape(stage.GetPrimAtPath(f"{BODY}/blink"))
    shape.GetPointIndicesAttr().Set(list(shape.GetPointIndicesAttr().Get())[:-3])


def target_not_a_blend_shape(stage):
    UsdSkel.BindingAPI(stage.GetPrimAtPath(BODY)).GetBlendShapeTargetsRel().SetTargets(
        [f"{BODY}/smile", "/Character/Skel", f"{BODY}/jaw"])


def missing_reference(stage):
    hat = stage.GetPrimAtPath("/Character/Hat")
    hat.GetReferences().ClearReferences()
    hat.GetReferences().AddReference("./no_such_hat.usda")


CASES = {
    "mismatch": (mismatched_offsets, f"prim <{BODY}/blink>: 26 offsets do not match its 23 pointIndices"),
    "not_blend_shape": (target_not_a_blend_shape,
                        f"prim <{BODY}>: blend shape target </Character/Skel> is not a UsdSkelBlendShape"),
    "missing_reference": (missing_reference, "prim </Character/Hat>: "),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_stage_is_one_line_and_writes_nothing(case, tmp_path):
    edit, expected = CASES[case]
    path = broken(tmp_path, edit)
    files = sorted(os.listdir(tmp_path))
    out = str(tmp_path / "out.usda")
    line = cli_error_line("bandage", "--mesh", path, "--sculpt", "smile", "--select", "all", "-o", out)
    assert line.startswith(f"{path}: {expected}"), line
    assert sorted(os.listdir(tmp_path)) == files
    with pytest.raises(sculptkit.Error) as error:
        sculptkit.load(path)
    assert str(error.value) == line


def test_missing_reference_names_the_asset(tmp_path):
    path = broken(tmp_path, missing_reference)
    assert "no_such_hat.usda" in cli_error_line("info", path)


def test_unreadable_layer(tmp_path):
    path = str(tmp_path / "garbage.usda")
    with open(path, "wb") as f:
        f.write(b"#usda 1.0\n(\n  this is not usd {{{\n")
    line = cli_error_line("info", path)
    assert line.startswith(f"{path}: cannot open the stage: "), line
    out = str(tmp_path / "out.usdc")
    cli_error_line("convert", path, out)
    assert sorted(os.listdir(tmp_path)) == ["garbage.usda"]


def test_unreadable_sublayer(tmp_path):
    path = usd_scenes.write_character(str(tmp_path))
    with open(tmp_path / "broken.usda", "wb") as f:
        f.write(b"\x00\x01 not a layer")
    stage = Usd.Stage.Open(path)
    stage.GetRootLayer().subLayerPaths.append("./broken.usda")
    stage.GetRootLayer().Save()
    line = cli_error_line("info", path)
    assert line.startswith(f"{path}: ") and "broken.usda" in line, line


def test_write_onto_the_input_is_refused(tmp_path):
    path = usd_scenes.write_character(str(tmp_path))
    before = open(path, "rb").read()
    line = cli_error_line("bandage", "--mesh", path, "--sculpt", "smile", "--select", "all", "-o", path)
    assert "refusing to overwrite" in line
    assert open(path, "rb").read() == before

"""sculptkit.load / Document.save: the sample files, exact round trips and the CLI's rules."""
import os
import shutil

import numpy as np
import pytest

import sculptkit
from conftest import SAMPLE_ARM, cli_error_line, expect_valid_gltf, run_cli

ARM_SCULPTS = ["elbow_bend_90", "elbow_bend_135", "shoulder_raise_60", "elbow_bend_90_shoulder_45"]


def test_load_reads_the_sample_arm_like_the_cli(arm):
    info = run_cli("info", SAMPLE_ARM).stdout
    assert f"{arm.num_vertices}" in info
    assert arm.rest.shape == (arm.num_vertices, 3) and arm.rest.dtype == np.float64
    assert arm.sculpt_names == ARM_SCULPTS
    assert list(arm.sculpts) == ARM_SCULPTS
    assert arm.format == "glb" and arm.path == SAMPLE_ARM
    assert len(arm.faces) == arm.topology.num_faces
    assert arm.topology.same_connectivity(sculptkit.Topology(arm.faces, arm.num_vertices))


def test_obj_round_trip_is_exact(arm, tmp_path):
    path = str(tmp_path / "rest.obj")
    arm.save(path)
    again = sculptkit.load(path)
    assert np.array_equal(again.rest, arm.rest)
    assert again.topology.same_connectivity(arm.topology)


def test_gltf_round_trip_keeps_names_order_and_positions(arm, tmp_path):
    edited = sculptkit.load(SAMPLE_ARM)
    bent = edited.sculpt("elbow_bend_90")
    edited.set_sculpt("elbow_bend_90", bent + 0.25)  # replaced in place
    edited.set_sculpt("extra", edited.rest * 1.01)   # appended
    path = str(tmp_path / "edited.glb")
    assert edited.save(path) == []  # the write's warnings: none for a one-mesh scene
    expect_valid_gltf(path, SAMPLE_ARM)
    again = sculptkit.load(path)
    assert again.sculpt_names == ARM_SCULPTS + ["extra"]
    # glTF stores float32 positions and deltas: a few ulps of coordinates of size ~50.
    assert np.abs(again.sculpt("elbow_bend_90") - (bent + 0.25)).max() < 1e-4
    assert np.abs(again.sculpt("extra") - arm.rest * 1.01).max() < 1e-4
    assert np.abs(again.sculpt("elbow_bend_135") - arm.sculpt("elbow_bend_135")).max() < 1e-4


def test_sculpts_assignment_replaces_all_and_validates_first(tmp_path):
    doc = sculptkit.load(SAMPLE_ARM)
    before = doc.sculpt_names
    with pytest.raises(sculptkit.Error, match="sculpt 'b': expected shape"):
        doc.sculpts = {"a": doc.rest, "b": doc.rest[:10]}
    assert doc.sculpt_names == before  # nothing half-assigned
    doc.sculpts = {"only": doc.rest}
    assert doc.sculpt_names == ["only"]
    doc.remove_sculpt("only")
    assert doc.sculpt_names == []


def test_save_refuses_to_overwrite_the_input_and_leaves_it_intact(tmp_path):
    path = str(tmp_path / "arm.glb")
    shutil.copy(SAMPLE_ARM, path)
    original = open(path, "rb").read()
    doc = sculptkit.load(path)
    doc.set_sculpt("elbow_bend_90", doc.rest)
    with pytest.raises(sculptkit.Error) as error:
        doc.save(path)
    assert str(error.value) == f"{path}: refusing to overwrite the input file (write to another path)"
    assert open(path, "rb").read() == original


def test_failed_save_leaves_no_file(arm, tmp_path):
    path = str(tmp_path / "missing_folder" / "out.glb")
    with pytest.raises(sculptkit.Error, match="out.glb"):
        arm.save(path)
    assert not os.path.exists(path)
    assert os.listdir(tmp_path) == []


def test_load_errors_carry_the_cli_message(tmp_path):
    missing = str(tmp_path / "missing.glb")
    with pytest.raises(sculptkit.Error) as error:
        sculptkit.load(missing)
    assert str(error.value) == cli_error_line("info", missing)
    garbage = tmp_path / "garbage.obj"
    garbage.write_text("v 0 0 0\nv 1 0 0\nf 1 2 7\n")
    with pytest.raises(sculptkit.Error) as error:
        sculptkit.load(str(garbage))
    assert str(error.value) == cli_error_line("info", str(garbage))
    assert str(error.value).startswith(str(garbage) + ":")

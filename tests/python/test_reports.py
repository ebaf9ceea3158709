"""Batch reports load as data: the CSV is a header and one row per (target, shape), read as
written by csv.DictReader; the JSON holds the same rows and the summary."""
import csv
import json
import shutil

from conftest import SAMPLE_ARM, SAMPLE_TARGET, run_cli

SHAPES = ["elbow_bend_90", "shoulder_raise_60"]


def batch(tmp_path, report):
    for name in ("hero", "villain"):
        shutil.copy(SAMPLE_TARGET, tmp_path / f"{name}.glb")
    done = run_cli("transfer", "--source", SAMPLE_ARM, "--target", tmp_path / "hero.glb",
                   "--target", tmp_path / "villain.glb", "--out-dir", tmp_path / "cast",
                   "--only", ",".join(SHAPES), "--report", tmp_path / report)
    return done.stdout


def test_csv_report_is_exactly_the_rows(tmp_path):
    stdout = batch(tmp_path, "cast.csv")
    with open(tmp_path / "cast.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert [(r["target"].rsplit("/", 1)[-1], r["shape"]) for r in rows] == [
        (t, s) for t in ("hero.glb", "villain.glb") for s in SHAPES]
    for row in rows:
        assert None not in row and None not in row.values(), row  # no field beyond the header
        assert float(row["max_displacement"]) >= float(row["rms_displacement"]) > 0
        assert 0 < int(row["held_vertices"]) < 13314
    assert "summary: 2 targets (0 failed, 0 skipped), 4 shapes" in stdout


def test_json_report_has_the_rows_and_the_summary(tmp_path):
    batch(tmp_path, "cast.json")
    with open(tmp_path / "cast.json") as f:
        report = json.load(f)
    assert [r["shape"] for r in report["rows"]] == SHAPES * 2
    summary = report["summary"]
    assert (summary["targets"], summary["failed"], summary["skipped"], summary["shapes"]) == (2, 0, 0, 4)

"""Transfer, Bandage and Relax through the module equal sculptkit-cli's results on the same inputs,
and the Bandage object keeps its factor between calls."""
import numpy as np
import pytest

import sculptkit
from conftest import SAMPLE_ARM, run_cli, soft_sphere_weights, write_weights

ELBOW = (30.0, 0.0, 0.0)


@pytest.fixture
def elbow_weights(arm, tmp_path):
    """Soft weights around the elbow of the bent sculpt, as an array and as a selection file."""
    weights = soft_sphere_weights(arm.sculpt("elbow_bend_135"), ELBOW, 9.0)
    path = str(tmp_path / "elbow.txt")
    write_weights(path, weights)
    return weights, path


def cli_shape(path):
    """The shape a CLI run wrote as OBJ (shortest round-trip decimals: exact doubles)."""
    return sculptkit.load(path).rest


def test_bandage_equals_the_cli(arm, elbow_weights, tmp_path):
    weights, selection = elbow_weights
    for power in (1, 2, 3):
        out = str(tmp_path / f"bandage{power}.obj")
        run_cli("bandage", "--mesh", SAMPLE_ARM, "--sculpt", "elbow_bend_135", "--power", power,
                "--select", f"file:{selection}", "-o", out)
        bandage = sculptkit.Bandage(arm.topology, arm.rest, power=power)
        result = bandage.solve(arm.sculpt("elbow_bend_135"), weights)
        assert result.shape == (arm.num_vertices, 3) and result.dtype == np.float64
        assert np.abs(result - cli_shape(out)).max() <= 1e-12
        assert np.abs(result - arm.sculpt("elbow_bend_135")).max() > 0.1  # it did fill


def test_bandage_keep_volume_and_uniform_equal_the_cli(arm, elbow_weights, tmp_path):
    weights, selection = elbow_weights
    out = str(tmp_path / "kept.obj")
    run_cli("bandage", "--mesh", SAMPLE_ARM, "--sculpt", "elbow_bend_135", "--keep-volume",
            "--laplacian", "uniform", "--select", f"file:{selection}", "-o", out)
    bandage = sculptkit.Bandage(arm.topology, arm.rest, laplacian="uniform", keep_volume=True)
    result = bandage.solve(arm.sculpt("elbow_bend_135"), weights)
    assert bandage.last_stats.volume_steps >= 1
    assert np.abs(result - cli_shape(out)).max() <= 1e-12


def test_bandage_reuses_its_factor(arm, elbow_weights):
    weights, _ = elbow_weights
    bandage = sculptkit.Bandage(arm.topology, arm.rest)
    first = bandage.solve(arm.sculpt("elbow_bend_135"), weights)
    assert bandage.last_stats.update == "refactor"
    assert bandage.last_stats.free_vertices == np.count_nonzero(weights)
    other = arm.sculpt("elbow_bend_90")
    second = bandage.solve(other, weights)  # same region, another shape: back-substitution only
    assert bandage.last_stats.update == "solve_only"
    fresh = sculptkit.Bandage(arm.topology, arm.rest).solve(other, weights)
    assert np.abs(second - fresh).max() <= 1e-12
    grown = weights.copy()
    grown[np.flatnonzero(weights == 0)[:1]] = 0.5  # one more free vertex, no refactor needed
    bandage.solve(other, grown)
    assert bandage.last_stats.update in ("update", "refactor")
    assert bandage.last_stats.added + bandage.last_stats.removed >= 1
    bandage.keep_volume = True  # switching keep volume keeps the factor
    bandage.solve(other, grown)
    assert bandage.last_stats.update == "solve_only"
    assert not np.array_equal(first, second)


def test_bandage_reconfigure_keeps_the_factor_unless_the_energy_changes(arm, elbow_weights):
    """The live tool's reuse rule through Python (what the Blender add-on calls)."""
    weights, _ = elbow_weights
    shape = arm.sculpt("elbow_bend_135")
    bandage = sculptkit.Bandage(arm.topology, arm.rest)
    bandage.solve(shape, weights)
    assert bandage.reconfigure(power=2, laplacian="polygon", keep_volume=True)  # solve-side only
    kept = bandage.solve(shape, weights)
    assert bandage.last_stats.update == "solve_only" and bandage.keep_volume
    expected = sculptkit.Bandage(arm.topology, arm.rest, keep_volume=True).solve(shape, weights)
    assert np.abs(kept - expected).max() <= 1e-12
    assert not bandage.reconfigure(power=3, laplacian="polygon", keep_volume=False)
    rebuilt = bandage.solve(shape, weights)
    assert bandage.last_stats.update == "refactor" and bandage.power == 3
    expected = sculptkit.Bandage(arm.topology, arm.rest, power=3).solve(shape, weights)
    assert np.abs(rebuilt - expected).max() <= 1e-12
    with pytest.raises(sculptkit.Error, match="^bandage: power must be 1, 2 or 3"):
        bandage.reconfigure(power=4, laplacian="polygon", keep_volume=False)


def test_empty_selection_returns_the_shape_with_a_message(arm):
    bandage = sculptkit.Bandage(arm.topology, arm.rest)
    shape = arm.sculpt("elbow_bend_90")
    result = bandage.solve(shape, np.zeros(arm.num_vertices))
    assert np.array_equal(result, shape)
    assert bandage.last_stats.update == "none" and bandage.last_stats.message


@pytest.mark.parametrize("solver,extra", [("explicit", ["--iterations", "12", "--alpha", "0.7"]),
                                          ("implicit", ["--free-border"])])
def test_relax_equals_the_cli(arm, tmp_path, solver, extra):
    shape = arm.sculpt("elbow_bend_90")
    rng = np.random.default_rng(7)
    weights = soft_sphere_weights(shape, ELBOW, 8.0)
    noisy = shape + rng.normal(scale=0.05, size=shape.shape) * (weights > 0)[:, None]
    noisy_doc = sculptkit.load(SAMPLE_ARM)
    noisy_doc.rest = noisy
    mesh = str(tmp_path / "noisy.obj")
    noisy_doc.save(mesh)
    selection = str(tmp_path / "w.txt")
    write_weights(selection, weights)
    out = str(tmp_path / "relaxed.obj")
    run_cli("relax", "--rest", SAMPLE_ARM, "--mesh", mesh, "--select", f"file:{selection}",
            "--solver", solver, *extra, "-o", out)
    relax = sculptkit.Relax(arm.topology, arm.rest)
    kwargs = dict(iterations=12, alpha=0.7) if solver == "explicit" else dict(pin_border=False)
    result = relax.relax(sculptkit.load(mesh).rest, weights, solver=solver, **kwargs)
    assert np.abs(result - cli_shape(out)).max() <= 1e-12
    assert relax.last_stats.moving_vertices > 0
    assert np.abs(result - noisy).max() > 1e-3


def write_obj_shape(doc, positions, path):
    """An OBJ of the document's polygons with these positions (exact decimals)."""
    copy = sculptkit.load(doc.path)
    copy.rest = positions
    copy.save(path)


@pytest.mark.parametrize("method", ["pixar", "sp04"])
def test_transfer_equals_the_cli(arm, arm_target, tmp_path, method):
    names = ["elbow_bend_90", "shoulder_raise_60"]
    source_rest = str(tmp_path / "source_rest.obj")
    target_rest = str(tmp_path / "target_rest.obj")
    write_obj_shape(arm, arm.rest, source_rest)
    write_obj_shape(arm_target, arm_target.rest, target_rest)
    sculpt_files = []
    for name in names:
        sculpt_files += ["--sculpt", str(tmp_path / f"{name}.obj")]
        write_obj_shape(arm, arm.sculpt(name), sculpt_files[-1])
    out_dir = tmp_path / "out"
    run_cli("transfer", "--source-rest", source_rest, *sculpt_files, "--target-rest", target_rest,
            "--out-dir", out_dir, "--method", method)
    target = sculptkit.load(target_rest)
    transfer = sculptkit.TransferTarget(target.topology, target.rest, name=target_rest)
    source = sculptkit.load(source_rest).rest
    shapes = {name: sculptkit.load(str(tmp_path / f"{name}.obj")).rest for name in names}
    result = transfer.transfer(source, shapes, method=method)
    assert list(result) == names
    for name in names:
        assert np.abs(result[name] - cli_shape(str(out_dir / f"{name}.obj"))).max() <= 1e-12
    as_list = transfer.transfer(source, list(shapes.values()), method=method)
    assert all(np.array_equal(a, result[n]) for a, n in zip(as_list, names))


def test_transfer_mask_blends_with_the_target_rest(arm, arm_target):
    transfer = sculptkit.TransferTarget(arm_target.topology, arm_target.rest)
    shapes = {"bend": arm.sculpt("elbow_bend_90")}
    full = transfer.transfer(arm.rest, shapes)["bend"]
    mask = np.full(arm.num_vertices, 0.25)
    masked = transfer.transfer(arm.rest, shapes, mask=mask)["bend"]
    expected = arm_target.rest + 0.25 * (full - arm_target.rest)
    assert np.abs(masked - expected).max() <= 1e-9 * np.abs(full).max()

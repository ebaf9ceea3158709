"""Every class of bad input raises sculptkit.Error with a one-line '<where>: <problem>' message,
never a crash or a silent conversion."""
import numpy as np
import pytest

import sculptkit
from conftest import SAMPLE_ARM, cli_error_line


@pytest.fixture(scope="module")
def grid():
    """A 3×3-vertex quad grid: 4 quads, 9 vertices."""
    faces = [[0, 1, 4, 3], [1, 2, 5, 4], [3, 4, 7, 6], [4, 5, 8, 7]]
    rest = np.array([[x, y, 0.0] for y in range(3) for x in range(3)])
    return sculptkit.Topology(faces), rest


def bad_position_arrays(rest):
    nan = rest.copy()
    nan[5, 1] = np.nan
    inf = rest.copy()
    inf[2, 0] = np.inf
    return [
        (rest.tolist(), "expected a float64 numpy array of shape \\(9, 3\\), got list"),
        (rest.astype(np.float32), "expected dtype float64, got float32"),
        (rest.astype(np.int64), "expected dtype float64, got int64"),
        (rest[:, :2].copy(), "expected shape \\(9, 3\\), got \\(9, 2\\)"),
        (rest[:8].copy(), "expected shape \\(9, 3\\), got \\(8, 3\\)"),
        (rest.ravel().copy(), "expected shape \\(9, 3\\), got \\(27,\\)"),
        (nan, "row 5 is not finite"),
        (inf, "row 2 is not finite"),
    ]


def one_line(error):
    text = str(error.value)
    assert "\n" not in text and ": " in text
    return text


def test_positions_are_validated_everywhere(grid):
    topology, rest = grid
    weights = np.zeros(9)
    weights[4] = 1
    bandage = sculptkit.Bandage(topology, rest)
    relax = sculptkit.Relax(topology, rest)
    target = sculptkit.TransferTarget(topology, rest)
    calls = {
        "rest": lambda a: sculptkit.Bandage(topology, a),
        "shape": lambda a: bandage.solve(a, weights),
        "shape ": lambda a: relax.relax(a, weights),
        "target_rest": lambda a: sculptkit.TransferTarget(topology, a),
        "source_rest": lambda a: target.transfer(a, {"s": rest}),
        "sculpt 's'": lambda a: target.transfer(rest, {"s": a}),
    }
    for where, call in calls.items():
        for bad, problem in bad_position_arrays(rest):
            with pytest.raises(sculptkit.Error, match=f"^{where.strip()}: {problem}$") as error:
                call(bad)
            one_line(error)


def test_weights_are_validated(grid):
    topology, rest = grid
    bandage = sculptkit.Bandage(topology, rest)
    cases = [
        (np.zeros(8), "weights: expected shape \\(9,\\), got \\(8,\\)"),
        (np.zeros((9, 1)), "weights: expected shape \\(9,\\), got \\(9, 1\\)"),
        (np.zeros(9, np.float32), "weights: expected dtype float64, got float32"),
        ([0.0] * 9, "weights: expected a float64 numpy array"),
        (np.full(9, np.nan), "weights: row 0 is not finite"),
    ]
    for bad, message in cases:
        with pytest.raises(sculptkit.Error, match=message):
            bandage.solve(rest, bad)
    out_of_range = np.zeros(9)
    out_of_range[4] = 1.5
    with pytest.raises(sculptkit.Error, match="^selection: "):
        bandage.solve(rest, out_of_range)
    with pytest.raises(sculptkit.Error, match="^selection: "):
        bandage.solve(rest, np.ones(9))  # nothing left to anchor the fill
    with pytest.raises(sculptkit.Error, match="^mask: weights must be in \\[0, 1\\]"):
        sculptkit.TransferTarget(topology, rest).transfer(rest, [rest], mask=np.full(9, 2.0))


def test_face_indices_are_validated():
    with pytest.raises(sculptkit.Error, match="^faces: face 1 uses vertex 9"):
        sculptkit.Topology([[0, 1, 2], [0, 2, 9]], num_vertices=9)
    with pytest.raises(sculptkit.Error, match="^faces: face 0: index -1 at position 2 is out of range"):
        sculptkit.Topology([[0, 1, -1]])
    with pytest.raises(sculptkit.Error, match="^faces: face 0 has fewer than 3 vertices"):
        sculptkit.Topology([[0, 1]])
    with pytest.raises(sculptkit.Error, match="^faces: face 0: expected a one-dimensional"):
        sculptkit.Topology([[0.5, 1, 2]])
    with pytest.raises(sculptkit.Error, match="^faces: expected a sequence"):
        sculptkit.Topology(3)
    with pytest.raises(sculptkit.Error, match="^face_start: must rise from 0"):
        sculptkit.Topology.from_csr([0, 3, 2], [0, 1, 2])


def test_option_names_and_ranges_are_validated(grid):
    topology, rest = grid
    weights = np.zeros(9)
    weights[4] = 1
    with pytest.raises(sculptkit.Error, match="^method: "):
        sculptkit.TransferTarget(topology, rest).transfer(rest, [rest], method="rbf")
    with pytest.raises(sculptkit.Error, match="^laplacian: "):
        sculptkit.Bandage(topology, rest, laplacian="cotangent")
    with pytest.raises(sculptkit.Error, match="^bandage: "):
        sculptkit.Bandage(topology, rest, power=7)
    with pytest.raises(sculptkit.Error, match="^solver: "):
        sculptkit.Relax(topology, rest).relax(rest, weights, solver="fast")
    with pytest.raises(sculptkit.Error):
        sculptkit.Relax(topology, rest).relax(rest, weights, alpha=2.0)
    with pytest.raises(sculptkit.Error, match="^sculpts: expected a dict"):
        sculptkit.TransferTarget(topology, rest).transfer(rest, rest)


def test_connectivity_mismatch_has_the_cli_message(grid, tmp_path):
    topology, rest = grid
    arm = sculptkit.load(SAMPLE_ARM)
    source_rest = str(tmp_path / "arm.obj")
    arm.save(source_rest)
    grid_obj = tmp_path / "grid.obj"
    grid_obj.write_text("".join(f"v {x} {y} {z}\n" for x, y, z in rest) +
                        "".join("f " + " ".join(str(v + 1) for v in f) + "\n" for f in topology.faces))
    message = cli_error_line("transfer", "--source-rest", source_rest, "--sculpt", source_rest,
                             "--target-rest", grid_obj, "--out-dir", tmp_path / "out")
    with pytest.raises(sculptkit.Error) as error:
        sculptkit.check_same_connectivity(sculptkit.load(source_rest).topology,
                                          sculptkit.load(str(grid_obj)).topology,
                                          source_rest, str(grid_obj))
    assert str(error.value) == message

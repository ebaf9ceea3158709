"""Shared fixtures of the sculptkit module tests: the module, the CLI and the sample assets.

ctest sets PYTHONPATH to build/python, SK_CLI to build/bin/sculptkit-cli and SK_SOURCE_DIR.
"""
import os
import subprocess

import numpy as np
import pytest

import sculptkit

SOURCE_DIR = os.path.abspath(os.environ.get("SK_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", "..")))
CLI = os.environ.get("SK_CLI", os.path.join(SOURCE_DIR, "build", "bin", "sculptkit-cli"))
SAMPLE_ARM = os.path.join(SOURCE_DIR, "assets", "sample_arm.glb")
SAMPLE_TARGET = os.path.join(SOURCE_DIR, "assets", "sample_arm_target.glb")


def run_cli(*args, expect_ok=True):
    """Runs sculptkit-cli; returns the completed process (stdout/stderr as text)."""
    done = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, timeout=300)
    if expect_ok:
        assert done.returncode == 0, done.stderr
    return done


def expect_valid_gltf(output, input=None):
    """The Khronos glTF-Validator passes `output`: no error or UNUSED_OBJECT `input` lacks (as
    tests/support's expect_valid_gltf; scripts/install-test-tools.sh installs the validator)."""
    script = os.path.join(SOURCE_DIR, "tests", "tools", "gltf-validator", "validate.mjs")
    args = ["node", script, str(output)] + ([str(input)] if input else [])
    done = subprocess.run(args, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr


def cli_error_line(*args):
    """The one-line message the CLI prints for a failing command, without its prefix."""
    done = run_cli(*args, expect_ok=False)
    assert done.returncode == 1, done.stderr
    prefix = "sculptkit-cli: error: "
    line = done.stderr.strip()
    assert line.startswith(prefix) and "\n" not in line, done.stderr
    return line[len(prefix):]


def write_weights(path, weights):
    """A selection file for --select file:PATH (index, weight; exact decimal round trip)."""
    with open(path, "w") as f:
        for i in np.flatnonzero(weights):
            f.write(f"{i} {weights[i]!r}\n")


def soft_sphere_weights(positions, centre, radius):
    """1 at the centre falling linearly to 0 at the radius (a soft brush)."""
    distance = np.linalg.norm(positions - np.asarray(centre, float), axis=1)
    return np.clip(1.0 - distance / radius, 0.0, 1.0)


@pytest.fixture(scope="session")
def arm():
    return sculptkit.load(SAMPLE_ARM)


@pytest.fixture(scope="session")
def arm_target():
    return sculptkit.load(SAMPLE_TARGET)

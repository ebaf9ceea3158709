"""Document.parts on the character Blender exports (tests/blender/export_scene.py: body, two eyes
sharing one mesh, hat): run by pytest with SK_SCENE naming that export."""
import os

import numpy as np
import sculptkit

SCENE = os.environ["SK_SCENE"]


def test_parts_are_the_scene_nodes_with_their_meshes_and_sculpts():
    doc = sculptkit.load(SCENE)
    parts = doc.parts
    assert [(p.node, p.mesh) for p in parts] == [
        ("Body", "BodyMesh"), ("EyeL", "EyeMesh"), ("EyeR", "EyeMesh"), ("Hat", "HatMesh")]
    # Blender's own vertex counts: a 16×8 UV sphere, an icosphere of 2 subdivisions, a 12-gon cone.
    assert [len(p.vertices) for p in parts] == [114, 42, 42, 13]
    assert [p.sculpts for p in parts] == [["Smile", "Puff"], ["Blink"], ["Blink"], []]
    every = np.concatenate([p.vertices for p in parts])
    assert np.array_equal(np.sort(every), np.arange(doc.num_vertices))


def test_each_sculpt_moves_only_the_parts_that_carry_it():
    doc = sculptkit.load(SCENE)
    for name in doc.sculpt_names:
        moved = np.abs(doc.sculpt(name) - doc.rest).max(axis=1) > 0
        for part in doc.parts:
            if name not in part.sculpts:
                assert not moved[part.vertices].any(), (name, part.node)
        assert moved.any(), name


def test_per_part_weights_bandage_only_that_part():
    doc = sculptkit.load(SCENE)
    body = doc.parts[0]
    rest = doc.rest
    weights = np.zeros(doc.num_vertices)
    top = body.vertices[rest[body.vertices, 1] > np.percentile(rest[body.vertices, 1], 80)]
    weights[top] = 1.0
    puff = doc.sculpt("Puff")
    fixed = sculptkit.Bandage(doc.topology, rest).solve(puff, weights)
    changed = np.abs(fixed - puff).max(axis=1) > 0
    assert changed[top].any()
    changed[top] = False
    assert not changed.any()  # nothing outside the body's weights moved

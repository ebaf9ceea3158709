"""Document's pose API on a skinned glTF tube written here: animations, the posed mesh against
numpy's own skinning (an elbow turned 90° about z), a posed fix stored as a corrective that skins
back to it (exactly zero where the fix does not move), and the refusals."""
import base64
import json

import numpy as np
import pytest

import sculptkit

RINGS, SEGMENTS, ELBOW = 11, 8, 1.0


def write_tube(path, skinned=True):
    x = np.repeat(np.linspace(0, 2, RINGS), SEGMENTS)
    a = np.tile(2 * np.pi * np.arange(SEGMENTS) / SEGMENTS, RINGS)
    rest = np.stack([x, 0.2 * np.cos(a), 0.2 * np.sin(a)], axis=1).astype(np.float32)
    t = np.clip((x - 0.7) / 0.6, 0, 1)
    w = (t * t * (3 - 2 * t)).astype(np.float32)
    tris = []
    for r in range(RINGS - 1):
        for s in range(SEGMENTS):
            p, q = r * SEGMENTS + s, r * SEGMENTS + (s + 1) % SEGMENTS
            tris += [p, q, q + SEGMENTS, p, q + SEGMENTS, p + SEGMENTS]
    half = np.pi / 4
    arrays = [rest, np.array(tris, np.uint32),
              np.tile(np.array([0, 1, 0, 0], np.uint16), (len(x), 1)),
              np.stack([1 - w, w, 0 * w, 0 * w], axis=1).astype(np.float32),
              np.array([np.eye(4), np.array([[1, 0, 0, -ELBOW], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])]).transpose(0, 2, 1).astype(np.float32),
              np.array([0, 1], np.float32), np.array([[0, 0, 0, 1], [0, 0, np.sin(half), np.cos(half)]], np.float32)]
    specs = [(5126, "VEC3"), (5125, "SCALAR"), (5123, "VEC4"), (5126, "VEC4"), (5126, "MAT4"), (5126, "SCALAR"), (5126, "VEC4")]
    counts = [len(x), len(tris), len(x), len(x), 2, 2, 2]
    blob, views, accessors = b"", [], []
    for array, (component, kind), count in zip(arrays, specs, counts):
        data = array.tobytes()
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data)})
        accessors.append({"bufferView": len(views) - 1, "componentType": component, "type": kind, "count": count})
        blob += data + b"\0" * (-len(data) % 4)
    accessors[0].update(min=rest.min(0).tolist(), max=rest.max(0).tolist())
    accessors[5].update(min=[0.0], max=[1.0])
    attributes = {"POSITION": 0, **({"JOINTS_0": 2, "WEIGHTS_0": 3} if skinned else {})}
    gltf = {"asset": {"version": "2.0"}, "scene": 0,
            "scenes": [{"nodes": [0, 2] if skinned else [2]}],
            "nodes": [{"name": "root", "children": [1]}, {"name": "elbow", "translation": [ELBOW, 0, 0]},
                      {"name": "tube", "mesh": 0, **({"skin": 0} if skinned else {})}],
            "meshes": [{"primitives": [{"attributes": attributes, "indices": 1}]}],
            "accessors": accessors, "bufferViews": views,
            "buffers": [{"byteLength": len(blob), "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}]}
    if skinned:
        gltf["skins"] = [{"joints": [0, 1], "inverseBindMatrices": 4}]
        gltf["animations"] = [{"name": "Bend", "samplers": [{"input": 5, "output": 6}],
                               "channels": [{"sampler": 0, "target": {"node": 1, "path": "rotation"}}]}]
    path.write_text(json.dumps(gltf))
    return str(path), rest.astype(np.float64), w.astype(np.float64)


def numpy_bend(shape, w, degrees):
    c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))
    turned = (shape - [ELBOW, 0, 0]) @ np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]).T + [ELBOW, 0, 0]
    return (1 - w)[:, None] * shape + w[:, None] * turned


def test_posed_matches_numpy_skinning(tmp_path):
    path, rest, w = write_tube(tmp_path / "tube.gltf")
    doc = sculptkit.load(path)
    assert doc.animations == {"Bend": (0.0, 1.0)}
    assert np.array_equal(doc.posed("bind"), doc.rest)
    assert np.abs(doc.posed("Bend@1") - numpy_bend(rest, w, 90)).max() < 1e-6
    assert np.abs(doc.posed("Bend@0.5") - numpy_bend(rest, w, 45)).max() < 1e-6  # slerp halfway


def test_corrective_skins_back_to_the_fix(tmp_path):
    path, rest, w = write_tube(tmp_path / "tube.gltf")
    doc = sculptkit.load(path)
    fixed = doc.posed("Bend@1")
    moved = np.abs(rest[:, 0] - ELBOW) < 0.25
    fixed[moved] += [0.0, 0.03, 0.0]
    report = doc.add_corrective("elbow_fix", "Bend@1", fixed)
    assert report["moved"] == moved.sum() and report["regularised"] == 0
    assert report["max_residual"] < 1e-12
    delta = doc.sculpt("elbow_fix") - doc.rest
    assert np.all(delta[~moved] == 0)
    assert np.abs(numpy_bend(doc.rest + delta, w, 90) - fixed).max() < 1e-6
    out = tmp_path / "out.glb"
    doc.save(str(out))
    back = sculptkit.load(str(out))
    assert back.sculpt_names == ["elbow_fix"]
    assert np.abs(back.sculpt("elbow_fix") - doc.sculpt("elbow_fix")).max() < 1e-6


def test_bad_poses_raise_one_line(tmp_path):
    path, _, _ = write_tube(tmp_path / "tube.gltf")
    doc = sculptkit.load(path)
    for pose, fragment in [("Walk@0.5", "no animation named 'Walk'"), ("Bend@3", "outside animation 'Bend'"),
                           ("Bend", "not NAME@SECONDS")]:
        with pytest.raises(sculptkit.Error, match=fragment):
            doc.posed(pose)
    with pytest.raises(sculptkit.Error, match="has no sculpt named 'Nope'"):
        doc.posed("Bend@1", {"Nope": 1.0})
    with pytest.raises(sculptkit.Error, match="already has a sculpt"):
        doc.add_corrective("fix", "Bend@1", doc.posed("Bend@1"))
        doc.add_corrective("fix", "Bend@1", doc.posed("Bend@1"))
    plain, _, _ = write_tube(tmp_path / "plain.gltf", skinned=False)
    with pytest.raises(sculptkit.Error, match="no skinned mesh"):
        sculptkit.load(plain).posed("bind")

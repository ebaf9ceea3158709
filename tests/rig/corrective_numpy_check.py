# The corrective inversion against an independent computation: numpy builds a skinned tube (three
# joints, five influences per vertex over JOINTS_0/JOINTS_1, a rotated bind pose), poses it by its
# own linear blend skinning (glTF spec: node hierarchy, slerp between keys), adds a known smooth
# rest-space delta under the skinning and asks `sculptkit-cli corrective` to recover it.
#  - "Random" (random joint rotations and root translation, sampled between keys): every moved
#    vertex is inverted; numpy's LBS of rest + the written delta meets the fixed mesh to 1e-6 of the
#    diagonal (the delta is stored as float32), the CLI's own residual is below 1e-12 of it, and the
#    delta equals the known one to 1e-6 of the diagonal.
#  - "Twist" (the forearm turned 180° about its axis: the candy wrapper, singular where the two
#    joints weigh 1/2 each): exactly the moved vertices with σ_min < 0.05 σ_ref (counted here) take
#    the regularised path; the inverted ones still meet the fixed mesh to 1e-6, the regularised ones
#    to 1e-4 of the diagonal, and the delta stays smooth (no larger than 1.5 × the known one).
# Vertices the fix does not move get a delta of exactly 0 in both.
# Usage: python3 corrective_numpy_check.py SCULPTKIT_CLI WORK_DIR
import base64
import json
import os
import re
import struct
import subprocess
import sys

import numpy as np

cli, work = sys.argv[1], sys.argv[2]
os.makedirs(work, exist_ok=True)
rng = np.random.default_rng(28)
f32 = lambda a: np.asarray(a, dtype=np.float32).astype(np.float64)  # what the file stores
failures = []


def quat_matrix(q):  # q = (x, y, z, w)
    x, y, z, w = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def trs(t, q):
    m = np.eye(4)
    m[:3, :3], m[:3, 3] = quat_matrix(q), t
    return m


def slerp(a, b, u):
    a, b = a / np.linalg.norm(a), b / np.linalg.norm(b)
    d = a @ b
    if d < 0:
        b, d = -b, -d
    if d > 1 - 1e-12:
        q = (1 - u) * a + u * b
        return q / np.linalg.norm(q)
    theta = np.arccos(d)
    return (np.sin((1 - u) * theta) * a + np.sin(u * theta) * b) / np.sin(theta)


def random_quat(max_angle):
    axis = rng.normal(size=3)
    angle = rng.uniform(0, max_angle)
    return np.append(np.sin(angle / 2) * axis / np.linalg.norm(axis), np.cos(angle / 2))


# The tube: rings along x, in joint-0 space; the bind pose turns the whole rig by `bind_q`.
RINGS, SEGMENTS = 33, 16
x = np.linspace(0, 4, RINGS)
angle = 2 * np.pi * np.arange(SEGMENTS) / SEGMENTS
local = np.array([[xi, 0.3 * np.cos(a), 0.3 * np.sin(a)] for xi in x for a in angle])
faces = [(r * SEGMENTS + s, r * SEGMENTS + (s + 1) % SEGMENTS, (r + 1) * SEGMENTS + (s + 1) % SEGMENTS,
          (r + 1) * SEGMENTS + s) for r in range(RINGS - 1) for s in range(SEGMENTS)]
triangles = np.array([t for a, b, c, d in faces for t in ((a, b, c), (a, c, d))], dtype=np.uint32)
n = len(local)
bind_q = f32(random_quat(1.0))
bind_t = f32([0.5, -0.2, 0.1])
joint_t = [bind_t, f32([2.0, 0, 0]), f32([1.2, 0, 0])]  # node translations: root, elbow, wrist
parents = [-1, 0, 1]
rest = f32((trs(bind_t, bind_q) @ np.c_[local, np.ones(n)].T).T[:, :3])


def worlds(rotations, root_t):
    out = []
    for j in range(3):
        m = trs(root_t if j == 0 else joint_t[j], rotations[j])
        out.append(m if parents[j] < 0 else out[parents[j]] @ m)
    return out


identity = np.array([0, 0, 0, 1.0])
bind_rotations = [bind_q, identity, identity]
inverse_bind = [f32(np.linalg.inv(w)) for w in worlds(bind_rotations, bind_t)]

# Weights: smooth root→elbow blend around x = 2, elbow→wrist around 3.2; five influences, the
# elbow's weight split between two entries (the second in JOINTS_1).
def blend(x0, width):
    t = np.clip((local[:, 0] - (x0 - width)) / (2 * width), 0, 1)
    return t * t * (3 - 2 * t)

a, b = blend(2.0, 0.5), blend(3.2, 0.3)
w = np.stack([1 - a, a * (1 - b) * 0.6, a * b, a * (1 - b) * 0.4, np.zeros(n)], axis=1)
joints = np.tile([0, 1, 2, 1, 0], (n, 1))
weights = np.zeros((n, 8))
weights[:, :5] = w
joint_sets = np.zeros((n, 8), dtype=np.uint16)
joint_sets[:, :5] = joints
weights = f32(weights)


def lbs(shape, rotations, root_t):
    skin = [W @ B for W, B in zip(worlds(rotations, root_t), inverse_bind)]
    h = np.c_[shape, np.ones(n)]
    out = np.zeros((n, 3))
    for k in range(8):
        m = np.stack([skin[j] for j in joint_sets[:, k]])
        out += weights[:, k:k + 1] * np.einsum("vij,vj->vi", m[:, :3, :], h)
    return out


def blended_linear(rotations, root_t):
    skin = [W @ B for W, B in zip(worlds(rotations, root_t), inverse_bind)]
    out = np.zeros((n, 3, 3))
    for k in range(8):
        out += weights[:, k, None, None] * np.stack([skin[j][:3, :3] for j in joint_sets[:, k]])
    return out


# Animations: per joint, rotation keys at 0, 0.5, 1 s; the root also moves.
times = np.array([0, 0.5, 1.0])
random_keys = [[f32(bind_q)] * 3] + [[f32(random_quat(2.0)) for _ in times] for _ in range(2)]
random_root = [bind_t, f32(bind_t + rng.normal(scale=0.3, size=3)), bind_t]
twist_keys = [[f32(bind_q)] * 3, [identity, f32([np.sin(np.pi / 4), 0, 0, np.cos(np.pi / 4)]), f32([1.0, 0, 0, 0])],
              [identity] * 3]
twist_root = [bind_t] * 3

# The glTF file: one buffer, embedded.
blob = bytearray()
views, accessors = [], []


def add(array, component, type_, count, **extra):
    data = np.ascontiguousarray(array).tobytes()
    while len(blob) % 4:
        blob.append(0)
    views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data)})
    blob.extend(data)
    accessors.append({"bufferView": len(views) - 1, "componentType": component, "type": type_, "count": count, **extra})
    return len(accessors) - 1


FLOAT, USHORT, UINT = 5126, 5123, 5125
position = add(rest.astype(np.float32), FLOAT, "VEC3", n, min=rest.min(0).tolist(), max=rest.max(0).tolist())
indices = add(triangles, UINT, "SCALAR", triangles.size)
attributes = {"POSITION": position,
              "JOINTS_0": add(joint_sets[:, :4], USHORT, "VEC4", n), "WEIGHTS_0": add(weights[:, :4].astype(np.float32), FLOAT, "VEC4", n),
              "JOINTS_1": add(joint_sets[:, 4:], USHORT, "VEC4", n), "WEIGHTS_1": add(weights[:, 4:].astype(np.float32), FLOAT, "VEC4", n)}
ibm = add(np.stack([m.T for m in inverse_bind]).astype(np.float32), FLOAT, "MAT4", 3)
time_accessor = add(times.astype(np.float32), FLOAT, "SCALAR", 3, min=[0.0], max=[1.0])


def animation(name, keys, root):
    samplers, channels = [], []
    for j in range(3):
        samplers.append({"input": time_accessor, "output": add(np.array(keys[j], dtype=np.float32), FLOAT, "VEC4", 3)})
        channels.append({"sampler": len(samplers) - 1, "target": {"node": j, "path": "rotation"}})
    samplers.append({"input": time_accessor, "output": add(np.array(root, dtype=np.float32), FLOAT, "VEC3", 3)})
    channels.append({"sampler": len(samplers) - 1, "target": {"node": 0, "path": "translation"}})
    return {"name": name, "samplers": samplers, "channels": channels}


animations = [animation("Random", random_keys, random_root), animation("Twist", twist_keys, twist_root)]
gltf = {
    "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0, 3]}],
    "nodes": [{"name": "root", "translation": bind_t.tolist(), "rotation": bind_q.tolist(), "children": [1]},
              {"name": "elbow", "translation": joint_t[1].tolist(), "children": [2]},
              {"name": "wrist", "translation": joint_t[2].tolist()},
              {"name": "tube", "mesh": 0, "skin": 0}],
    "meshes": [{"name": "tube", "primitives": [{"attributes": attributes, "indices": indices, "mode": 4}],
                "extras": {"sculptkit_document_layout": True}}],
    "skins": [{"joints": [0, 1, 2], "inverseBindMatrices": ibm}],
    "animations": animations, "accessors": accessors, "bufferViews": views,
    "buffers": [{"byteLength": len(blob), "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()}],
}
character = os.path.join(work, "tube.gltf")
json.dump(gltf, open(character, "w"))

# The known delta: a smooth bump around the elbow, exactly zero elsewhere.
radial = np.c_[np.zeros(n), local[:, 1:]] / 0.3
bump = np.where(np.abs(local[:, 0] - 2.0) < 1.0, 0.08 * np.cos(np.pi * (local[:, 0] - 2.0) / 2.0) ** 2, 0.0)
twist_dir = np.c_[np.full(n, 0.3), rng.normal(scale=0.2, size=(n, 2))]
known = (radial + 0.5 * twist_dir) * bump[:, None]
known_rest = (trs(np.zeros(3), bind_q)[:3, :3] @ known.T).T  # bump in the rest (world) frame
diagonal = np.linalg.norm(rest.max(0) - rest.min(0))


def read_glb_target(path, name):
    """The delta of morph target `name` of mesh 0 (dense or sparse accessor)."""
    data = open(path, "rb").read()
    length = struct.unpack("<I", data[12:16])[0]
    doc = json.loads(data[20:20 + length])
    binary = data[20 + length + 8:]
    names = doc["meshes"][0]["extras"]["targetNames"]
    acc = doc["accessors"][doc["meshes"][0]["primitives"][0]["targets"][names.index(name)]["POSITION"]]

    def view_array(view_index, offset, dtype, count, width):
        view = doc["bufferViews"][view_index]
        start = view.get("byteOffset", 0) + offset
        stride = view.get("byteStride", np.dtype(dtype).itemsize * width)
        raw = np.frombuffer(binary, dtype=np.uint8, count=stride * (count - 1) + np.dtype(dtype).itemsize * width, offset=start)
        return np.lib.stride_tricks.as_strided(raw.view(dtype), shape=(count, width), strides=(stride, np.dtype(dtype).itemsize)).copy()

    out = np.zeros((acc["count"], 3))
    if "bufferView" in acc:
        out = view_array(acc["bufferView"], acc.get("byteOffset", 0), np.float32, acc["count"], 3).astype(np.float64)
    if "sparse" in acc:
        s = acc["sparse"]
        itype = {5121: np.uint8, 5123: np.uint16, 5125: np.uint32}[s["indices"]["componentType"]]
        idx = view_array(s["indices"]["bufferView"], s["indices"].get("byteOffset", 0), itype, s["count"], 1)[:, 0]
        out[idx] = view_array(s["values"]["bufferView"], s["values"].get("byteOffset", 0), np.float32, s["count"], 3)
    return doc, out


def check(animation_name, t, keys, root, expect_singular):
    u = t / 0.5 - int(t / 0.5) if t < 1 else 1.0
    k = min(int(t / 0.5), 1)
    rotations = [slerp(keys[j][k], keys[j][k + 1], u) for j in range(3)]
    root_t = (1 - u) * root[k] + u * root[k + 1]
    fixed = lbs(rest + known_rest, rotations, root_t)
    obj = os.path.join(work, f"{animation_name}_{t}_fixed.obj")
    with open(obj, "w") as f:
        f.writelines(f"v {p[0]!r} {p[1]!r} {p[2]!r}\n" for p in fixed)
        # the quads as sculptkit pairs the file's triangles (a b c, a c d) back: starting at b
        f.writelines("f " + " ".join(str(i + 1) for i in face[1:] + face[:1]) + "\n" for face in faces)
    out = os.path.join(work, f"{animation_name}_{t}_out.glb")
    run = subprocess.run([cli, "corrective", "--mesh", character, "--pose", f"{animation_name}@{t!r}", "--posed", obj,
                          "--as", "fix", "--static-tolerance", "1e-9", "-o", out], capture_output=True, text=True)
    print(run.stdout + run.stderr)
    if run.returncode != 0:
        failures.append(f"{animation_name}: exit {run.returncode}")
        return
    report = re.search(r"(\d+) vertices moved, (\d+) near-singular.*largest residual (\S+) \((\S+) of the bounding-box "
                       r"diagonal\), (\S+) where inverted", run.stdout)
    moved_n, singular_n, residual, relative, inverted = report.groups()
    doc, delta = read_glb_target(out, "fix")
    pose = doc["meshes"][0]["extras"]["sculptkit_corrective_poses"]["fix"]
    if pose["animation"] != animation_name or abs(pose["time"] - t) > 1e-12 or set(pose["joints"]) != {"root", "elbow", "wrist"}:
        failures.append(f"{animation_name}: pose extras {pose}")
    moved = np.abs(known_rest).max(axis=1) > 0
    if int(moved_n) != moved.sum():
        failures.append(f"{animation_name}: {moved_n} vertices moved, expected {moved.sum()}")
    if np.any(delta[~moved] != 0):
        failures.append(f"{animation_name}: unmoved vertices got a nonzero delta")
    L = blended_linear(rotations, root_t)
    sigma = np.linalg.svd(L, compute_uv=False)
    singular = moved & (sigma[:, 2] < 0.05 * sigma[moved, 0].max())
    if int(singular_n) != singular.sum() or (singular.sum() > 0) != expect_singular:
        failures.append(f"{animation_name}: {singular_n} regularised, numpy counts {singular.sum()} near-singular")
    error = np.linalg.norm(lbs(rest + delta, rotations, root_t) - fixed, axis=1) / diagonal
    inverted_error = error[~singular].max()
    print(f"{animation_name}@{t}: numpy residual {inverted_error:.2e} (inverted), "
          f"{error[singular].max() if singular.any() else 0:.2e} (regularised) of the diagonal; "
          f"delta vs known {np.abs(delta - known_rest)[~singular].max() / diagonal:.2e}")
    if inverted_error > 1e-6 or float(inverted) > 1e-12 * diagonal:
        failures.append(f"{animation_name}: inverted residual {inverted_error:.2e} (CLI {inverted})")
    if np.abs(delta - known_rest)[~singular].max() > 1e-6 * diagonal:
        failures.append(f"{animation_name}: delta differs from the known one")
    if singular.any():
        if error[singular].max() > 1e-4:
            failures.append(f"{animation_name}: regularised residual {error[singular].max():.2e}")
        if np.linalg.norm(delta, axis=1).max() > 1.5 * np.linalg.norm(known_rest, axis=1).max():
            failures.append(f"{animation_name}: the regularised delta is not smooth (too large)")


check("Random", 0.3, random_keys, random_root, False)
check("Random", 0.8, random_keys, random_root, False)
check("Twist", 1.0, twist_keys, twist_root, True)
if failures:
    print("\n".join("FAIL: " + f for f in failures))
    sys.exit(1)
print("corrective numpy check ok")

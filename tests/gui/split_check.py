# The split-instances GUI test's file check: the app's export of the Blender character after a
# Bandage that edited the two eyes (one mesh, nodes EyeL and EyeR) differently in Blink, saved
# with "Split instances". Compared with the input as JSON, accessor data as numbers: EyeR shows a
# new mesh "EyeMesh.EyeR" (the eye's basis and attributes, its own Blink); EyeL keeps EyeMesh,
# changed only in its Blink; the body, the hat and every node but EyeR's mesh are as they were.
# Usage: python3 split_check.py IN.glb OUT.glb
import json
import struct
import sys

FORMATS = {5120: "b", 5121: "B", 5122: "h", 5123: "H", 5125: "I", 5126: "f"}
COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def read_glb(path):
    """(JSON, BIN chunk) of a GLB file."""
    data = open(path, "rb").read()
    length = struct.unpack_from("<I", data, 12)[0]
    gltf = json.loads(data[20:20 + length])
    rest = 20 + length
    binary = data[rest + 8:rest + 8 + struct.unpack_from("<I", data, rest)[0]] if rest < len(data) else b""
    return gltf, binary


def values(gltf, binary, index):
    """An accessor's elements as tuples of numbers (dense accessors, as Blender writes them)."""
    a = gltf["accessors"][index]
    if "sparse" in a or "bufferView" not in a:
        fail("accessor %d is sparse or has no buffer view" % index)
    view = gltf["bufferViews"][a["bufferView"]]
    fmt, n = FORMATS[a["componentType"]], COMPONENTS[a["type"]]
    stride = view.get("byteStride", struct.calcsize("<" + fmt * n))
    start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
    return [struct.unpack_from("<" + fmt * n, binary, start + i * stride) for i in range(a["count"])]


def primitive_numbers(gltf, binary, primitive):
    """A primitive with every accessor index replaced by its data."""
    p = dict(primitive)
    p["attributes"] = {k: values(gltf, binary, v) for k, v in primitive["attributes"].items()}
    if "indices" in primitive:
        p["indices"] = values(gltf, binary, primitive["indices"])
    p["targets"] = [{k: values(gltf, binary, v) for k, v in t.items()} for t in primitive.get("targets", [])]
    return p


def mesh_numbers(gltf, binary, mesh):
    m = dict(mesh)
    m["primitives"] = [primitive_numbers(gltf, binary, p) for p in mesh["primitives"]]
    return m


def blink(mesh):
    return [p["targets"][0]["POSITION"] for p in mesh["primitives"]]


def without_targets(mesh):
    m = dict(mesh)
    m["primitives"] = [{k: v for k, v in p.items() if k != "targets"} for p in mesh["primitives"]]
    m.pop("name", None)
    return m


source, exported = sys.argv[1:3]
gin, bin_in = read_glb(source)
gout, bin_out = read_glb(exported)
node = {n["name"]: i for i, n in enumerate(gin["nodes"])}
eye = gin["nodes"][node["EyeL"]]["mesh"]
if gin["nodes"][node["EyeR"]]["mesh"] != eye:
    fail("the input's eyes do not share a mesh")
if len(gout["meshes"]) != len(gin["meshes"]) + 1:
    fail("%d meshes written, the input has %d" % (len(gout["meshes"]), len(gin["meshes"])))
split = len(gin["meshes"])
if gout["meshes"][split].get("name") != "EyeMesh.EyeR":
    fail("the new mesh is named %r, not 'EyeMesh.EyeR'" % gout["meshes"][split].get("name"))
if gout["nodes"][node["EyeR"]].get("mesh") != split or gout["nodes"][node["EyeL"]].get("mesh") != eye:
    fail("EyeR does not show the new mesh or EyeL left EyeMesh")
for i, (a, b) in enumerate(zip(gin["nodes"], gout["nodes"])):
    if i != node["EyeR"] and a != b:
        fail("node %d (%s) changed" % (i, a.get("name")))
if len(gin["nodes"]) != len(gout["nodes"]):
    fail("the node count changed")

meshes_in = [mesh_numbers(gin, bin_in, m) for m in gin["meshes"]]
meshes_out = [mesh_numbers(gout, bin_out, m) for m in gout["meshes"]]
for m, (a, b) in enumerate(zip(meshes_in, meshes_out)):
    if m != eye and a != b:
        fail("mesh %s changed" % a.get("name"))
left, right, before = meshes_out[eye], meshes_out[split], meshes_in[eye]
if without_targets(left) != without_targets(before) or left.get("name") != before.get("name"):
    fail("EyeMesh changed outside its Blink")
if without_targets(right) != without_targets(before):
    fail("EyeMesh.EyeR is not the eye's basis and attributes")
if blink(left) == blink(before) or blink(right) == blink(before):
    fail("an eye's Blink is not edited")
if blink(left) == blink(right):
    fail("the two eyes' Blink are the same: nothing needed a split")
moved = lambda a, b: sum(p != q for p, q in zip(a, b))
print("split_check: Blink edited at %d of EyeL's file vertices, %d of EyeR's; meshes %d -> %d" %
      (moved(blink(left)[0], blink(before)[0]), moved(blink(right)[0], blink(before)[0]),
       len(gin["meshes"]), len(gout["meshes"])))
print("split_check: ok")

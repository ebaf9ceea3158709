"""The USD helper process of the C++ front ends (core/io/usd_bridge.cpp), on usd_stage.py.

    python3 usd_helper.py read IN.usd PAYLOAD      writes the character of IN as PAYLOAD
    python3 usd_helper.py write PAYLOAD            writes the document in PAYLOAD

Exit 0 on success; exit 1 with one line on stdout naming the file, prim path and problem.
Payloads are little-endian binary (the layout is written once, in usd_bridge.cpp's header):
strings are u32 length + UTF-8, arrays u32 count + raw rows, positions float64 (n, 3).
"""
import os
import struct
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import usd_stage  # noqa: E402 (a sibling module; this file runs as a script, not in the package)

MAGIC = b"SKUSD001"


class Writer:
    def __init__(self, stream):
        self.stream = stream

    def u32(self, value):
        self.stream.write(struct.pack("<I", value))

    def text(self, value):
        data = value.encode("utf-8")
        self.u32(len(data))
        self.stream.write(data)

    def array(self, values, dtype):
        values = np.ascontiguousarray(values, dtype=dtype)
        self.u32(len(values))
        self.stream.write(values.tobytes())


class Reader:
    def __init__(self, data):
        self.data, self.at = data, 0

    def u32(self):
        (value,) = struct.unpack_from("<I", self.data, self.at)
        self.at += 4
        return value

    def text(self):
        n = self.u32()
        self.at += n
        return self.data[self.at - n:self.at].decode("utf-8")

    def array(self, dtype, width=1):
        n = self.u32()
        size = np.dtype(dtype).itemsize * n * width
        values = np.frombuffer(self.data, dtype=dtype, count=n * width, offset=self.at)
        self.at += size
        return values.reshape(n, width) if width > 1 else values


def write_character(character, out):
    """Payload: magic, parts (path, instanced, counts, indices), rest, sculpts (name, moved
    rows, their world positions), notes."""
    w = Writer(out)
    out.write(MAGIC)
    w.u32(len(character.parts))
    for part in character.parts:
        w.text(str(part.prim.GetPath()))
        w.u32(1 if part.prim.IsInstanceProxy() else 0)
        w.u32(len(part.points))
        w.array(part.counts, "<i4")
        w.array(part.indices, "<i4")
    w.array(character.rest, "<f8")
    w.u32(len(character.names))
    for name in character.names:
        rows, world = character.moved[name]
        w.text(name)
        w.array(rows, "<i4")
        w.array(world, "<f8")
    notes = character.notes()
    w.u32(len(notes))
    for note in notes:
        w.text(note)


def read_document(data):
    """Payload: magic, mode, input, output, rest, sculpts, parts (name, first, count), faces."""
    if data[:8] != MAGIC:
        raise usd_stage.UsdError("usd_helper: bad payload")
    r = Reader(data)
    r.at = 8
    mode, in_path, out_path = r.text(), r.text(), r.text()
    rest = r.array("<f8", 3)
    sculpts = {}
    for _ in range(r.u32()):
        name = r.text()
        sculpts[name] = r.array("<f8", 3)
    parts = [(r.text(), r.u32(), r.u32()) for _ in range(r.u32())]
    counts = r.array("<i4")
    indices = r.array("<i4")
    return mode, in_path, out_path, rest, sculpts, parts, counts, indices


def run(argv):
    if len(argv) == 3 and argv[0] == "read":
        character = usd_stage.read_character(argv[1])
        with open(argv[2], "wb") as out:
            write_character(character, out)
        return
    if len(argv) == 2 and argv[0] == "write":
        with open(argv[1], "rb") as f:
            mode, in_path, out_path, rest, sculpts, parts, counts, indices = read_document(f.read())
        if mode == "edit":
            usd_stage.write_edit(in_path, out_path, rest, sculpts)
        elif mode == "layer":
            usd_stage.write_layer(in_path, out_path, rest, sculpts)
        else:
            usd_stage.write_new(out_path, rest, sculpts, parts, counts, indices)
        return
    raise usd_stage.UsdError("usage: usd_helper.py read IN PAYLOAD | write PAYLOAD")


def main():
    try:
        run(sys.argv[1:])
    except usd_stage.UsdError as e:
        print(e)
        sys.exit(1)
    except Exception as e:  # pxr raises Tf.ErrorException and friends: still one line
        print(f"{sys.argv[2] if len(sys.argv) > 2 else 'usd'}: {type(e).__name__}: "
              f"{usd_stage._first_line(e)}")
        sys.exit(1)


if __name__ == "__main__":
    main()

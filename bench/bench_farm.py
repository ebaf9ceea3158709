#!/usr/bin/env python3
"""sculptkit-farm against serial sculptkit-cli transfer on the same 106k-vertex job, in one run.

The job: the ICT face linearly subdivided once (106,117 vertices), its 11 expressions plus their
half-strength versions (22 shapes), onto 8 characters: the 4 ICT identities and the 4 halfway blends of
neighbouring ones (OBJ route; a farm job has many characters per worker, and each worker's one read of
the library is amortised over its characters as in production). Runs, in order:
  serial   sculptkit-cli transfer (its default threads: every core)
  farm 1   transfer_library on a LocalCluster of 1 single-threaded worker
  farm 2   the same on 2 workers (outputs checked byte-equal to the serial run)
then Dask's per-task overhead (no-op tasks on the 2-worker cluster), the fraction of the workers'
time in scheduling/idle, reading, factorization, solving and writing, and the model of the
200 targets x 500 shapes job on 1, 10 and 100 such machines from those measured parts.

Usage: PYTHONPATH=build/python /usr/bin/python3 bench/bench_farm.py [--cli build/bin/sculptkit-cli]
       [--work /tmp/sculptkit-bench-farm] [--characters 8] [--storage-mb-s 500]
(--characters 4: the job of the earlier runs, the identities alone)
"""
import argparse
import filecmp
import math
import os
import shutil
import statistics
import subprocess
import sys
import time

import numpy as np

import sculptkit
from sculptkit import farm

from bench_python import cpu_model  # the one CPU-model reader of the Python benchmarks

HERE = os.path.dirname(os.path.abspath(__file__))
ICT = os.path.join(HERE, "..", "..", "shared", "data", "ict-facekit")
EXPRESSIONS = ["jawOpen", "mouthSmile_L", "mouthSmile_R", "eyeBlink_L", "eyeBlink_R", "browInnerUp_L",
               "browDown_R", "cheekPuff_L", "mouthFunnel", "mouthPucker", "noseSneer_L"]


class Subdivision:
    """One linear subdivision of a polygon mesh (the benchmark meshes of bench/bench_meshes: a
    vertex per edge midpoint and per face centroid, each n-gon split into n quads)."""

    def __init__(self, topology):
        start, corners = topology.face_start, topology.face_vertices
        sizes = np.diff(start)
        face_of = np.repeat(np.arange(len(sizes)), sizes)
        nxt = np.arange(len(corners)) + 1
        nxt[start[1:] - 1] = start[:-1]
        pairs = np.sort(np.stack([corners, corners[nxt]], axis=1), axis=1)
        self.edges, edge_of = np.unique(pairs, axis=0, return_inverse=True)
        self.corners, self.face_of, self.sizes, self.nv = corners, face_of, sizes, topology.num_vertices
        ev = self.nv + edge_of                  # the midpoint vertex of each corner's next edge
        fv = self.nv + len(self.edges) + face_of
        prev = np.empty_like(nxt)
        prev[nxt] = np.arange(len(corners))
        self.faces = np.stack([corners, ev, fv, ev[prev]], axis=1)

    def positions(self, p):
        mid = 0.5 * (p[self.edges[:, 0]] + p[self.edges[:, 1]])
        centroid = np.zeros((len(self.sizes), 3))
        np.add.at(centroid, self.face_of, p[self.corners])
        return np.vstack([p, mid, centroid / self.sizes[:, None]])


def write_obj(path, positions, faces):
    lines = ["v %.17g %.17g %.17g" % tuple(row) for row in positions]
    lines += ["f %d %d %d %d" % tuple(face + 1) for face in faces]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def make_job(work):
    """The 106k OBJ job in `work` (made once): rest, shapes, identities/."""
    rest_path = os.path.join(work, "neutral.obj")
    identities = os.path.join(work, "identities")
    shapes = [os.path.join(work, "shapes", f"{name}{suffix}.obj") for name in EXPRESSIONS for suffix in ("", "_half")]
    if os.path.exists(os.path.join(work, "done-8")):
        return rest_path, shapes, identities
    os.makedirs(identities, exist_ok=True)
    os.makedirs(os.path.join(work, "shapes"), exist_ok=True)
    neutral = sculptkit.load(os.path.join(ICT, "generic_neutral_mesh.obj"))
    sub = Subdivision(neutral.topology)
    write_obj(rest_path, sub.positions(neutral.rest), sub.faces)
    for name in EXPRESSIONS:
        shape = sculptkit.load(os.path.join(ICT, name + ".obj")).rest
        write_obj(os.path.join(work, "shapes", name + ".obj"), sub.positions(shape), sub.faces)
        half = neutral.rest + 0.5 * (shape - neutral.rest)
        write_obj(os.path.join(work, "shapes", name + "_half.obj"), sub.positions(half), sub.faces)
    ids = [sculptkit.load(os.path.join(ICT, f"identity00{i}.obj")).rest for i in range(4)]
    for i, identity in enumerate(ids):
        write_obj(os.path.join(identities, f"identity00{i}.obj"), sub.positions(identity), sub.faces)
        blend = 0.5 * (identity + ids[(i + 1) % 4])
        write_obj(os.path.join(identities, f"blend00{i}.obj"), sub.positions(blend), sub.faces)
    open(os.path.join(work, "done-8"), "w").close()
    return rest_path, shapes, identities


def same_tree(a, b):
    names = sorted(os.path.relpath(os.path.join(d, n), a) for d, _, ns in os.walk(a) for n in ns)
    return names and all(filecmp.cmp(os.path.join(a, n), os.path.join(b, n), shallow=False) for n in names)


def noop(i):
    return i


def task_overhead(client, workers, count=400):
    """Worker-seconds per no-op task through the scheduler, and one task's round trip (medians)."""
    walls = []
    for _ in range(3):
        start = time.perf_counter()
        client.gather(client.map(noop, range(count), pure=False))
        walls.append(time.perf_counter() - start)
    trips = []
    for i in range(20):
        start = time.perf_counter()
        client.submit(noop, i, pure=False).result()
        trips.append(time.perf_counter() - start)
    return statistics.median(walls) * workers / count, statistics.median(trips)


def run_farm(client, job, targets, out, chunk):
    rest, shapes, _ = job
    start = time.perf_counter()
    report = farm.transfer_library((rest, shapes), targets, out, client=client, chunk=chunk)
    return time.perf_counter() - start, report


def parts(report, wall, workers):
    total = {k: sum(t["seconds"][k] for t in report.tasks) for k in ("read", "factor", "solve", "write", "task")}
    busy = workers * wall
    return {"scheduling/idle": (busy - total["task"]) / busy, "reading": total["read"] / busy,
            "factorization": total["factor"] / busy, "solving": total["solve"] / busy,
            "writing": total["write"] / busy}, total


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cli", default=os.path.join(HERE, "..", "build", "bin", "sculptkit-cli"))
    parser.add_argument("--work", default="/tmp/sculptkit-bench-farm")
    parser.add_argument("--characters", type=int, default=8, choices=range(2, 9), metavar="2..8",
                        help="targets of the job: the identities first, then the blends")
    parser.add_argument("--chunk", type=int, default=farm.DEFAULT_CHUNK)
    parser.add_argument("--storage-mb-s", type=float, default=500.0,
                        help="assumed aggregate write bandwidth of the farm's shared storage")
    args = parser.parse_args()
    from distributed import Client, LocalCluster

    job = make_job(args.work)
    rest, shapes, identities = job
    characters = [os.path.join(identities, f"{kind}00{i}.obj") for kind in ("identity", "blend") for i in range(4)]
    characters = characters[:args.characters]
    job_targets = len(characters)
    print(f"cpu: {cpu_model()}, {os.cpu_count()} cores; 106k job: {job_targets} targets x {len(shapes)} shapes; "
          f"chunk {args.chunk}")
    cli_args = ["transfer", "--source-rest", rest]
    for c in characters:
        cli_args += ["--target-rest", c]
    for s in shapes:
        cli_args += ["--sculpt", s]
    serial_out = os.path.join(args.work, "out_serial")
    for folder in ["out_serial", "out_farm1", "out_farm2"]:
        shutil.rmtree(os.path.join(args.work, folder), ignore_errors=True)
    start = time.perf_counter()
    subprocess.run([args.cli, *cli_args, "--out-dir", serial_out], check=True, capture_output=True)
    serial = time.perf_counter() - start
    n_shapes = job_targets * len(shapes)
    print(f"serial sculptkit-cli     {serial:7.2f} s  {n_shapes / serial:6.2f} shapes/s")

    results = {}
    for workers in (1, 2):
        with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
                Client(cluster) as client:
            out = os.path.join(args.work, f"out_farm{workers}")
            wall, report = run_farm(client, job, characters, out, args.chunk)
            identical = same_tree(out, serial_out)
            results[workers] = (wall, report)
            print(f"farm {workers} worker(s)       {wall:7.2f} s  {n_shapes / wall:6.2f} shapes/s  "
                  f"outputs identical: {identical}")
            if workers == 2:
                per_task, trip = task_overhead(client, workers)
    w1, w2 = results[1][0], results[2][0]
    report = results[2][1]
    chunks = [t for t in report.tasks if t["kind"] == "chunk"]
    mean_chunk = statistics.mean(t["seconds"]["task"] for t in chunks)
    print(f"speed-up 2 workers / 1 worker: {w1 / w2:.2f}x;  serial / 2 workers: {serial / w2:.2f}x")
    solve = {w: sum(t["seconds"]["solve"] for t in results[w][1].tasks) / n_shapes for w in (1, 2)}
    print(f"solve per shape: {solve[1]:.3f} s alone, {solve[2]:.3f} s with both workers computing "
          f"({solve[2] / solve[1]:.2f}x: the two cores share the machine's resources; "
          f"2 / that = {2 * solve[1] / solve[2]:.2f}x is the speed-up bound of the solve)")
    print(f"per-task overhead: {1e3 * per_task:.2f} ms of worker time per task (round trip "
          f"{1e3 * trip:.1f} ms); mean chunk task {mean_chunk:.2f} s -> {100 * per_task / mean_chunk:.2f} %")
    reused = sum(t["cached"] for t in chunks)
    print(f"locality: {reused} of {len(chunks)} chunk tasks found their target factored on their worker, "
          f"{sum(not t['cached'] and t['factored_here'] for t in chunks)} were their target's only chunk "
          f"and factored it themselves, {sum(not t['factored_here'] for t in chunks)} factored it again elsewhere")
    fractions, total = parts(report, w2, 2)
    print("time of the 2 workers: " + ", ".join(f"{k} {100 * v:.1f} %" for k, v in fractions.items()))

    # The 200 x 500 x 106k job from the measured parts (2 single-threaded workers per machine).
    targets, library = 200, 500
    per_shape = (total["solve"] + total["write"]) / n_shapes
    per_target = sum(t["seconds"]["factor"] + t["seconds"]["read"] for t in report.tasks) / job_targets
    out_mb = statistics.mean(os.path.getsize(os.path.join(serial_out, "identity000", os.path.basename(s)))
                             for s in shapes) / 1e6
    tasks = targets * (1 + math.ceil(library / args.chunk))
    rows = [{"target": "t", "shape": "s", "max_displacement": 1.0, "rms_displacement": 1.0,
             "degenerate_target_faces": 0, "degenerate_source_faces": 0, "held_vertices": 1,
             "factor_seconds": 0.1, "seconds": 0.1}] * (targets * library)
    start = time.perf_counter()
    sculptkit.write_transfer_report(os.path.join(args.work, "model.csv"), rows,
                                    {"targets": targets, "failed": 0, "skipped": 0, "shapes": len(rows), "seconds": 1})
    merge = time.perf_counter() - start
    print(f"model inputs: {per_shape:.3f} s per shape (solve + write), {per_target:.2f} s per target "
          f"(read + factor), {out_mb:.1f} MB per output, storage {args.storage_mb_s:.0f} MB/s, "
          f"{tasks} tasks, report of {len(rows)} rows written in {merge:.2f} s")
    print("| machines | compute h | storage h | scheduler h | job h |")
    for machines in (1, 10, 100):
        compute = (targets * library * per_shape + targets * per_target) / (2 * machines)
        storage = targets * library * out_mb / args.storage_mb_s
        scheduler = tasks * per_task / 2
        job_h = max(compute, storage, scheduler) + merge
        print(f"| {machines} | {compute / 3600:.2f} | {storage / 3600:.2f} | {scheduler / 3600:.3f} | {job_h / 3600:.2f} |")


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Bandage through the Python module against the C++ call it wraps, in the same run.

The 200k-vertex quad sphere of bench_bandage.cpp with a free disk of k vertices (nearest to a seed
vertex) growing by 64 per dab, like Bandage/Dab/sculptkit/<k>; plus the solve-only case (same free
set, new positions), where the binding's O(n) conversions weigh most. Per call: the Python wall
time of Bandage.solve() (argument checks and copies, GIL release, result array) and the C++ time
BandageSolver::solve() measured itself (last_stats.total_ms). Prints medians and their ratio.

Usage: PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py [--free 20000] [--dabs 40]
"""
import argparse
import statistics
import time

import numpy as np

import sculptkit


def cpu_model():
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    return "unknown"


def weights_of(free, n):
    weights = np.zeros(n)
    weights[free] = 1.0
    return weights


def timed_solves(bandage, shapes, free_sets, n):
    """Per call (Python wall ms, C++ total ms)."""
    wall, inner = [], []
    for shape, free in zip(shapes, free_sets):
        weights = weights_of(free, n)
        start = time.perf_counter()
        bandage.solve(shape, weights)
        wall.append(1e3 * (time.perf_counter() - start))
        inner.append(bandage.last_stats.total_ms)
    return wall, inner


def report(name, wall, inner):
    w, c = statistics.median(wall), statistics.median(inner)
    print(f"{name:<34} python {w:8.2f} ms   C++ {c:8.2f} ms   ratio {w / c:5.3f}   ({len(wall)} calls)")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--free", type=int, default=20000)
    parser.add_argument("--dabs", type=int, default=40)
    args = parser.parse_args()
    topology, rest = sculptkit.quad_sphere(183)
    n = topology.num_vertices
    order = np.argsort(np.linalg.norm(rest - rest[0], axis=1), kind="stable")
    rng = np.random.default_rng(1)
    shape = rest + rng.normal(scale=1e-3, size=rest.shape)
    print(f"CPU: {cpu_model()}; quad sphere {n} vertices, {args.free} free")

    bandage = sculptkit.Bandage(topology, rest)
    start = args.free - 64 * args.dabs // 2
    dabs = [np.sort(order[:start + 64 * i]) for i in range(args.dabs + 1)]
    bandage.solve(shape, weights_of(dabs[0], n))  # the first factor, not timed
    wall, inner = timed_solves(bandage, [shape] * args.dabs, dabs[1:], n)
    report(f"Bandage/Dab/{args.free} (+64 per dab)", wall, inner)

    shapes = [rest + rng.normal(scale=1e-3, size=rest.shape) for _ in range(5)] * 6
    fixed = np.sort(order[:args.free])
    wall, inner = timed_solves(bandage, shapes, [fixed] * len(shapes), n)
    report(f"Bandage/SolveOnly/{args.free}", wall, inner)


if __name__ == "__main__":
    main()

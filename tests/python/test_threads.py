"""Solves release the GIL: two Python threads bandaging two documents run at the same time.

Proof without timing the machine's speed: a watcher thread records a timestamp in a tight Python
loop while both solves run. Had a solve held the GIL, the watcher could not run during it, leaving
a gap as long as that solve; with the GIL released its largest gap is a sleep plus scheduling
noise. The
windows of the two solves must also overlap for most of the shorter one.
"""
import threading
import time

import numpy as np

import sculptkit


def make_document(seed):
    topology, rest = sculptkit.quad_sphere(50)
    rng = np.random.default_rng(seed)
    shape = rest + rng.normal(scale=0.01, size=rest.shape)
    caps = [(rest[:, 2] > 0.4).astype(float), (rest[:, 0] > 0.4).astype(float)]
    return sculptkit.Bandage(topology, rest), shape, caps


def solve_in_thread(document, barrier, window, solve_seconds):
    bandage, shape, caps = document
    barrier.wait()
    start = time.perf_counter()
    for weights in caps + caps:  # alternating caps: every solve refactors
        bandage.solve(shape, weights)
        assert bandage.last_stats.update == "refactor"
        solve_seconds.append(bandage.last_stats.total_ms / 1e3)
    window.extend([start, time.perf_counter()])


def test_two_threads_solve_concurrently():
    documents = [make_document(1), make_document(2)]
    barrier = threading.Barrier(3)
    windows = [[], []]
    solve_seconds = []
    threads = [threading.Thread(target=solve_in_thread, args=(d, barrier, w, solve_seconds))
               for d, w in zip(documents, windows)]
    for t in threads:
        t.start()
    barrier.wait()
    samples = []
    while any(t.is_alive() for t in threads):
        samples.append(time.perf_counter())
        time.sleep(0.001)  # leave the cores to the solvers
    for t in threads:
        t.join()
    assert all(len(w) == 2 for w in windows), "a solver thread failed"
    both_start = max(w[0] for w in windows)
    both_end = min(w[1] for w in windows)
    shorter = min(w[1] - w[0] for w in windows)
    assert both_end - both_start > 0.5 * shorter, (windows, shorter)
    inside = np.array([s for s in samples if both_start <= s <= both_end])
    edges = np.concatenate([[both_start], inside, [both_end]])
    largest_gap = np.diff(edges).max()
    median_solve = float(np.median(solve_seconds))
    print(f"both solving for {both_end - both_start:.3f} s, median solve {median_solve * 1e3:.0f} ms, "
          f"largest watcher gap {largest_gap * 1e3:.1f} ms")
    assert largest_gap < 0.5 * median_solve, (largest_gap, median_solve)


def test_one_object_serialises_its_callers():
    """Two threads on one Bandage object take turns (its solver is not thread-safe)."""
    bandage, shape, caps = make_document(3)
    expected = [sculptkit.Bandage(*sculptkit.quad_sphere(50)).solve(shape, w) for w in caps]
    results = [None, None]

    def run(i):
        results[i] = bandage.solve(shape, caps[i])

    threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for got, want in zip(results, expected):
        assert np.abs(got - want).max() <= 1e-12

"""sculptkit-farm: `sculptkit-cli transfer` and `refit` of whole shape libraries on a Dask cluster.

Run as `python3 -m sculptkit.farm transfer|refit ...` or the installed `sculptkit-farm`. Without
--scheduler it starts a LocalCluster on this machine (one single-threaded worker process per
core); with --scheduler tcp://HOST:8786 it submits to a running `dask scheduler` whose `dask
worker` processes see the same paths. Outputs, report and exit codes are those of sculptkit-cli.

Tasks. OBJ route: per target one `prepare` task (read the target, factor it, keep the
TransferTarget in the worker's cache), then one task per chunk of shapes, asked to run on the
worker holding the factor (any other may take it); each chunk writes its shapes' files. Chunks
carry no Dask data dependency, so a dead worker's results never need fetching. glTF route and
refit: one task per target, which writes the target's one file. Every worker reads the source
library once, solves with one thread, and writes each output atomically (core/base/atomic_file),
so a killed worker leaves no torn file: its tasks are rerun elsewhere and rewrite their outputs.
"""
import argparse
import collections
import logging
import dataclasses
import os
import sys
import time
from typing import Dict, List, Optional, Sequence, Tuple, Union

import sculptkit

# The transfer method's default and names: the core's settings table.
_METHOD = next(s for s in sculptkit.tool_settings()["transfer"] if s["name"] == "method")

PROG = "sculptkit-farm"
# Shapes per OBJ-route task: the transfer solver's block of sculpts (TransferOptions::
# sculpts_per_solve), so a task amortises its per-pair setup and is seconds long at 100k vertices
# against Dask's milliseconds per task.
DEFAULT_CHUNK = 32
# Factored targets a worker keeps (least recently used dropped first).
TARGETS_KEPT = 4


# ---------------------------------------------------------------- worker side
# Per worker process: the source library of the running job and the recently factored targets.
_source_cache: Dict[tuple, "_Source"] = {}
_target_cache: "collections.OrderedDict[str, _Target]" = collections.OrderedDict()
_worker_stats = collections.Counter()


@dataclasses.dataclass
class _Source:
    rest: object          # float64 (n, 3)
    topology: object      # sculptkit.Topology
    names: List[str]      # report/output names, one per shape
    shapes: List[object]  # float64 (n, 3) each


@dataclasses.dataclass
class _Target:
    doc: object             # sculptkit.Document
    transfer: object        # sculptkit.TransferTarget
    factor_seconds: float
    read_seconds: float     # reading the target file and checking its connectivity


@dataclasses.dataclass(frozen=True)
class _Job:
    """What every task of one run needs; small, sent with each task."""
    route: str                      # "obj" | "gltf"
    source: Tuple[str, ...]         # obj: (rest, sculpt, ...); gltf: (library,)
    only: Optional[Tuple[str, ...]]
    method: str
    hold_static: bool
    mask: Optional[str]


def _read_source(job: _Job) -> _Source:
    if job.route == "obj":
        doc = sculptkit.load_sculpt_set(job.source[0], list(job.source[1:]))
        names = [os.path.basename(p) for p in job.source[1:]]
        return _Source(doc.rest, doc.topology, names, [doc.sculpt(n) for n in doc.sculpt_names])
    doc = sculptkit.load(job.source[0])
    names = list(job.only) if job.only else doc.sculpt_names
    for name in names:
        if name not in doc.sculpt_names:
            raise sculptkit.Error(f"{job.source[0]}: has no sculpt named '{name}'")
    if not names:
        raise sculptkit.Error(f"{job.source[0]}: has no sculpts (morph targets) to transfer")
    return _Source(doc.rest, doc.topology, names, [doc.sculpt(n) for n in names])


def _source(job: _Job) -> _Source:
    """The job's source library, read once per worker (the previous job's is dropped)."""
    key = (job.route, job.source, job.only)
    if key not in _source_cache:
        _source_cache.clear()
        _source_cache[key] = _read_source(job)
        _worker_stats["source_reads"] += 1
    return _source_cache[key]


def _load_target(job: _Job, path: str, source: _Source) -> _Target:
    start = time.perf_counter()
    doc = sculptkit.load(path)
    sculptkit.check_same_connectivity(source.topology, doc.topology, job.source[0], path)
    factor_start = time.perf_counter()
    transfer = sculptkit.TransferTarget(doc.topology, doc.rest, path)
    return _Target(doc, transfer, time.perf_counter() - factor_start, factor_start - start)


def _target(job: _Job, path: str, source: _Source) -> Tuple[_Target, bool]:
    """The factored target from this worker's cache, or read and factored now; and whether cached."""
    if path in _target_cache:
        _target_cache.move_to_end(path)
        return _target_cache[path], True
    target = _load_target(job, path, source)
    _target_cache[path] = target
    while len(_target_cache) > TARGETS_KEPT:
        _target_cache.popitem(last=False)
    return target, False


def _worker_address() -> str:
    from distributed import get_worker
    try:
        return get_worker().address
    except ValueError:  # run outside a worker (tests calling the task directly)
        return "local"


def _solve(job: _Job, target: _Target, source: _Source, indices: Sequence[int]):
    """Transfers the chosen shapes with one solver thread; returns them and their report rows."""
    mask = target.doc.selection_weights(job.mask) if job.mask else None
    start = time.perf_counter()
    shapes = target.transfer.transfer(source.rest, [source.shapes[i] for i in indices],
                                      method=job.method, mask=mask,
                                      hold_static_vertices=job.hold_static, threads=1)
    seconds = time.perf_counter() - start
    rows = []
    for i, shape in zip(indices, shapes):
        row = {"target": target.doc.path, "shape": source.names[i]}
        row.update(target.doc.report_row(shape))
        row.update(degenerate_target_faces=target.transfer.degenerate_target_faces,
                   degenerate_source_faces=target.transfer.degenerate_source_faces,
                   factor_seconds=target.factor_seconds, seconds=seconds / len(indices))
        rows.append(row)
    return shapes, rows, seconds


def _create_folder_of(path: str) -> None:
    folder = os.path.dirname(path)
    if folder:
        try:
            os.makedirs(folder, exist_ok=True)
        except OSError as e:
            raise sculptkit.Error(f"{folder}: cannot create the output folder: {e.strerror}")


def prepare_task(job: _Job, path: str) -> dict:
    """Reads and factors one target into this worker's cache; says which worker holds it."""
    start = time.perf_counter()
    source = _source(job)
    target, cached = _target(job, path, source)
    task_seconds = time.perf_counter() - start
    factor_seconds = 0.0 if cached else target.factor_seconds
    return {"kind": "prepare", "rows": [], "worker": _worker_address(), "cached": cached,
            "factor_seconds": target.factor_seconds,
            "seconds": {"read": task_seconds - factor_seconds, "factor": factor_seconds, "solve": 0.0,
                        "write": 0.0, "task": task_seconds}}


def chunk_task(prepared: Optional[dict], job: _Job, path: str, indices: Sequence[int], outputs: Sequence[str]) -> dict:
    """OBJ route: transfers shapes `indices` onto the target and writes them to `outputs`.
    `prepared`: the target's prepare task result, or None when this chunk is the target's only
    one and reads and factors it itself."""
    start = time.perf_counter()
    source = _source(job)
    read_seconds = time.perf_counter() - start
    target, cached = _target(job, path, source)
    if not cached:
        read_seconds += target.read_seconds
    shapes, rows, solve_seconds = _solve(job, target, source, indices)
    write_start = time.perf_counter()
    _create_folder_of(outputs[0])
    for shape, output in zip(shapes, outputs):
        target.doc.write_obj_shape(shape, output)
    if prepared:
        for row in rows:  # the factorization of the target, wherever it ran
            row["factor_seconds"] = prepared["factor_seconds"]
    return {"kind": "chunk", "rows": rows, "worker": _worker_address(), "cached": cached,
            "factored_here": not prepared or prepared["worker"] == _worker_address(),
            "seconds": {"read": read_seconds, "factor": 0.0 if cached else target.factor_seconds,
                        "solve": solve_seconds, "write": time.perf_counter() - write_start,
                        "task": time.perf_counter() - start}}


def document_task(job: _Job, path: str, output: str) -> dict:
    """glTF route: every chosen shape onto one target document, written as one file."""
    start = time.perf_counter()
    source = _source(job)
    target = _load_target(job, path, source)
    read_seconds = time.perf_counter() - start - target.factor_seconds
    shapes, rows, solve_seconds = _solve(job, target, source, range(len(source.names)))
    write_start = time.perf_counter()
    for name, shape in zip(source.names, shapes):
        target.doc.set_sculpt(name, shape)
    _create_folder_of(output)
    warnings = target.doc.save(output)
    return {"kind": "target", "rows": rows, "worker": _worker_address(), "cached": False, "factored_here": True,
            "warnings": warnings,
            "seconds": {"read": read_seconds, "factor": target.factor_seconds, "solve": solve_seconds,
                        "write": time.perf_counter() - write_start, "task": time.perf_counter() - start}}


def refit_task(document_path: str, new_rest_path: str, output: str, method: str, hold_static: bool) -> dict:
    """sculptkit-cli refit: every sculpt of the document onto its edited neutral, written to output."""
    start = time.perf_counter()
    doc = sculptkit.load(document_path)
    edited = sculptkit.load(new_rest_path)
    sculptkit.check_same_connectivity(edited.topology, doc.topology, new_rest_path, document_path)
    if not doc.sculpt_names:
        raise sculptkit.Error(f"{document_path}: has no sculpts (morph targets) to refit")
    read_seconds = time.perf_counter() - start
    factor_start = time.perf_counter()
    transfer = sculptkit.TransferTarget(doc.topology, edited.rest, new_rest_path)
    factor_seconds = time.perf_counter() - factor_start
    solve_start = time.perf_counter()
    sculpts = transfer.transfer(doc.rest, doc.sculpts, method=method, hold_static_vertices=hold_static,
                                threads=1)
    solve_seconds = time.perf_counter() - solve_start
    doc.rest = edited.rest
    doc.sculpts = sculpts
    rows = []
    for name, shape in sculpts.items():
        row = {"target": document_path, "shape": name}
        row.update(doc.report_row(shape))
        row.update(degenerate_target_faces=transfer.degenerate_target_faces,
                   degenerate_source_faces=transfer.degenerate_source_faces,
                   factor_seconds=factor_seconds, seconds=solve_seconds / len(sculpts))
        rows.append(row)
    write_start = time.perf_counter()
    _create_folder_of(output)
    warnings = doc.save(output)
    return {"kind": "target", "rows": rows, "worker": _worker_address(), "cached": False, "factored_here": True,
            "warnings": warnings,
            "seconds": {"read": read_seconds, "factor": factor_seconds, "solve": solve_seconds,
                        "write": time.perf_counter() - write_start, "task": time.perf_counter() - start}}


def describe_source_task(job: _Job) -> List[str]:
    """The source's shape names (reading it into this worker's cache); raises on a bad source."""
    return _source(job).names


def worker_stats_task() -> dict:
    return dict(_worker_stats)


# ---------------------------------------------------------------- client side
@dataclasses.dataclass
class _Unit:
    """One target of the run: its input, its outputs, and what its tasks returned."""
    path: str
    outputs: List[str]
    shapes: int
    rows: dict = dataclasses.field(default_factory=dict)  # task index -> rows
    error: Optional[str] = None
    open: int = 0  # tasks submitted and not finished


class Report(list):
    """The report rows (dicts with the columns of sculptkit-cli transfer --report), in target and
    shape order. `summary`: targets, failed, skipped, shapes, seconds. `failures`: one message per
    failed target. `tasks`: per finished task, its kind ('prepare' or 'chunk' of the OBJ route,
    'target' of the glTF route and refit), the worker, whether the target's factor was already
    cached there, and the seconds spent reading, factoring, solving and writing."""

    def __init__(self):
        super().__init__()
        self.summary: Dict[str, Union[int, float]] = {}
        self.failures: List[str] = []
        self.tasks: List[dict] = []


def _fail(where: str, problem: str):
    raise sculptkit.Error(f"{where}: {problem}")


def _is_gltf(path: str) -> bool:
    return os.path.splitext(path)[1].lower() in (".gltf", ".glb")


def expand_target_rests(values: Sequence[str]) -> List[str]:
    """--target-rest values, each a file or a folder whose .obj files are taken in name order."""
    paths = []
    for value in values:
        if not os.path.isdir(value):
            paths.append(value)
            continue
        try:
            found = sorted(os.path.join(value, n) for n in os.listdir(value)
                           if n.lower().endswith(".obj") and os.path.isfile(os.path.join(value, n)))
        except OSError as e:
            _fail(value, f"cannot list the folder: {e.strerror}")
        if not found:
            _fail(value, "folder holds no .obj target rests")
        paths.extend(found)
    return paths


def _check_outputs(units: Sequence[_Unit], inputs: Sequence[str]) -> None:
    """Refuses duplicate outputs and outputs that would overwrite an input."""
    seen = set()
    for unit in units:
        for out in unit.outputs:
            key = os.path.normpath(out)
            if key in seen:
                _fail(unit.path, f"another target writes the same output '{out}'")
            seen.add(key)
            for given in inputs:
                if os.path.exists(out) and os.path.exists(given) and os.path.samefile(out, given):
                    _fail(out, f"refusing to overwrite the input {given}")


class _Progress:
    """Shapes done / total, rate, time left and workers alive on stderr: one line rewritten in place
    on a terminal, otherwise one plain line per finished target. When the shapes per target are
    not known up front (refit), the total and time left count targets."""

    def __init__(self, client, units: Sequence[_Unit], enabled: bool, stream=None):
        self.client, self.enabled = client, enabled
        self.targets, self.total = len(units), sum(u.shapes for u in units)
        self.stream = stream or sys.stderr
        self.terminal = self.stream.isatty()
        self.done = self.targets_done = 0
        self.start = time.perf_counter()

    def _status(self) -> str:
        elapsed = time.perf_counter() - self.start
        rate = self.done / elapsed if elapsed > 0 else 0.0
        if self.total:
            counts, fraction = f"{self.done}/{self.total} shapes", self.done / self.total
        else:
            counts = f"{self.targets_done}/{self.targets} targets, {self.done} shapes"
            fraction = self.targets_done / self.targets
        left = elapsed * (1 - fraction) / fraction if fraction > 0 else 0.0
        workers = len(self.client.scheduler_info().get("workers", {}))
        return f"{counts}, {rate:.1f} shapes/s, {left:.0f} s left, {workers} workers"

    def shapes(self, n: int) -> None:
        self.done += n
        if self.enabled and self.terminal:
            self.stream.write(f"\rfarm: {self._status()}   ")
            self.stream.flush()

    def finished(self, target: str, status: str) -> None:
        self.targets_done += 1
        if not self.enabled:
            return
        if self.terminal:
            self.stream.write("\r\033[K")
        self.stream.write(f"farm: {target}: {status} ({self._status()})\n")
        self.stream.flush()


def _unit_rows(unit: _Unit) -> list:
    return [row for c in sorted(unit.rows) for row in unit.rows[c]]


def _run(client, units: List[_Unit], submit, follow, skip_existing: bool, report_path: Optional[str],
         progress: bool) -> Report:
    """Submits every unit's tasks (`submit(unit, priority)`, then `follow(unit, result, priority)`
    when one finishes), gathers rows as they finish, isolates failed targets, writes the report.
    Results are released once read, so a worker dying later costs no recomputation. Ctrl-C cancels
    the remaining tasks and re-raises."""
    from distributed import as_completed
    start = time.perf_counter()
    report = Report()
    todo = [u for u in units if not (skip_existing and all(os.path.exists(p) for p in u.outputs))]
    bar = _Progress(client, units, progress)
    for unit in units:
        if unit not in todo:
            bar.shapes(unit.shapes)
            bar.finished(unit.path, "skipped (outputs exist)")
    owner, pending = {}, as_completed()

    def add(unit: _Unit, futures, priority: int) -> None:
        for future in futures:
            owner[future.key] = (unit, len(unit.rows) + unit.open, priority)
            unit.open += 1
            pending.add(future)

    for priority, unit in enumerate(todo):
        add(unit, submit(unit, -priority), -priority)
    try:
        for future in pending:
            unit, chunk, priority = owner.pop(future.key)
            unit.open -= 1
            shapes = 0
            if future.status == "finished":
                result = future.result()
                unit.rows[chunk] = result.pop("rows")
                for warning in result.pop("warnings", []):
                    sys.stderr.write(f"{PROG}: warning: {warning}\n")
                report.tasks.append(result)
                shapes = len(unit.rows[chunk])
                add(unit, follow(unit, result, priority), priority)
            elif unit.error is None:
                unit.error = _error_text(future)
            future.release()
            bar.shapes(shapes)
            if unit.open == 0:
                bar.finished(unit.path, "failed" if unit.error is not None else "done")
                if unit.error is not None:
                    sys.stderr.write(f"{PROG}: error: {unit.error}\n")
    except KeyboardInterrupt:
        client.cancel(list(pending.futures))
        raise
    failed = [u for u in todo if u.error is not None]
    for unit in units:
        if unit in todo and unit.error is None:
            report.extend(_unit_rows(unit))
    report.failures = [u.error for u in failed]
    report.summary = {"targets": len(units), "failed": len(failed), "skipped": len(units) - len(todo),
                      "shapes": len(report), "seconds": time.perf_counter() - start}
    if report_path:
        sculptkit.write_transfer_report(report_path, list(report), report.summary)
    return report


def _error_text(future) -> str:
    error = future.exception()
    if isinstance(error, sculptkit.Error):
        return str(error)
    return f"{type(error).__name__}: {error}"


def _read_source_everywhere(client, job: _Job):
    """The source's shape names (raising on a bad source), with a task per worker that reads the
    source into that worker's cache at the same time, so no worker waits for another's read before
    its first target. Returns the names and those tasks' futures: keep them until the job ends
    (a released future cancels its task)."""
    workers = list(client.scheduler_info()["workers"])
    reads = [client.submit(describe_source_task, job, workers=[w], allow_other_workers=True, pure=False)
             for w in workers] or [client.submit(describe_source_task, job, pure=False)]
    return reads[0].result(), reads


def _job_for(sources, only, method: str, anchor_static: bool, mask: Optional[str]) -> _Job:
    if isinstance(sources, str):
        if not _is_gltf(sources):
            raise ValueError("sources: a .gltf/.glb library, or (source_rest, [sculpt, ...]) for OBJ")
        return _Job("gltf", (sources,), tuple(only) if only else None, method, not anchor_static, mask)
    rest, sculpts = sources
    if only:
        raise ValueError("only= is for a glTF library")
    if not sculpts:
        raise ValueError("give at least one sculpt")
    return _Job("obj", (rest, *sculpts), None, method, not anchor_static, mask)


def _obj_units(job: _Job, targets: Sequence[str], out_dir: str) -> List[_Unit]:
    names = []
    for path in job.source[1:]:
        name = os.path.basename(path)
        if name in names:
            _fail(path, f"another --sculpt has the same file name '{name}'")
        names.append(name)
    paths = expand_target_rests(targets)
    units = []
    for path in paths:
        folder = out_dir if len(paths) == 1 else os.path.join(out_dir, os.path.splitext(os.path.basename(path))[0])
        units.append(_Unit(path, [os.path.join(folder, n) for n in names], len(names)))
    return units


def _gltf_units(targets: Sequence[str], out_dir: Optional[str], output: Optional[str]) -> List[_Unit]:
    if output:
        if len(targets) != 1 or out_dir:
            raise ValueError("-o takes a single --target; use --out-dir for several")
        if not _is_gltf(output):
            raise ValueError("-o must name a .gltf or .glb file (use the OBJ route with --out-dir for OBJ)")
        return [_Unit(targets[0], [output], 0)]
    if not out_dir:
        raise ValueError("missing -o or --out-dir")
    return [_Unit(t, [os.path.join(out_dir, os.path.basename(t))], 0) for t in targets]


def transfer_library(sources, targets: Sequence[str], out_dir: Optional[str], client=None, *,
                     output: Optional[str] = None, only: Optional[Sequence[str]] = None,
                     method: str = _METHOD["default"], anchor_static: bool = False, mask: Optional[str] = None,
                     report: Optional[str] = None, skip_existing: bool = False,
                     chunk: int = DEFAULT_CHUNK, workers: Optional[int] = None,
                     progress: bool = False) -> Report:
    """Transfers a shape library onto many targets on a Dask cluster, as sculptkit-cli transfer.

    sources: a .gltf/.glb library (glTF route: DIR/<target file name>, or `output` for one target),
    or (source_rest.obj, [sculpt.obj, ...]) (OBJ route: DIR/<sculpt file name> for one target,
    DIR/<target name>/<sculpt file name> for several; target folders expand to their .obj files).
    client: a dask.distributed.Client (None: a LocalCluster of `workers` single-threaded worker
    processes, default one per core, for this call); progress: the progress lines on stderr. Returns the Report (a list of row dicts); failed targets are in its `failures`
    and `summary`, not raised. Raises sculptkit.Error for a bad source or outputs, ValueError for
    inconsistent arguments.
    """
    if not targets:
        raise ValueError("missing targets")
    if chunk < 1:
        raise ValueError("chunk must be >= 1")
    job = _job_for(sources, only, method, anchor_static, mask)
    if report and os.path.splitext(report)[1].lower() not in (".csv", ".json"):
        raise ValueError("--report must name a .csv or .json file")
    if job.route == "obj":
        if not out_dir:
            raise ValueError("missing --out-dir")
        units = _obj_units(job, targets, out_dir)
        inputs = list(job.source) + [u.path for u in units]
    else:
        units = _gltf_units(targets, out_dir, output)
        inputs = [job.source[0]] + list(targets)
    _check_outputs(units, inputs)
    with _client_or_local(client, workers, progress) as c:
        names, source_reads = _read_source_everywhere(c, job)  # kept until the job ends
        for unit in units:
            unit.shapes = len(names)

        def submit(unit: _Unit, priority: int):
            """A glTF target's one task; an OBJ target's prepare task, or its one chunk when all its
            shapes fit in one (then nothing waits for a factor on another worker)."""
            if job.route == "gltf":
                return [c.submit(document_task, job, unit.path, unit.outputs[0], priority=priority, pure=False)]
            if len(names) <= chunk:
                return [c.submit(chunk_task, None, job, unit.path, list(range(len(names))), unit.outputs,
                                 priority=priority, pure=False)]
            return [c.submit(prepare_task, job, unit.path, priority=priority, pure=False)]

        def follow(unit: _Unit, result: dict, priority: int):
            """After a target's prepare task: its chunks, asked to run on the worker holding the
            factor (or any other, if that one is busy or gone)."""
            if result["kind"] != "prepare":
                return []
            return [c.submit(chunk_task, result, job, unit.path, list(range(s, min(s + chunk, len(names)))),
                             unit.outputs[s:s + chunk], priority=priority, workers=[result["worker"]],
                             allow_other_workers=True, pure=False)
                    for s in range(0, len(names), chunk)]

        return _run(c, units, submit, follow, skip_existing, report, progress)


def read_pairs(path: str) -> List[Tuple[str, str]]:
    """A refit list: one `DOCUMENT NEW_REST` pair per line (blank lines and # comments skipped);
    relative paths are relative to the list file's folder."""
    try:
        with open(path) as f:
            lines = f.read().splitlines()
    except OSError as e:
        _fail(path, f"cannot read the pair list: {e.strerror}")
    folder = os.path.dirname(path)
    pairs = []
    for number, line in enumerate(lines, 1):
        fields = line.split("#", 1)[0].split()
        if not fields:
            continue
        if len(fields) != 2:
            _fail(path, f"line {number}: expected 'DOCUMENT NEW_REST', got {len(fields)} fields")
        pairs.append(tuple(os.path.join(folder, p) for p in fields))
    if not pairs:
        _fail(path, "lists no DOCUMENT NEW_REST pairs")
    return pairs


def refit_library(pairs: Sequence[Tuple[str, str]], out_dir: str, client=None, *, method: str = _METHOD["default"],
                  anchor_static: bool = False, report: Optional[str] = None,
                  skip_existing: bool = False, workers: Optional[int] = None,
                  progress: bool = False) -> Report:
    """sculptkit-cli refit of many (document, new rest) pairs, each written to DIR/<document file
    name>; rows and failures as for transfer_library (the row's target is the document)."""
    if report and os.path.splitext(report)[1].lower() not in (".csv", ".json"):
        raise ValueError("--report must name a .csv or .json file")
    units = []
    for document, new_rest in pairs:
        if not _is_gltf(document):
            raise ValueError(f"{document}: refit documents must be .gltf or .glb files")
        units.append(_Unit(document, [os.path.join(out_dir, os.path.basename(document))], 0))
    _check_outputs(units, [p for pair in pairs for p in pair])
    rests = dict(pairs)
    with _client_or_local(client, workers, progress) as c:
        def submit(unit: _Unit, priority: int):
            return [c.submit(refit_task, unit.path, rests[unit.path], unit.outputs[0], method,
                             not anchor_static, priority=priority, pure=False)]

        return _run(c, units, submit, lambda *_: [], skip_existing, report, progress)


class _client_or_local:
    """The given client, or a LocalCluster (one single-threaded worker process per core) and its
    client for the duration of the block."""

    def __init__(self, client, workers: Optional[int] = None, announce: bool = False):
        self.client, self.workers, self.announce = client, workers, announce
        self.cluster = None

    def __enter__(self):
        if self.client is not None:
            return self.client
        from distributed import Client, LocalCluster
        # Workers log failed tasks as warnings; the failures are reported here, one line each.
        self.cluster = LocalCluster(n_workers=self.workers or os.cpu_count() or 1, threads_per_worker=1,
                                    processes=True, dashboard_address=_dashboard_address(),
                                    silence_logs=logging.ERROR)
        self.client = Client(self.cluster)
        if self.announce:
            _announce(self.client)
        return self.client

    def __exit__(self, *exc):
        if self.cluster is not None:
            self.client.close()
            self.cluster.close()


def _has_dashboard() -> bool:
    """Whether Dask's dashboard pages can run here (they need bokeh, which Debian 12 lacks)."""
    try:
        import bokeh  # noqa: F401
    except ImportError:
        return False
    return True


def _dashboard_address() -> Optional[str]:
    return ":8787" if _has_dashboard() else None


def _announce(client) -> None:
    info = client.scheduler_info()
    sys.stderr.write(f"farm: scheduler {info.get('address', '?')}, {len(info.get('workers', {}))} workers\n")
    if "dashboard" in info.get("services", {}) and _has_dashboard():
        sys.stderr.write(f"farm: dashboard {client.dashboard_link}\n")


# ---------------------------------------------------------------- command line
def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    verbs = p.add_subparsers(dest="verb", required=True)
    cluster = argparse.ArgumentParser(add_help=False)
    cluster.add_argument("--scheduler", help="tcp://HOST:8786 of a running `dask scheduler` "
                         "(default: a LocalCluster on this machine)")
    cluster.add_argument("--workers", type=int, help="LocalCluster worker processes (default: one per core)")
    cluster.add_argument("--method", default=_METHOD["default"], choices=_METHOD["choices"])
    cluster.add_argument("--anchor-static", action="store_true")
    cluster.add_argument("--report", help="FILE.csv|FILE.json, as sculptkit-cli transfer --report")
    cluster.add_argument("--skip-existing", action="store_true",
                         help="leave targets whose outputs all exist untouched (resumes a run)")
    t = verbs.add_parser("transfer", parents=[cluster], help="sculptkit-cli transfer on the cluster")
    t.add_argument("--source", help="glTF route: the library .gltf/.glb")
    t.add_argument("--target", action="append", default=[])
    t.add_argument("-o", dest="output")
    t.add_argument("--only", help="NAME,NAME: the glTF library's sculpts to transfer")
    t.add_argument("--source-rest", help="OBJ route: the source rest")
    t.add_argument("--sculpt", action="append", default=[])
    t.add_argument("--target-rest", action="append", default=[], help="TGT_REST.obj or FOLDER")
    t.add_argument("--out-dir")
    t.add_argument("--mask", help="all | sphere:x,y,z,r | file:PATH (target coordinates)")
    t.add_argument("--chunk", type=int, default=DEFAULT_CHUNK, help="OBJ route: shapes per task")
    r = verbs.add_parser("refit", parents=[cluster], help="sculptkit-cli refit of many documents")
    r.add_argument("--pairs", required=True, help="list file: one 'DOCUMENT NEW_REST' per line")
    r.add_argument("--out-dir", required=True, help="each output is DIR/<document file name>")
    return p


def _transfer_args(a) -> dict:
    if a.source and (a.source_rest or a.target_rest or a.sculpt):
        raise ValueError("--source/--target cannot be mixed with the OBJ route's options")
    if a.source:
        if not a.target:
            raise ValueError("missing --target")
        only = [n for n in a.only.split(",") if n] if a.only else None
        return dict(sources=a.source, targets=a.target, out_dir=a.out_dir, output=a.output, only=only,
                    mask=a.mask)
    if not a.source_rest:
        raise ValueError("give --source (glTF route) or --source-rest (OBJ route)")
    if a.target or a.output or a.only:
        raise ValueError("--source-rest/--sculpt/--target-rest/--out-dir cannot be mixed with the "
                         "glTF route's options")
    if not a.target_rest:
        raise ValueError("missing --target-rest")
    return dict(sources=(a.source_rest, a.sculpt), targets=a.target_rest, out_dir=a.out_dir,
                mask=a.mask, chunk=a.chunk)


def main(argv: Optional[Sequence[str]] = None) -> int:
    """The sculptkit-farm command: exit 0, 1 (an input or a target failed), 2 (usage), 130 (Ctrl-C)."""
    parser = _parser()
    a = parser.parse_args(argv)
    common = dict(method=a.method, anchor_static=a.anchor_static, report=a.report,
                  skip_existing=a.skip_existing, workers=a.workers, progress=True)
    client = None
    try:
        if a.scheduler:
            from distributed import Client
            client = Client(a.scheduler, timeout=30)
            _announce(client)
        if a.verb == "transfer":
            result = transfer_library(client=client, **_transfer_args(a), **common)
        else:
            result = refit_library(read_pairs(a.pairs), a.out_dir, client=client, **common)
    except ValueError as e:
        parser.print_usage(sys.stderr)
        sys.stderr.write(f"{PROG}: error: {e}\n")
        return 2
    except sculptkit.Error as e:
        sys.stderr.write(f"{PROG}: error: {e}\n")
        return 1
    except OSError as e:  # the scheduler cannot be reached
        sys.stderr.write(f"{PROG}: error: {a.scheduler or 'LocalCluster'}: {e}\n")
        return 1
    except KeyboardInterrupt:
        sys.stderr.write(f"\n{PROG}: cancelled: only complete outputs were written; rerun with "
                         "--skip-existing to finish\n")
        return 130
    finally:
        if client is not None:
            client.close()
    print(f"summary: {sculptkit.transfer_summary(result.summary)}")
    if result.summary["failed"]:
        sys.stderr.write(f"{PROG}: error: {result.summary['failed']} of {result.summary['targets']} "
                         "targets failed\n")
        return 1
    return 0


if __name__ == "__main__":
    # Run as `python3 -m sculptkit.farm`: call the importable module's main, so the tasks sent to
    # the workers are pickled by reference to sculptkit.farm rather than by value from __main__.
    from sculptkit.farm import main as _main
    sys.exit(_main())

"""sculptkit.farm against the serial sculptkit-cli: a real `dask scheduler` and `dask worker`
processes on 127.0.0.1 (started and stopped here), and the embedded LocalCluster.

The job: the ICT expressions onto the four ICT identities (shared data). Every output must equal
the serial CLI's byte for byte, and the report rows must equal the CLI's except the timings.
"""
import csv
import filecmp
import json
import os
import shutil
import signal
import subprocess
import sys
import time

import pytest

import sculptkit
from conftest import CLI, SAMPLE_ARM, SAMPLE_TARGET, SOURCE_DIR, run_cli

distributed = pytest.importorskip("distributed")
from sculptkit import farm  # noqa: E402 (needs distributed)

ICT = os.path.join(os.environ.get("SK_SHARED_DATA_DIR", os.path.join(SOURCE_DIR, "..", "shared", "data")),
                   "ict-facekit")
EXPRESSIONS = ["jawOpen", "mouthSmile_L", "mouthSmile_R", "eyeBlink_L", "eyeBlink_R", "browInnerUp_L",
               "browDown_R", "cheekPuff_L", "mouthFunnel", "mouthPucker", "noseSneer_L"]
TIMING = {"factor_seconds", "seconds"}
DASK = shutil.which("dask")
TIMEOUT = 240  # seconds for any one farm or CLI run

pytestmark = pytest.mark.skipif(not os.path.isdir(ICT) or DASK is None,
                                reason="needs the shared ICT data and the dask command")


def farm_env():
    env = dict(os.environ)
    env["PYTHONPATH"] = os.path.dirname(os.path.dirname(sculptkit.__file__))
    return env


def run_farm(*args, expect=0):
    done = subprocess.run([sys.executable, "-m", "sculptkit.farm", *map(str, args)], capture_output=True,
                          text=True, timeout=TIMEOUT, env=farm_env())
    assert done.returncode == expect, done.stderr
    return done


def report_rows(path):
    """Rows of a CSV or JSON transfer report, timing columns dropped, and the JSON summary's counts
    (a CSV report holds only the rows: its summary is on stdout, see stdout_counts)."""
    if path.endswith(".json"):
        with open(path) as f:
            data = json.load(f)
        rows = [{k: str(v) for k, v in r.items()} for r in data["rows"]]
        counts = {k: v for k, v in data["summary"].items() if k != "seconds"}
    else:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
        counts = None
    return [{k: v for k, v in r.items() if k not in TIMING} for r in rows], counts


def stdout_counts(done):
    """The counts of the summary line a run printed ("4 targets (…), 22 shapes"), without seconds."""
    lines = [line for line in done.stdout.splitlines() if line.startswith("summary: ")]
    assert len(lines) == 1, done.stdout
    return lines[0][len("summary: "):].rsplit(",", 1)[0]


def numeric(rows):
    """Rows with numbers as floats at the CSV's precision (9 significant digits)."""
    return [{k: (v if k in ("target", "shape") else float(f"{float(v):.9g}")) for k, v in r.items()}
            for r in rows]


def files_under(folder):
    return sorted(os.path.relpath(os.path.join(d, n), folder) for d, _, names in os.walk(folder) for n in names)


def assert_same_tree(actual, expected):
    names = files_under(expected)
    assert files_under(actual) == names  # nothing missing, nothing extra (no temporaries)
    assert names
    for name in names:
        assert filecmp.cmp(os.path.join(actual, name), os.path.join(expected, name), shallow=False), name


@pytest.fixture(scope="module")
def job(tmp_path_factory):
    """The OBJ-route job's inputs and the serial CLI's outputs and report."""
    root = tmp_path_factory.mktemp("farm")
    identities = root / "identities"
    identities.mkdir()
    for i in range(4):
        os.symlink(os.path.join(ICT, f"identity00{i}.obj"), identities / f"identity00{i}.obj")
    args = ["--source-rest", os.path.join(ICT, "generic_neutral_mesh.obj")]
    for name in EXPRESSIONS:
        args += ["--sculpt", os.path.join(ICT, name + ".obj")]
    run_cli("transfer", *args, "--target-rest", identities, "--out-dir", root / "serial",
            "--report", root / "serial.csv")
    return {"root": root, "args": args, "identities": str(identities), "serial": root / "serial",
            "report": str(root / "serial.csv")}


def start_cluster(folder, workers):
    """A `dask scheduler` and `dask worker` processes (one thread, no nanny) on 127.0.0.1."""
    scheduler_file = os.path.join(folder, "scheduler.json")
    common = dict(env=farm_env(), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    procs = [subprocess.Popen([DASK, "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                               "--scheduler-file", scheduler_file], **common)]
    deadline = time.time() + 60
    while not os.path.exists(scheduler_file):
        assert time.time() < deadline and procs[0].poll() is None, "dask scheduler did not start"
        time.sleep(0.1)
    for _ in range(workers):
        procs.append(subprocess.Popen([DASK, "worker", "--scheduler-file", scheduler_file, "--host", "127.0.0.1",
                                       "--nthreads", "1", "--no-nanny", "--no-dashboard", "--death-timeout", "60"],
                                      **common))
    with open(scheduler_file) as f:
        address = json.load(f)["address"]
    client = distributed.Client(address, timeout=60)
    client.wait_for_workers(workers, timeout=60)
    return address, client, procs


def stop_cluster(client, procs):
    client.close()
    for p in reversed(procs):
        if p.poll() is None:
            p.terminate()
    for p in procs:
        try:
            p.wait(timeout=20)
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait()


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    address, client, procs = start_cluster(str(tmp_path_factory.mktemp("cluster")), 2)
    yield address, client, procs
    stop_cluster(client, procs)


def test_scheduler_and_two_workers_match_the_serial_cli(job, cluster):
    address, client, _ = cluster
    out = job["root"] / "api"
    sculpts = [os.path.join(ICT, n + ".obj") for n in EXPRESSIONS]
    report = farm.transfer_library((os.path.join(ICT, "generic_neutral_mesh.obj"), sculpts), [job["identities"]],
                                   str(out), client=client, report=str(job["root"] / "api.csv"), chunk=3)
    assert_same_tree(out, job["serial"])
    assert report_rows(str(job["root"] / "api.csv")) == report_rows(job["report"])
    assert report.summary["failed"] == 0 and len(report) == 4 * len(EXPRESSIONS)
    # 4 chunks per target on 2 workers: both worked, and the chunks ran where their target was
    # factored, reusing the cached factorization (Dask may move a few to an idle worker).
    chunks = [t for t in report.tasks if t["kind"] == "chunk"]
    assert len(chunks) == 4 * 4 and len(report.tasks) == 4 * 5
    assert {t["worker"] for t in chunks} == set(client.scheduler_info()["workers"])
    assert sum(t["cached"] for t in chunks) >= len(chunks) - 4, chunks
    assert all(t["cached"] for t in chunks if t["factored_here"]), chunks
    # The source library is read once per worker, not once per task.
    reads = client.run(farm.worker_stats_task)
    assert all(stats["source_reads"] == 1 for stats in reads.values()), reads


def test_cli_verb_on_the_scheduler_and_the_gltf_route(job, cluster):
    address, _, _ = cluster
    out = job["root"] / "cli"
    run_farm("transfer", "--scheduler", address, *job["args"], "--target-rest", job["identities"],
             "--out-dir", out, "--report", job["root"] / "cli.csv")
    assert_same_tree(out, job["serial"])
    assert report_rows(str(job["root"] / "cli.csv")) == report_rows(job["report"])
    # glTF route: one task per target document.
    run_cli("transfer", "--source", SAMPLE_ARM, "--target", SAMPLE_TARGET, "--out-dir", job["root"] / "gltf_serial")
    run_farm("transfer", "--scheduler", address, "--source", SAMPLE_ARM, "--target", SAMPLE_TARGET,
             "--out-dir", job["root"] / "gltf_farm")
    assert_same_tree(job["root"] / "gltf_farm", job["root"] / "gltf_serial")


def test_bad_target_is_isolated_with_exit_1(job, cluster):
    address, _, _ = cluster
    folder = job["root"] / "with_bad"
    shutil.copytree(job["identities"], folder, symlinks=True)
    (folder / "identity001_broken.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    def args(name):
        return ["transfer", *job["args"], "--target-rest", folder, "--out-dir", job["root"] / f"bad_{name}",
                "--report", job["root"] / f"bad_{name}.csv"]
    assert run_cli(*args("serial"), expect_ok=False).returncode == 1
    done = run_farm(*args("farm")[:1], "--scheduler", address, *args("farm")[1:], expect=1)
    errors = [line for line in done.stderr.splitlines() if line.startswith("sculptkit-farm: error: ")]
    assert len(errors) == 2, done.stderr
    assert "identity001_broken.obj" in errors[0] and errors[1].endswith("1 of 5 targets failed")
    assert_same_tree(job["root"] / "bad_farm", job["root"] / "bad_serial")
    assert report_rows(str(job["root"] / "bad_farm.csv")) == report_rows(str(job["root"] / "bad_serial.csv"))
    assert stdout_counts(done).startswith("5 targets (1 failed, 0 skipped)")


def test_skip_existing_resumes(job, cluster):
    address, _, _ = cluster
    out = job["root"] / "resume"
    shutil.copytree(job["serial"], out)
    shutil.rmtree(out / "identity001")
    os.remove(out / "identity003" / "jawOpen.obj")  # an interrupted target is redone
    kept = out / "identity000" / "jawOpen.obj"
    os.utime(kept, (1e9, 1e9))
    done = run_farm("transfer", "--scheduler", address, *job["args"], "--target-rest", job["identities"],
                    "--out-dir", out, "--report", job["root"] / "resume.csv", "--skip-existing")
    assert_same_tree(out, job["serial"])
    assert os.stat(kept).st_mtime == 1e9  # a skipped target is left untouched
    rows, _ = report_rows(str(job["root"] / "resume.csv"))
    serial_rows, _ = report_rows(job["report"])
    assert rows == [r for r in serial_rows if "identity001" in r["target"] or "identity003" in r["target"]]
    assert stdout_counts(done) == "4 targets (0 failed, 2 skipped), 22 shapes"


def finish(run):
    """Waits for a farm run started with Popen; kills it (and fails) when it takes too long."""
    try:
        return run.communicate(timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        run.kill()
        _, stderr = run.communicate()
        pytest.fail(f"the farm run did not finish in {TIMEOUT} s:\n{stderr}")


def test_worker_sigkilled_mid_run(job, tmp_path):
    address, client, procs = start_cluster(str(tmp_path), 2)
    farm_run = None
    try:
        out = job["root"] / "killed"
        farm_run = subprocess.Popen([sys.executable, "-m", "sculptkit.farm", "transfer", "--scheduler", address,
                                     *job["args"], "--target-rest", job["identities"], "--out-dir", str(out),
                                     "--report", str(job["root"] / "killed.csv"), "--chunk", "1"],
                                    env=farm_env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        deadline = time.time() + TIMEOUT
        while not (os.path.isdir(out) and files_under(out)):
            assert time.time() < deadline and farm_run.poll() is None, "no output appeared"
            time.sleep(0.01)
        procs[1].send_signal(signal.SIGKILL)
        written_at_kill = len(files_under(out))
        # Reaped at once, as a node's init or shell would: the atomic writer removes a dead
        # writer's temporary, and a zombie still counts as running.
        assert procs[1].wait(timeout=10) == -signal.SIGKILL
        _, stderr = finish(farm_run)
        assert farm_run.returncode == 0, stderr
        assert written_at_kill < 4 * len(EXPRESSIONS)  # the kill came mid-run
        assert len(client.scheduler_info()["workers"]) == 1
        assert_same_tree(out, job["serial"])  # identical, and no stray temporaries
        assert report_rows(str(job["root"] / "killed.csv")) == report_rows(job["report"])
    finally:
        if farm_run is not None and farm_run.poll() is None:
            farm_run.kill()
            farm_run.wait()
        stop_cluster(client, procs)


def test_local_cluster_matches_and_json_report(job):
    out = job["root"] / "local"
    done = run_farm("transfer", "--workers", "2", *job["args"], "--target-rest", job["identities"],
                    "--out-dir", out, "--report", job["root"] / "local.json")
    assert "2 workers" in done.stderr
    assert_same_tree(out, job["serial"])
    rows, counts = report_rows(str(job["root"] / "local.json"))
    serial_rows, _ = report_rows(job["report"])
    assert numeric(rows) == numeric(serial_rows)
    assert counts == {"targets": 4, "failed": 0, "skipped": 0, "shapes": 44}


def test_refit_pairs_match_the_cli(job, cluster):
    address, _, _ = cluster
    root = job["root"] / "refit"
    root.mkdir()
    run_cli("refit", "--document", SAMPLE_ARM, "--new-rest", SAMPLE_TARGET, "-o", root / "serial.glb")
    (root / "pairs.txt").write_text(f"# character  edited neutral\n{SAMPLE_ARM} {SAMPLE_TARGET}\n\n"
                                    f"{SAMPLE_TARGET} {os.path.join(ICT, 'identity000.obj')}\n")
    done = run_farm("refit", "--scheduler", address, "--pairs", root / "pairs.txt", "--out-dir", root / "out",
                    "--report", root / "refit.csv", expect=1)
    assert done.stderr.splitlines()[-1] == "sculptkit-farm: error: 1 of 2 targets failed"
    assert filecmp.cmp(root / "out" / "sample_arm.glb", root / "serial.glb", shallow=False)
    assert files_under(root / "out") == ["sample_arm.glb"]
    rows, _ = report_rows(str(root / "refit.csv"))
    assert [r["shape"] for r in rows] == sculptkit.load(SAMPLE_ARM).sculpt_names
    assert stdout_counts(done) == "2 targets (1 failed, 0 skipped), 4 shapes"


def test_ctrl_c_leaves_only_complete_outputs_and_resume_finishes(job):
    out = job["root"] / "interrupted"
    args = [sys.executable, "-m", "sculptkit.farm", "transfer", "--workers", "2", *job["args"],
            "--target-rest", job["identities"], "--out-dir", str(out), "--chunk", "1"]
    # Ctrl-C on a terminal interrupts the whole foreground process group: client and workers.
    run = subprocess.Popen(args, env=farm_env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                           start_new_session=True)
    deadline = time.time() + TIMEOUT
    while not (os.path.isdir(out) and files_under(out)):
        assert time.time() < deadline and run.poll() is None, "no output appeared"
        time.sleep(0.01)
    os.killpg(run.pid, signal.SIGINT)
    _, stderr = finish(run)
    assert run.returncode == 130, stderr
    assert "cancelled" in stderr and "--skip-existing" in stderr
    written = files_under(out)
    assert 0 < len(written) < 4 * len(EXPRESSIONS)
    for name in written:  # only complete outputs, no temporaries
        assert filecmp.cmp(out / name, job["serial"] / name, shallow=False), name
    run_farm(*args[3:], "--skip-existing")
    assert_same_tree(out, job["serial"])

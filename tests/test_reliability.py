"""Reliability, one test (or more) per class of defect: limits honoured at any k, no argument that crashes
Python, no result silently lost, no corrupted CSV under concurrency or after a kill, special files refused,
the container's memory limit respected, and messages that are safe to print."""

from __future__ import annotations

import csv
import math
import multiprocessing
import os
import resource
import shutil
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

import mlcbs
from conftest import MAPS, REPO
from mlcbs.runs import InstanceSpec
from mlcbs.files import append_row, read_rows

EXE = shutil.which("mlcbs")
if EXE is None:  # these tests must fail, not skip, without it: `pip install .` puts it on PATH
    pytest.fail("the mlcbs executable is not on PATH (pip install .)", pytrace=False)

RANDOM_MAP, RANDOM_SCEN = MAPS / "random-32-32-20.map", MAPS / "random-32-32-20-random-1.scen"
ROOM_MAP, ROOM_SCEN = MAPS / "room-32-32-4.map", MAPS / "room-32-32-4-random-2.scen"  # k = 30: minutes of work


def cli(*args, timeout=60, **kwargs):
    return subprocess.run([EXE, *map(str, args)], capture_output=True, text=True, timeout=timeout, **kwargs)


# ---------------------------------------------------------------- the time limit holds at any k and option

@pytest.mark.parametrize("k", [200, 400])
@pytest.mark.parametrize("options", [[], ["--heuristic", "dg"], ["--selector", "o1"]], ids=["wdg", "dg", "o1"])
def test_the_time_limit_holds_at_large_k(k, options):
    start = time.monotonic()
    done = cli("-m", RANDOM_MAP, "-a", RANDOM_SCEN, "-k", k, "-t", 1, *options)
    wall = time.monotonic() - start
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("timeout "), done.stdout
    assert wall < 1.6, f"-t 1 took {wall:.2f} s"


def test_the_time_limit_holds_while_recording_features_and_oracle_scores(tmp_path):
    inst = mlcbs.Instance.load(str(RANDOM_MAP), str(RANDOM_SCEN), 300)
    with mlcbs.DatasetWriter(str(tmp_path / "d.svmrank"), str(tmp_path / "d.csv"), "big") as writer:
        start = time.monotonic()
        r = mlcbs.solve(inst, time_limit=1.0, selector="o1", recorder=writer)
        wall = time.monotonic() - start
    assert r.status == "timeout" and wall < 1.6, (r.status, wall)


def test_reading_the_input_counts_against_the_time_limit(tmp_path):
    big = tmp_path / "big.map"  # 4096 x 4096 open cells: the parse and the distance tables take a while
    with open(big, "w") as f:
        f.write("type octile\nheight 4096\nwidth 4096\nmap\n")
        f.write(("." * 4096 + "\n") * 4096)
    scen = tmp_path / "big.scen"
    scen.write_text("version 1\n" + "".join(f"0\tbig.map\t4096\t4096\t{i}\t0\t{i}\t4095\t4095\n" for i in range(50)))
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    done = cli("-m", big, "-a", scen, "-k", 50, "-t", 0.3)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    assert done.returncode == 0 and done.stdout.startswith("timeout "), (done.stdout, done.stderr)
    # The child's CPU time, not the wall time, which a loaded machine stretches (1.07 s seen with three jobs on
    # two cores): reading all of it and the distance tables take several CPU seconds.
    cpu = (after.ru_utime + after.ru_stime) - (before.ru_utime + before.ru_stime)
    assert cpu < 1.0, cpu


# ---------------------------------------------------------------- no argument crashes Python

CRASH_PROBE = r"""
import math, pathlib, mlcbs
M = pathlib.Path(%r)
grid = mlcbs.Grid.load(M / "empty-16-16.map")
inst = mlcbs.Instance.random(grid, 3, 1)
bad = [None, True, 2, -1, 2**64, 2**64 + 1, math.nan, math.inf, -math.inf, 1.5, "x", b"x", "", [], [None], {}, object()]
calls = {
    "Grid.load": lambda v: mlcbs.Grid.load(v),
    "Grid.from_rows": lambda v: mlcbs.Grid.from_rows(v),
    "Instance.load": lambda v: mlcbs.Instance.load(M / "empty-16-16.map", M / "empty-16-16-random-1.scen", v),
    "Instance.load(map)": lambda v: mlcbs.Instance.load(v, M / "empty-16-16-random-1.scen", 3),
    "Instance.from_scen": lambda v: mlcbs.Instance.from_scen(v, M / "empty-16-16-random-1.scen", 3),
    "Instance.random(grid)": lambda v: mlcbs.Instance.random(v, 5, 1),
    "Instance.random(k)": lambda v: mlcbs.Instance.random(grid, v, 1),
    "Instance.random(seed)": lambda v: mlcbs.Instance.random(grid, 3, v),
    "Instance.from_agents": lambda v: mlcbs.Instance.from_agents(v, [(0, 0)], [(1, 1)]),
    "Instance.from_agents(starts)": lambda v: mlcbs.Instance.from_agents(grid, v, [(1, 1)]),
    "Grid.passable": lambda v: grid.passable(v, 0),
    "Grid.distance": lambda v: grid.distance(v, (0, 0)),
    "check_solution": lambda v: mlcbs.check_solution(v, []),
    "check_solution(paths)": lambda v: mlcbs.check_solution(inst, v),
    "DatasetWriter": lambda v: mlcbs.DatasetWriter(v, v, "x"),
    "DatasetWriter(fraction)": lambda v: mlcbs.DatasetWriter("/nonexistent/a", "/nonexistent/b", "x", 1, v),
}
for option in ["time_limit", "node_limit", "seed", "selector", "heuristic", "bypass", "pair_node_budget",
               "memory_limit_mb", "linear_weights", "o0_when_cardinals", "shortlist", "recorder"]:
    calls["solve(" + option + ")"] = lambda v, o=option: mlcbs.solve(inst, **{o: v})
calls["solve(instance)"] = lambda v: mlcbs.solve(v)
calls["solve(weights)"] = lambda v: mlcbs.solve(inst, selector="linear", linear_weights=[v] * 72)
outcomes = 0
for name, call in calls.items():
    for value in bad:
        try:
            call(value)
        except (mlcbs.InputError, TypeError):
            pass
        outcomes += 1
print("probed", outcomes)
"""


def test_no_argument_of_any_type_crashes_python(tmp_path):
    done = subprocess.run([sys.executable, "-c", CRASH_PROBE % str(MAPS)], capture_output=True, text=True, timeout=300,
                          cwd=tmp_path)  # files it may create land there
    assert done.returncode == 0, (done.returncode, done.stderr[-2000:])
    assert done.stdout.startswith("probed ")


@pytest.mark.parametrize("options", [
    {"bypass": 2}, {"bypass": 0}, {"seed": -1}, {"seed": 2**64}, {"memory_limit_mb": -1},
    {"memory_limit_mb": math.nan}, {"memory_limit_mb": math.inf}, {"time_limit": math.nan}, {"time_limit": 0},
    {"selector": "linear", "linear_weights": [math.nan] * 72}, {"selector": "linear", "linear_weights": [math.inf] * 72},
    {"node_limit": -1}, {"pair_node_budget": 0}, {"o0_when_cardinals": 1}, {"clock": "CPU"}, {"clock": 1},
    {"selector": "o1", "shortlist": 3}, {"shortlist": -1}, {"shortlist": True}, {"shortlist": 2.5},
], ids=str)
def test_bad_option_values_are_input_errors_not_reinterpreted(options):
    inst = mlcbs.Instance.random(mlcbs.Grid.load(MAPS / "empty-16-16.map"), 3, 1)
    with pytest.raises(mlcbs.InputError):
        mlcbs.solve(inst, **options)


@pytest.mark.parametrize("option", ["bypass", "o0_when_cardinals", "reuse_lookahead", "target", "corridor", "rectangle"])
@pytest.mark.parametrize("bad", [1, 0, "yes", None], ids=repr)
def test_switches_take_only_true_or_false(option, bad):
    inst = mlcbs.Instance.random(mlcbs.Grid.load(MAPS / "empty-16-16.map"), 3, 1)
    with pytest.raises(mlcbs.InputError, match=f"argument {option} must be True or False"):
        mlcbs.solve(inst, **{option: bad})


def test_a_cpu_clock_limit_stops_the_solve_after_that_much_cpu_time():
    # Too hard for half a second; the C++ test (test_deadline.cpp) shows that sleeping does not spend the budget.
    inst = mlcbs.Instance.from_scen(mlcbs.Grid.load(MAPS / "random-32-32-20.map"),
                                    str(MAPS / "random-32-32-20-random-1.scen"), 100)
    before = time.process_time()
    r = mlcbs.solve(inst, time_limit=0.5, clock="cpu")
    used = time.process_time() - before
    assert r.status == "timeout" and 0.5 <= r.stats["runtime_s"] <= used + 1e-3 and used < 1.5


def test_on_the_cpu_clock_the_runtime_split_is_on_it_too():
    # The split (low level, heuristic, conflicts, oracle) is on the budget's clock. A busy thread beside the solve
    # makes the process's CPU clock run about twice as fast as the wall clock: a split on the wall clock would then
    # cover only about half of the CPU runtime, the rest showing as "other".
    import threading
    inst = mlcbs.Instance.from_scen(mlcbs.Grid.load(MAPS / "random-32-32-20.map"),
                                    str(MAPS / "random-32-32-20-random-1.scen"), 40)
    stop = threading.Event()

    def spin():
        while not stop.is_set():
            pass

    busy = threading.Thread(target=spin)
    busy.start()
    try:
        r = mlcbs.solve(inst, time_limit=30, clock="cpu", selector="o1", node_limit=60)
    finally:
        stop.set()
        busy.join()
    split = sum(r.stats[f"time_{part}_s"] for part in ("low_level", "heuristic", "conflicts", "oracle"))
    assert r.stats["time_oracle_s"] > 0 and split <= r.stats["runtime_s"] + 1e-6
    assert abs(split + r.stats["time_other_s"] - r.stats["runtime_s"]) < 1e-6
    assert r.stats["time_other_s"] < 0.25 * r.stats["runtime_s"], r.stats


def test_none_for_a_grid_is_an_input_error():
    for call in (lambda: mlcbs.Instance.random(None, 5, 1), lambda: mlcbs.Instance.from_agents(None, [(0, 0)], [(1, 1)]),
                 lambda: mlcbs.Instance.from_scen(None, str(MAPS / "empty-16-16-random-1.scen"), 3)):
        with pytest.raises(mlcbs.InputError, match="argument grid must be a Grid, got None"):
            call()


@pytest.mark.parametrize("flag,value,message", [
    ("--memoryLimit", "-5", "option --memoryLimit: '-5' is not a finite number >= 0"),
    ("--memoryLimit", "nan", "option --memoryLimit: 'nan' is not a finite number >= 0"),
    ("--memoryLimit", "inf", "option --memoryLimit: 'inf' is not a finite number >= 0"),
    ("-t", "nan", "option -t: 'nan' is not a finite number > 0"),
    ("--seed", "-1", "option --seed: '-1' is not an integer in 0..2^64-1"),
    ("--seed", "18446744073709551616", "is not an integer in 0..2^64-1"),
])
def test_the_executable_refuses_bad_limits_instead_of_defaulting(flag, value, message):
    done = cli("-m", RANDOM_MAP, "-a", RANDOM_SCEN, "-k", 5, flag, value)
    assert done.returncode == 2 and message in done.stderr, done.stderr


# ---------------------------------------------------------------- no silent loss of results

@pytest.mark.parametrize("flag", ["-o", "--outputPaths"])
def test_a_write_error_is_reported_with_exit_status_4(flag):
    done = cli("-m", RANDOM_MAP, "-a", RANDOM_SCEN, "-k", 5, flag, "/dev/full")
    assert done.returncode == 4, (done.returncode, done.stderr)
    assert "/dev/full: write error" in done.stderr


def test_stats_and_paths_naming_the_same_file_are_refused(tmp_path):
    out = tmp_path / "out.txt"
    done = cli("-m", RANDOM_MAP, "-a", RANDOM_SCEN, "-k", 5, "-o", out, "--outputPaths", tmp_path / "." / "out.txt")
    assert done.returncode == 2 and "-o and --outputPaths name the same file" in done.stderr
    assert not out.exists()


@pytest.mark.parametrize("flag", ["-o", "--outputPaths"])
@pytest.mark.parametrize("where", ["missing-folder/out", "readonly/out", "folder-itself"])
def test_unwritable_outputs_are_refused_before_the_solve(tmp_path, flag, where):
    (tmp_path / "readonly").mkdir(mode=0o500)
    (tmp_path / "folder-itself").mkdir()
    if where == "readonly/out" and os.geteuid() == 0:
        where = "/proc/mlcbs-out"  # root may write any folder's files: a folder that nobody may write instead
    target = tmp_path / where if not where.startswith("/") else Path(where)
    start = time.monotonic()
    done = cli("-m", ROOM_MAP, "-a", ROOM_SCEN, "-k", 30, "-t", 60, flag, target)  # the solve would take a minute
    assert time.monotonic() - start < 5, "the output was checked only after the solve"
    assert done.returncode == 4 and str(target) in done.stderr, done.stderr
    assert done.stdout == ""


def test_an_unsolved_run_removes_an_older_paths_file(tmp_path):
    paths = tmp_path / "paths.txt"
    assert cli("-m", RANDOM_MAP, "-a", RANDOM_SCEN, "-k", 5, "--outputPaths", paths).returncode == 0
    assert paths.read_text().startswith("0:(")
    done = cli("-m", ROOM_MAP, "-a", ROOM_SCEN, "-k", 30, "--nodeLimit", 5, "--outputPaths", paths)
    assert done.returncode == 0 and done.stdout.startswith("node_limit ")
    assert not paths.exists(), "a paths file of another run was left in place"


def test_the_paths_file_is_replaced_whole(tmp_path):
    paths = tmp_path / "paths.txt"
    paths.write_text("old\n")
    assert cli("-m", RANDOM_MAP, "-a", RANDOM_SCEN, "-k", 5, "--outputPaths", paths).returncode == 0
    text = paths.read_text()
    assert text.startswith("0:(") and "old" not in text
    assert sorted(p.name for p in tmp_path.iterdir()) == ["paths.txt"], "a temporary file was left behind"


FULL_DISK_PROBE = r"""
import resource, signal, sys, mlcbs
signal.signal(signal.SIGXFSZ, signal.SIG_IGN)       # writes past the limit fail with EFBIG, as on a full disk
resource.setrlimit(resource.RLIMIT_FSIZE, (8192, 8192))
inst = mlcbs.Instance.random(mlcbs.Grid.load(sys.argv[1]), 18, 1)  # 60 recorded nodes, over 100 kB
try:
    with mlcbs.DatasetWriter(sys.argv[2] + "/d.svmrank", sys.argv[2] + "/d.csv", "x") as w:
        mlcbs.solve(inst, node_limit=50, recorder=w)
except mlcbs.InputError as e:
    print("reported:", e)
"""


def test_a_dataset_write_error_is_reported_not_lost(tmp_path):
    done = subprocess.run([sys.executable, "-c", FULL_DISK_PROBE, str(REPO / "maps/paper/random-20-20-25-v1.map"),
                           str(tmp_path)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("reported: ") and "write error" in done.stdout, done.stdout


# ---------------------------------------------------------------- CSVs stay well formed

def test_concurrent_executables_write_one_header(tmp_path):
    stats = tmp_path / "stats.csv"
    procs = [subprocess.Popen([EXE, "-m", str(RANDOM_MAP), "-a", str(RANDOM_SCEN), "-k", "8", "--seed", str(s),
                               "-o", str(stats)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE) for s in range(8)]
    assert all(p.wait(timeout=120) == 0 for p in procs)
    lines = stats.read_text().splitlines()
    assert len(lines) == 9 and lines[0].startswith("map,scen,k,solver,seed,status")
    assert sorted(int(r["seed"]) for r in csv.DictReader(lines)) == list(range(8))


def _append_many(args):
    path, worker = args
    for i in range(25):
        append_row(Path(path), {"worker": worker, "i": i, "pad": "x" * 200})


def test_concurrent_python_appends_write_whole_rows(tmp_path):
    path = tmp_path / "rows.csv"
    with multiprocessing.get_context("spawn").Pool(4) as pool:
        pool.map(_append_many, [(str(path), w) for w in range(4)])
    rows = list(read_rows(path))
    assert len(rows) == 100 and path.read_text().count("worker,i,pad") == 1
    assert all(r["pad"] == "x" * 200 for r in rows)


def test_a_torn_last_line_is_cut_off_before_the_next_row(tmp_path):
    stats = tmp_path / "stats.csv"
    assert cli("-m", RANDOM_MAP, "-a", RANDOM_SCEN, "-k", 5, "-o", stats).returncode == 0
    with open(stats, "a") as f:
        f.write("random-32-32-20.map,random-32-32-20-random-1.scen,5,CBSH2")  # killed mid-row
    done = cli("-m", RANDOM_MAP, "-a", RANDOM_SCEN, "-k", 6, "-o", stats)
    assert done.returncode == 0 and "cut off a torn last line" in done.stderr
    rows = list(csv.DictReader(open(stats)))
    assert [r["k"] for r in rows] == ["5", "6"] and all(r["status"] == "optimal" for r in rows)


def test_python_resume_ignores_and_repairs_a_torn_last_line(tmp_path):
    path = tmp_path / "r.csv"
    row = {"map": "m", "scen": "s", "k": 1, "solver": "x", "seed": 0, "status": "optimal"}
    append_row(path, row)
    with open(path, "a") as f:
        f.write("m,s,2,x,0,opt")
    assert [r["k"] for r in read_rows(path)] == ["1"]
    assert append_row(path, {**row, "k": 3}) == len("m,s,2,x,0,opt")
    assert [r["k"] for r in read_rows(path)] == ["1", "3"]


def test_a_failed_merge_leaves_no_files_under_the_final_names(tmp_path):
    from mlcbs.learning.collect import collect, merge
    out = tmp_path / "d"
    list(collect([InstanceSpec.random(str(REPO / "maps" / "paper" / "random-20-20-25-v1.map"), 8, 1)], out, time_limit=20))
    sidecar = next(p for p in out.glob("*.csv") if p.name != "manifest.csv")
    with open(sidecar, "a") as f:
        f.write("999999,broken\n")  # a sidecar row whose node is not in the SVMrank file
    with pytest.raises(mlcbs.InputError, match="qid 999999"):
        merge([out], tmp_path / "merged")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["d"], "a merge that failed left files behind"


def test_one_dataset_writer_shared_by_threads_writes_whole_nodes(tmp_path):
    grid = mlcbs.Grid.load(REPO / "maps" / "paper" / "random-20-20-25-v1.map")
    with mlcbs.DatasetWriter(str(tmp_path / "d.svmrank"), str(tmp_path / "d.csv"), "shared") as writer:
        threads = [threading.Thread(target=mlcbs.solve, args=(mlcbs.Instance.random(grid, 18, s),),  # 60 + 32 nodes
                                    kwargs={"time_limit": 30, "node_limit": 200, "recorder": writer}) for s in (1, 5)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        written = writer.nodes_written
    lines = (tmp_path / "d.svmrank").read_text().splitlines()
    assert written > 0 and all(len(line.split()) == 2 + len(mlcbs.feature_names()) for line in lines)
    qids = [int(line.split()[1][4:]) for line in lines]
    assert sorted(set(qids)) == list(range(1, written + 1))
    assert all(a <= b for a, b in zip(qids, qids[1:])), "nodes of different threads were interleaved"


# ---------------------------------------------------------------- special files

@pytest.mark.parametrize("kind", ["fifo", "dev-zero", "directory"])
def test_special_files_are_refused_at_once(tmp_path, kind):
    if kind == "fifo":
        target = tmp_path / "map.fifo"
        os.mkfifo(target)
        message = "is a FIFO, not a regular file"
    elif kind == "dev-zero":
        target, message = Path("/dev/zero"), "is a character device, not a regular file"
    else:
        target, message = tmp_path, "is a directory, not a file"
    for args in (["-m", target, "-a", RANDOM_SCEN], ["-m", RANDOM_MAP, "-a", target]):
        done = cli(*args, "-k", 3, timeout=10)
        assert done.returncode == 2 and message in done.stderr, done.stderr
    with pytest.raises(mlcbs.InputError, match=message):
        mlcbs.Grid.load(target)


def test_a_runaway_line_is_refused(tmp_path):
    bad = tmp_path / "long.scen"
    bad.write_bytes(b"version 1\n" + b"0" * 100_000)
    done = cli("-m", RANDOM_MAP, "-a", bad, "-k", 3)
    assert done.returncode == 2 and "long.scen:2: line is longer than 65536 bytes" in done.stderr


# ---------------------------------------------------------------- the container's memory limit

def _cgroup_v1_dir() -> Path | None:
    """A new child of this process's v1 memory cgroup, or None where cgroups cannot be made here."""
    for line in Path("/proc/self/cgroup").read_text().splitlines():
        _, controllers, path = line.split(":", 2)
        if "memory" in controllers.split(","):
            parent = Path("/sys/fs/cgroup/memory") / path.lstrip("/")
            child = parent / f"mlcbs-test-{os.getpid()}"
            try:
                child.mkdir()
                return child
            except OSError:
                return None
    return None


def test_the_default_memory_limit_respects_the_cgroup_limit(tmp_path):
    child = _cgroup_v1_dir()
    if child is None:
        pytest.skip("no writable cgroup v1 memory hierarchy here (the fake-tree C++ test covers the parsing)")
    try:
        (child / "memory.limit_in_bytes").write_text(str(150 << 20))
        enter = f"echo $$ > {child}/cgroup.procs && exec "
        probe = subprocess.run(["sh", "-c", enter + f"{sys.executable} -c 'import mlcbs; print(mlcbs.default_memory_limit_mb())'"],
                               capture_output=True, text=True, timeout=60)
        assert probe.returncode == 0, probe.stderr
        assert float(probe.stdout) == pytest.approx(0.8 * 150, rel=0.01)
        # A hard instance grows past 120 MB: it must stop with memory_limit, not be killed by the kernel (137).
        # (The paper's baseline: with the default reasoning this instance is solved in a few MB.)
        done = subprocess.run(["sh", "-c", enter + f"{EXE} -m {ROOM_MAP} -a {ROOM_SCEN} -k 30 -t 120 --config CBSH2-WDG"],
                              capture_output=True, text=True, timeout=180)
        assert done.returncode == 0, (done.returncode, done.stderr)
        assert done.stdout.startswith("memory_limit "), done.stdout
        # A map whose grid alone would not fit is refused from its header, before it is read.
        big = tmp_path / "big.map"
        try:
            big.write_text("type octile\nheight 4096\nwidth 4096\nmap\n" + ("." * 4096 + "\n") * 4096)
            done = subprocess.run(["sh", "-c", enter + f"{EXE} -m {big.resolve()} -a {RANDOM_SCEN} -k 1"],
                                  capture_output=True, text=True, timeout=60)
            assert done.returncode == 2 and "more than the memory this process may use" in done.stderr, done.stderr
        finally:
            big.unlink(missing_ok=True)
    finally:
        for _ in range(50):
            try:
                child.rmdir()
                break
            except OSError:
                time.sleep(0.1)


# ---------------------------------------------------------------- messages and paths

def test_messages_escape_terminal_escapes_and_bytes_that_are_not_utf8(tmp_path):
    bad = tmp_path / "esc.map"
    bad.write_bytes(b"type octile\nheight 1\nwidth 2\nmap\n.\x1b\n")
    done = subprocess.run([EXE, "-m", str(bad), "-a", str(RANDOM_SCEN), "-k", "1"], capture_output=True)
    assert done.returncode == 2 and b"\x1b" not in done.stderr and b"\\x1b" in done.stderr
    bad.write_bytes(b"type octile\nheight 1\nwidth 2\nmap\n.\xff\n")
    with pytest.raises(mlcbs.InputError, match=r"unknown map character '\\xff'"):
        mlcbs.Grid.load(bad)


def test_python_reading_a_file_that_is_not_utf8_raises_input_error(tmp_path):
    from mlcbs.learning.ranker import load_model
    model = tmp_path / "m.json"
    model.write_bytes(b'{"weights": "\xff"}')
    with pytest.raises(mlcbs.InputError, match="m.json:1: not UTF-8 text"):
        load_model(model)


def test_path_like_arguments_are_accepted_and_a_nul_is_refused(tmp_path):
    inst = mlcbs.Instance.load(RANDOM_MAP, RANDOM_SCEN, 4)  # pathlib.Path
    assert inst.grid.path == str(RANDOM_MAP)
    inst.write_scen(tmp_path / "out.scen", "random-32-32-20.map")
    assert mlcbs.Instance.load(RANDOM_MAP, tmp_path / "out.scen", 4).starts == inst.starts
    with pytest.raises(mlcbs.InputError, match="NUL"):
        mlcbs.Grid.load(str(RANDOM_MAP) + "\0.other")
    with pytest.raises(mlcbs.InputError, match="NUL"):
        mlcbs.DatasetWriter(str(tmp_path / "a\0b"), str(tmp_path / "c"), "x")

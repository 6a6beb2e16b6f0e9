"""Every Python entry point answers bad input as the executable does: one `error:` line naming the file, exit status 2
for bad input and 4 for an output that cannot be written, no traceback, no hang; and a failed write leaves nothing
under the final names, so that the same command can be run again.

The inputs of each class (a FIFO, a device, a directory, a missing file, text that is not UTF-8, JSON nested too deep
or with a huge number, an empty or unlearnable data set) go to each reader (models, data sets, results, sidecars);
the outputs to a full disk: a small tmpfs mounted for the test where the machine allows it, else /dev/full."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import mlcbs
from conftest import MAPS, REPO
from mlcbs.files import MAX_JSON_DEPTH, read_json, read_rows, read_text

EXE = shutil.which("mlcbs")
SMALL_MAP = REPO / "maps" / "paper" / "random-20-20-25-v1.map"
RANDOM_MAP, RANDOM_SCEN = MAPS / "random-32-32-20.map", MAPS / "random-32-32-20-random-1.scen"


def bad_inputs(folder: Path) -> dict[str, Path]:
    """One input of each class the readers refuse, by name."""
    folder.mkdir(parents=True, exist_ok=True)
    fifo = folder / "fifo.json"
    os.mkfifo(fifo)
    (folder / "a-directory.json").mkdir()
    (folder / "latin1.json").write_bytes(b'{"schema_version": 2, "caf\xe9": 1}')
    (folder / "deep.json").write_text("[" * 100_000 + "]" * 100_000)
    (folder / "huge-number.json").write_text('{"weights": [' + "9" * 100_000 + "]}")
    return {"fifo": fifo, "device": Path("/dev/zero"), "directory": folder / "a-directory.json",
            "missing": folder / "missing.json", "not-utf8": folder / "latin1.json", "deep": folder / "deep.json",
            "huge-number": folder / "huge-number.json"}


BAD_KINDS = ["fifo", "device", "directory", "missing", "not-utf8", "deep", "huge-number"]
REASONS = {"fifo": "is a FIFO", "device": "is a character device", "directory": "is a directory",
           "missing": "cannot be read", "not-utf8": "not UTF-8", "deep": f"nested deeper than {MAX_JSON_DEPTH}",
           "huge-number": "digits"}


def command(*argv, cwd=REPO, timeout=120):
    return subprocess.run([str(a) for a in argv], capture_output=True, text=True, cwd=cwd, timeout=timeout)


def assert_refused(done: subprocess.CompletedProcess, status: int, *needles: str) -> None:
    """Exit `status`, a last stderr line `error: ...` holding every needle, and no traceback."""
    assert done.returncode == status, (done.returncode, done.stderr[-2000:])
    assert "Traceback" not in done.stderr, done.stderr[-2000:]
    last = done.stderr.strip().splitlines()[-1]
    assert last.startswith(("error: ", "mlcbs: error: ")), done.stderr[-2000:]
    for needle in needles:
        assert needle in last, (needle, last)


# ---------------------------------------------------------------- the one reader, in process

@pytest.mark.parametrize("kind", BAD_KINDS)
def test_the_model_reader_refuses_each_bad_input_naming_the_file(tmp_path, kind):
    path = bad_inputs(tmp_path)[kind]
    with pytest.raises(mlcbs.InputError) as e:
        mlcbs.read_model(path)
    assert str(path) in str(e.value) and REASONS[kind] in str(e.value)


@pytest.mark.parametrize("kind", ["fifo", "device", "directory", "missing", "not-utf8"])
def test_the_text_and_csv_readers_refuse_each_bad_input(tmp_path, kind):
    path = bad_inputs(tmp_path)[kind]
    for read in (read_text, lambda p: list(read_rows(p))):
        with pytest.raises(mlcbs.InputError, match=REASONS[kind]):
            read(path)


def test_size_and_depth_bounds_hold_and_what_is_within_them_reads(tmp_path):
    ok = tmp_path / "ok.json"
    ok.write_text("[" * MAX_JSON_DEPTH + "]" * MAX_JSON_DEPTH)
    assert read_json(ok) is not None
    ok.unlink()
    ok.write_text("[" * (MAX_JSON_DEPTH + 1) + "]" * (MAX_JSON_DEPTH + 1))
    with pytest.raises(mlcbs.InputError, match="nested deeper"):
        read_json(ok)
    huge = tmp_path / "huge.json"  # sparse: no disk is used
    with open(huge, "wb") as f:
        f.truncate(65 << 20)
    with pytest.raises(mlcbs.InputError, match="huge.json: is 68157440 bytes, more than the"):
        mlcbs.read_model(huge)
    big = tmp_path / "big.txt"
    big.write_text("x" * 2000)
    with pytest.raises(mlcbs.InputError, match="2000 bytes, more than the 1000 accepted"):
        read_text(big, max_bytes=1000)
    wide = tmp_path / "wide.csv"
    wide.write_text("a,b\n" + "x" * 200_000 + ",1\n")  # a field over the csv module's limit
    with pytest.raises(mlcbs.InputError, match=r"wide.csv:\d+: not a CSV row"):
        list(read_rows(wide))


# ---------------------------------------------------------------- each command, in a process

def ranker(*args):
    return command(sys.executable, "-m", "mlcbs.learning.ranker", *args)


@pytest.mark.parametrize("kind", ["fifo", "device", "directory", "missing", "not-utf8"])
def test_the_commands_refuse_each_bad_input_with_status_2(tmp_path, kind):
    bad = bad_inputs(tmp_path / "in")[kind]
    out = tmp_path / "out"
    assert_refused(ranker(bad, "--out", out / "m.json"), 2, str(bad))
    assert_refused(command("mlcbs-report", bad, "--out", out / "report"), 2, str(bad))
    collection = tmp_path / "collection"  # a collection folder whose manifest is the bad input
    collection.mkdir()
    (collection / "manifest.csv").symlink_to(bad)
    assert_refused(command(sys.executable, "-m", "mlcbs.learning.collect", "--merge", collection, "--into", out / "set"), 2,
                   "manifest.csv")
    assert not out.exists()


@pytest.mark.parametrize("kind", ["fifo", "directory", "not-utf8"])
def test_the_experiment_app_refuses_a_bad_results_file_or_model_with_status_2(tmp_path, kind):
    bad = bad_inputs(tmp_path / "in")[kind]
    hydra = [f"hydra.run.dir={tmp_path / 'run'}", f"hydra.sweep.dir={tmp_path / 'multirun'}"]
    if kind != "not-utf8":  # a results file that is a FIFO or a directory
        done = command("mlcbs-experiment", "map=empty-16-16", "solver=icbs", "k=4", f"results={bad}", *hydra)
        assert_refused(done, 2, str(bad))  # read first, to resume: an input
    results = tmp_path / "runs.csv"
    for mode in ([], ["--multirun"]):  # a single run and a sweep: the same line and status
        done = command("mlcbs-experiment", *mode, "map=random-20-20-25-v1", "solver=ml", f"solver.model={bad}", "k=4",
                       f"results={results}", *hydra)
        assert_refused(done, 2, str(bad))
    assert not results.exists()


@pytest.mark.parametrize("kind", ["fifo", "not-utf8", "bad-yaml", "deep-yaml"])
def test_the_experiment_app_refuses_a_bad_config_folder_with_status_2(tmp_path, kind):
    configs = tmp_path / "conf"
    (configs / "experiment").mkdir(parents=True)
    bad = configs / "experiment" / "mine.yaml"
    if kind == "fifo":
        os.mkfifo(bad)
    elif kind == "not-utf8":
        bad.write_bytes(b"k: caf\xe9\n")
    elif kind == "bad-yaml":
        bad.write_text("k: [1, 2\n")
    else:
        bad.write_text("k: " + "[" * 5000 + "]" * 5000 + "\n")
    done = command("mlcbs-experiment", "-cd", configs, "+experiment=mine", f"hydra.run.dir={tmp_path / 'run'}")
    assert_refused(done, 2, str(bad))


def test_a_malformed_job_cell_in_a_results_file_is_an_error_naming_the_file(tmp_path):
    results = tmp_path / "runs.csv"
    done = command(EXE, "-m", RANDOM_MAP, "-a", RANDOM_SCEN, "-k", 3, "-o", results)
    assert done.returncode == 0, done.stderr
    rows = results.read_text().splitlines()
    header = rows[0].split(",") + ["job"]
    results.write_text(",".join(header) + "\n" + rows[1] + ',"[[[[' + "[" * 100 + '"\n')
    assert_refused(command("mlcbs-report", results, "--time-limit", 60, "--out", tmp_path / "report"), 2, str(results), "job")


def unlearnable_sets(folder: Path) -> dict[str, Path]:
    folder.mkdir(parents=True, exist_ok=True)
    empty = folder / "empty.svmrank"
    empty.write_text("")
    one_label = folder / "one-label.svmrank"  # two nodes, every conflict labelled 0: no pair to rank
    one_label.write_text("".join(f"0 qid:{q} 1:{v} 2:0.5\n" for q in (1, 2) for v in (0.1, 0.9)))
    return {"empty": empty, "one-label": one_label}


@pytest.mark.parametrize("kind", ["empty", "one-label"])
def test_the_ranker_refuses_a_data_set_it_cannot_learn_from(tmp_path, kind):
    data = unlearnable_sets(tmp_path)[kind]
    assert_refused(ranker(data, "--out", tmp_path / "m.json"), 2, str(data), "nothing to learn")
    assert not (tmp_path / "m.json").exists()


# ---------------------------------------------------------------- Python validates solver options as the executable

@pytest.mark.parametrize("python, flags", [({"o0_when_cardinals": True}, ["--o0WhenCardinals", "1"]),
                                           ({"selector": "o2", "shortlist": 3}, ["--selector", "o2", "--shortlist", "3"]),
                                           ({"selector": "linear"}, ["--selector", "linear"])])
def test_python_refuses_the_model_options_without_a_model_as_the_executable_does(python, flags):
    inst = mlcbs.Instance.load(str(RANDOM_MAP), str(RANDOM_SCEN), 3)
    with pytest.raises(mlcbs.InputError) as e:
        mlcbs.solve(inst, **python)
    done = command(EXE, "-m", RANDOM_MAP, "-a", RANDOM_SCEN, "-k", 3, *flags)
    assert done.returncode == 2 and done.stderr.strip() == f"mlcbs: error: {e.value}", (str(e.value), done.stderr)


# ---------------------------------------------------------------- a full disk leaves nothing under the final names

@pytest.fixture
def full_disk(tmp_path):
    """A folder on a tmpfs of 64 KB, filled to the last byte (skipped where tmpfs cannot be mounted: the /dev/full
    tests below cover those machines). Yields (folder, free): free() removes the filler."""
    folder = tmp_path / "tiny"
    folder.mkdir()
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(folder)],
                      capture_output=True).returncode != 0:
        pytest.skip("cannot mount a tmpfs here (not root): /dev/full stands in")
    filler = folder / ".filler"

    def fill():
        fd = os.open(filler, os.O_WRONLY | os.O_CREAT)
        try:
            while os.write(fd, b"\0" * 512) > 0:
                pass
        except OSError:
            pass
        finally:
            os.close(fd)

    try:
        fill()
        yield folder, lambda: filler.unlink()
    finally:
        subprocess.run(["umount", "-l", str(folder)], capture_output=True)


def names_in(folder: Path) -> set[str]:
    return {p.name for p in folder.iterdir()} - {".filler"}


def test_collect_on_a_full_disk_leaves_nothing_and_reruns(full_disk):
    folder, free = full_disk
    prefix = folder / "d"
    run = lambda: command(EXE, "-m", RANDOM_MAP, "-a", RANDOM_SCEN, "-k", 20, "--nodeLimit", 30, "--collect", prefix)
    assert_refused(run(), 4, "d.")
    assert names_in(folder) == set()
    free()
    done = run()
    assert done.returncode == 0, done.stderr
    assert names_in(folder) == {"d.svmrank", "d.csv"}


def test_python_collection_on_a_full_disk_leaves_nothing(full_disk):
    folder, _ = full_disk
    done = command(sys.executable, "-m", "mlcbs.learning.collect", SMALL_MAP, "--k", 12, "--seeds", 1, "--out", folder / "c",
                   "--workers", 1, "--time-limit", 5)
    assert_refused(done, 4)
    left = set(os.listdir(folder / "c")) if (folder / "c").exists() else set()
    assert not {n for n in left if n.endswith((".svmrank", ".csv")) or ".partial" in n}, left


def test_the_report_merge_ranker_and_experiment_on_a_full_disk_leave_nothing(full_disk, tmp_path):
    folder, _ = full_disk
    results = tmp_path / "runs.csv"
    done = command(EXE, "-m", RANDOM_MAP, "-a", RANDOM_SCEN, "-k", 5, "-o", results)
    assert done.returncode == 0
    assert_refused(command("mlcbs-report", results, "--time-limit", 60, "--out", folder / "report"), 4, "report")
    assert not (folder / "report").exists() or names_in(folder / "report") == set()
    source = tmp_path / "collected"
    done = command(sys.executable, "-m", "mlcbs.learning.collect", SMALL_MAP, "--k", 18, "--seeds", 1, "--out", source,
                   "--workers", 1, "--time-limit", 5)
    assert done.returncode == 0, done.stderr[-2000:]
    assert_refused(command(sys.executable, "-m", "mlcbs.learning.collect", "--merge", source, "--into", folder / "set"), 4)
    assert_refused(ranker(next(source.glob("*.svmrank")), "--out", folder / "m.json"), 4, "m.json")
    hydra = [f"hydra.run.dir={tmp_path / 'run'}"]
    assert_refused(command("mlcbs-experiment", "map=empty-16-16", "solver=icbs", "k=4",
                           f"results={folder / 'runs.csv'}", *hydra), 4, "runs.csv")
    assert names_in(folder) - {"runs.csv.lock"} <= {"report"}  # the results file's lock is not a result


def test_a_device_as_an_output_is_refused(tmp_path):
    results = tmp_path / "runs.csv"
    assert command(EXE, "-m", RANDOM_MAP, "-a", RANDOM_SCEN, "-k", 5, "-o", results).returncode == 0
    assert_refused(command("mlcbs-report", results, "--time-limit", 60, "--out", "/dev/full"), 4, "/dev/full")
    hydra = [f"hydra.run.dir={tmp_path / 'run'}"]
    assert_refused(command("mlcbs-experiment", "map=empty-16-16", "solver=icbs", "k=4", "results=/dev/full", *hydra),
                   2, "/dev/full: is a character device")  # a results file is read first, to resume

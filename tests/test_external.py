"""External solvers in the frontier benchmark (benchmarks.external, frontier --external): CBSH2-RTC's output parsed
from files of a real run (tests/fixtures/cbsh2rtc: its stats CSVs and paths files, no code of theirs), the runner
with real executables (mlcbs itself in its own dialect; scripts that pin, cap, hang, lie or write garbage), the
command line end to end with a stand-in speaking CBSH2-RTC's command line, the report's use of measured rows, and,
when MLCBS_CBSH2RTC / MLCBS_CHBP name the built solvers, one real instance each."""

import dataclasses
import os
import shutil
import sys
import tempfile
import textwrap
from pathlib import Path

import pandas as pd
import pytest

import mlcbs
from benchmarks import external, frontier, frontier_report
from mlcbs.files import read_rows

REPO = Path(__file__).resolve().parents[1]
MAPS = REPO / "maps" / "movingai"
FIXTURES = REPO / "tests" / "fixtures" / "cbsh2rtc"
EXE = shutil.which("mlcbs")
RANDOM = (MAPS / "random-32-32-20.map", MAPS / "random-32-32-20-random-1.scen")


def script(path: Path, body: str) -> str:
    path.write_text("#!/bin/sh\n" + textwrap.dedent(body))
    path.chmod(0o755)
    return str(path)


def replay(tmp_path: Path, csv: str, paths: str | None, extra: str = "") -> str:
    """An executable in CBSH2-RTC's command line that writes the given stats and paths files as its output."""
    copy_paths = f'cp "{paths}" "$P"' if paths else ":"
    return script(tmp_path / "replay", f"""\
        while [ $# -gt 0 ]; do case "$1" in -o) O="$2"; shift;; --outputPaths) P="$2"; shift;; esac; shift; done
        {extra}
        cp "{csv}" "$O"; {copy_paths}
        """)


# --- CBSH2-RTC's output, from a real run ---

def test_stats_of_real_cbsh2rtc_runs():
    solved = external.CBSH2RTC.stats(FIXTURES / "solved.csv")
    assert solved == external.Stats("optimal", 181, 0.001286, hl_expanded=1, hl_generated=3, ll_expanded=615,
                                    lower_bound=181.0, root_cost=177)
    timeout = external.CBSH2RTC.stats(FIXTURES / "timeout.csv")
    assert (timeout.status, timeout.cost, timeout.runtime_s, timeout.hl_expanded) == ("timeout", None, 0.210379, 84)
    chbp = external.CBSH2RTC.stats(FIXTURES / "chbp-solved.csv")  # the fork's CSV: more columns, the same ones first
    assert (chbp.status, chbp.cost, chbp.runtime_s, chbp.hl_expanded) == ("optimal", 1016, 0.151993, 46)


@pytest.mark.parametrize("paths, k, cost", [("solved-paths.txt", 8, 181), ("chbp-solved-paths.txt", 45, 1016)])
def test_paths_of_real_cbsh2rtc_runs_pass_the_validator(paths, k, cost):
    instance = mlcbs.Instance.load(*RANDOM, k)
    read = external.CBSH2RTC.paths(FIXTURES / paths, instance)
    assert len(read) == k
    assert read[0][0] == instance.starts[0] and read[0][-1] == instance.goals[0]  # (row,col) read as (x, y)
    assert mlcbs.validate(instance, read) == cost


def test_unparseable_output_names_the_file(tmp_path):
    bad = tmp_path / "paths.txt"
    bad.write_text("Agent 0: (16,5)->(17,5)->\nAgent 2: (1,1)->\n")
    with pytest.raises(mlcbs.InputError, match=f"{bad}:2: not a line `Agent 1: "):
        external.CBSH2RTC.paths(bad, mlcbs.Instance.load(*RANDOM, 3))
    csv = tmp_path / "stats.csv"
    csv.write_text("runtime,#high-level expanded,solution cost\n0.1,x,5\n")
    with pytest.raises(mlcbs.InputError, match=f"{csv}:2: column '#high-level expanded' is 'x', not a number"):
        external.CBSH2RTC.stats(csv)
    csv.write_text("runtime,#high-level expanded,solution cost\n0.1,3,-7\n")
    with pytest.raises(mlcbs.InputError, match="'solution cost' is -7"):
        external.CBSH2RTC.stats(csv)


# --- the runner, with real executables ---

def test_mlcbs_in_its_own_dialect_runs_end_to_end():
    if EXE is None:
        pytest.fail("the mlcbs executable is not on PATH (pip install .)", pytrace=False)
    solver = external.Solver("mlcbs-exe", EXE, dialect=external.MLCBS)
    solver.check(MAPS)
    instance = mlcbs.Instance.load(*RANDOM, 20)
    expected = mlcbs.solve(instance, time_limit=60)
    out = external.run(solver, *RANDOM, 20, 60, core=min(os.sched_getaffinity(0)))
    assert (out.status, out.cost, out.problem) == ("optimal", expected.cost, "")
    assert out.hl_expanded == expected.stats["hl_expanded"] and 0 < out.runtime_s <= out.cpu_s + 0.05
    assert out.peak_rss_mb is None or 1 < out.peak_rss_mb < 1000
    stopped = external.run(solver, MAPS / "random-32-32-20.map", RANDOM[1], 60, 0.2)
    assert (stopped.status, stopped.cost) == ("timeout", None)


def test_a_run_is_pinned_capped_and_its_solution_checked(tmp_path):
    seen = tmp_path / "seen.txt"
    exe = replay(tmp_path, FIXTURES / "solved.csv", FIXTURES / "solved-paths.txt",
                 f'grep Cpus_allowed_list /proc/self/status > "{seen}"; ulimit -v >> "{seen}"')
    core = max(os.sched_getaffinity(0))
    out = external.run(external.Solver("replay", exe), *RANDOM, 8, 30, core=core, memory_mb=512)
    assert (out.status, out.cost, out.runtime_s, out.hl_expanded) == ("optimal", 181, 0.001286, 1)
    affinity, limit = seen.read_text().split("\n")[:2]
    assert affinity.split() == ["Cpus_allowed_list:", str(core)] and limit == str(512 * 1024)
    # the same output for another instance: the validator refuses it (another agent's start)
    other = external.run(external.Solver("replay", exe), MAPS / "random-32-32-20.map",
                         MAPS / "random-32-32-20-random-2.scen", 8, 30)
    assert other.status == "invalid" and "start" in other.problem


def test_a_wrong_cost_or_missing_paths_is_invalid_not_optimal(tmp_path):
    lying = tmp_path / "lying.csv"
    lying.write_text((FIXTURES / "solved.csv").read_text().replace(",181,181,177,", ",180,180,177,"))
    out = external.run(external.Solver("liar", replay(tmp_path, lying, FIXTURES / "solved-paths.txt")), *RANDOM, 8, 30)
    assert (out.status, out.problem) == ("invalid", "reported cost 180, its paths' sum of costs is 181")
    out = external.run(external.Solver("nopaths", replay(tmp_path, FIXTURES / "solved.csv", None)), *RANDOM, 8, 30)
    assert (out.status, out.problem) == ("invalid", "solved, but no paths file to check")


def test_a_hung_run_is_killed_as_a_timeout_and_a_crash_is_crashed(tmp_path):
    hang = external.Solver("hang", script(tmp_path / "hang", "exec sleep 60\n"))
    out = external.run(hang, *RANDOM, 8, 0.2, kill_after=0.5)
    assert (out.status, out.runtime_s, out.problem) == ("timeout", 0.2, "killed after 0.5 s of wall clock")
    crash = external.Solver("crash", script(tmp_path / "crash", "echo boom >&2; kill -9 $$\n"))
    out = external.run(crash, *RANDOM, 8, 1)
    assert out.status == "crashed" and out.problem.startswith("killed by signal 9, no stats file: boom")


def test_garbage_output_is_an_input_error_naming_the_file(tmp_path, monkeypatch):
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))  # the run's folder is kept: here, not in /tmp
    garbage = tmp_path / "garbage.csv"
    garbage.write_text("a,b\n1,2\n")
    exe = replay(tmp_path, garbage, None)
    with pytest.raises(mlcbs.InputError, match=r"/stats\.csv:2: no 'runtime', .* \(from .*replay\)"):
        external.run(external.Solver("garbage", exe), *RANDOM, 8, 1)


def test_a_solver_spec_and_its_bad_input():
    full = external.Solver.parse(f"CBSH2-RTC-full={shutil.which('true')}")
    assert full.flags == tuple(external.PRESETS["CBSH2-RTC-full"])  # the reference's flags
    own = external.Solver.parse(f"CBSH2-RTC-full={shutil.which('true')}:--heuristics 'CG' -s 0")
    assert own.flags == ("--heuristics", "CG", "-s", "0")
    assert external.Solver.parse("other=true").flags == ()
    assert full.identity() != own.identity() and full.identity() == external.Solver.parse(
        f"CBSH2-RTC-full={shutil.which('true')}").identity()
    for spec, message in [("x", "not NAME=PATH"), ("x=/no/such/exe", "/no/such/exe: no such file"),
                          (f"x={REPO / 'README.md'}", "README.md: not executable"),
                          (f"x={REPO}", "not a regular file"), ("a:b=true", "letters, digits"),
                          ("CBSH2-WDG=true", "an mlcbs configuration's")]:
        with pytest.raises(mlcbs.InputError, match=message):
            external.Solver.parse(spec)


# --- the command line, end to end ---

STAND_IN = '''\
"""A stand-in for CBSH2-RTC: its command line and output files, solved by mlcbs (--cost-offset N lies by N)."""
import argparse
import mlcbs
p = argparse.ArgumentParser()
for flag in ("-m", "-a", "-o", "--outputPaths", "-s"):
    p.add_argument(flag)
p.add_argument("-k", type=int)
p.add_argument("-t", type=float)
p.add_argument("--cost-offset", type=int, default=0)
a = p.parse_args()
instance = mlcbs.Instance.load(a.m, a.a, a.k)
r = mlcbs.solve(instance, time_limit=a.t, clock="cpu")
cost = r.cost + a.cost_offset if r.status == "optimal" else -1
with open(a.o, "a") as f:
    f.write("runtime,#high-level expanded,solution cost,solver name\\n")
    f.write(f"{r.stats['runtime_s']},{r.stats['hl_expanded']},{cost},stand-in\\n")
if r.status == "optimal":
    with open(a.outputPaths, "w") as f:
        for i, path in enumerate(r.paths):
            f.write(f"Agent {i}: " + "".join(f"({y},{x})->" for x, y in path) + "\\n")
'''


def test_frontier_runs_external_solvers_beside_mlcbs_and_resumes(tmp_path, monkeypatch, capsys):
    if EXE is None:
        pytest.fail("the mlcbs executable is not on PATH (pip install .)", pytrace=False)
    monkeypatch.setitem(frontier.SUITES, "frontier", dataclasses.replace(frontier.FRONTIER, maps=(("empty-16-16", (2,)),),
                                                                              scenarios=(1, 2)))
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))  # a failed probe's folder is kept: here, not in /tmp
    stand_in = tmp_path / "stand_in.py"
    stand_in.write_text(STAND_IN)
    exe = script(tmp_path / "cbs", f'exec "{sys.executable}" "{stand_in}" "$@"\n')
    csv = tmp_path / "f.csv"
    args = ["--maps", str(MAPS), "--csv", str(csv), "--time-limit", "5", "--exe", EXE, "--configs", "CBSH2-WDG+T",
            "--reference", str(tmp_path / "none.csv"), "--external", f"CBSH2-RTC-full={exe}:-s 0"]
    assert frontier.main(args) == 0
    rows = list(read_rows(csv))
    assert [(r["scen"], r["solver"], r["status"]) for r in rows] == [
        (f"empty-16-16-random-{s}.scen", c, "optimal") for s in (1, 2) for c in ("CBSH2-WDG+T", "CBSH2-RTC-full")]
    assert rows[0]["cost"] == rows[1]["cost"] and rows[1]["version"].startswith("ext-")
    assert list(rows[1]) == list(rows[0])  # one header: the external rows fill the executable's columns
    text = (tmp_path / "f_table.txt").read_text()
    assert "measured in this run" in text and "CBSH2-RTC-full (measured)" in text
    assert "measured external runs whose solution mlcbs's validator refused: 0" in text
    capsys.readouterr()
    assert frontier.main(args) == 0
    assert capsys.readouterr().out.startswith(f"0 runs to do (4 in {csv})")
    # the same name with other flags is refused, not mixed in; a lying solver is invalid, listed by the report
    assert frontier.main(args[:-1] + [f"CBSH2-RTC-full={exe}:--cost-offset 1"]) == 2
    assert "CBSH2-RTC-full was measured with another executable or flags" in capsys.readouterr().err
    assert frontier.main(args[:-1] + [f"liar={exe}:--cost-offset -1", "--scenarios", "1"]) == 2  # the probe
    assert "gave status invalid on the probe" in capsys.readouterr().err
    assert frontier.main(args[:-1] + [f"liar={exe}:--cost-offset 0"]) == 0


# --- the report, on hand-made rows ---

def results(path: Path, rows: list[tuple]) -> Path:
    """rows: (solver, scen, status, cost, runtime_s, hl_expanded), room-32-32-4 k = 30."""
    pd.DataFrame([dict(map="room-32-32-4.map", scen=f"room-32-32-4-random-{s}.scen", k=30, solver=c, status=st,
                       cost=cost, runtime_s=t, hl_expanded=n, clock="cpu", time_limit=30)
                  for c, s, st, cost, t, n in rows]).to_csv(path, index=False)
    return path


def reference(path: Path, rows: list[tuple]) -> Path:
    """rows: (solver, scen, status, cost, runtime_s, hl_expanded), suite frontier, room-32-32-4 k = 30."""
    pd.DataFrame([dict(suite="frontier", map="room-32-32-4", k=30, scen=s, solver=c, status=st, cost=cost,
                       runtime_s=t, hl_expanded=n, peak_rss_mb=1, time_limit_s=30) for c, s, st, cost, t, n in rows]
                 ).to_csv(path, index=False)
    return path


def first(text: str, start: str) -> str:
    found = [s for s in text.splitlines() if s.startswith(start)]
    assert found, (start, text)
    return found[0]


def test_the_report_prefers_measured_rows_to_the_reference(tmp_path):
    tcr = "CBSH2-WDG+T+C+R"
    ours = [(tcr, 1, "optimal", 100, 0.5, 10), (tcr, 2, "optimal", 200, 1.0, 40), (tcr, 3, "timeout", None, 30, 9),
            ("CBSH2-RTC-full", 1, "optimal", 100, 2.0, 40), ("CBSH2-RTC-full", 2, "optimal", 200, 0.25, 10),
            ("CBSH2-RTC-full", 3, "invalid", 299, 1.0, 3), ("mine", 1, "optimal", 101, 1.0, 1)]
    # the reference's figures of CBSH2-RTC-full differ (they must not count); CHBP's are used
    ref = [("CBSH2-RTC-full", s, "optimal", 100 * s, 9.0, 99) for s in (1, 2, 3)] + \
          [("CBSH2-RTC-CHBP", 1, "optimal", 100, 1.0, 20), ("CBSH2-RTC-CHBP", 2, "timeout", None, 30, 9)]
    text = frontier_report.report_file(results(tmp_path / "f.csv", ours), [tcr], reference(tmp_path / "r.csv", ref))
    assert first(text, "measured in this run").endswith(": CBSH2-RTC-full, mine")
    assert first(text, "room-32-32-4              30").split() == ["room-32-32-4", "30", "2/3", "2/3", "1", "1/1"]
    # runtime: (0.5/2.0 * 1.0/0.25)^(1/2) = 1 on 2; CT nodes (10/40 * 40/10)^(1/2) = 1; CHBP 0.5 / 1.0
    full = first(text, "CBSH2-RTC-full")
    assert full.split()[:7] == ["CBSH2-RTC-full", "2/3", "2", "|", "1.00x", "on", "2"] and "(measured" in full
    assert first(text, "CBSH2-RTC-CHBP").split()[:7] == ["CBSH2-RTC-CHBP", "1", "1", "|", "0.50x", "on", "1"]
    assert first(text, "mine").split()[:7] == ["mine", "1/1", "1", "|", "0.50x", "on", "1"]
    nodes = text[text.index("CT nodes expanded: "):]
    assert first(nodes, "CBSH2-RTC-full").split() == ["CBSH2-RTC-full", "1.00x", "on", "2"]
    assert first(nodes, "CBSH2-RTC-CHBP").split() == ["CBSH2-RTC-CHBP", "0.50x", "on", "1"]
    assert first(text, "(a)").startswith(f"(a) PASS  best reasoning configuration {tcr} solved 2 >= "
                                         "CBSH2-RTC-full (measured) 2")
    # the measurement against the reference's figures of the same solver: (2/9 * 0.25/9)^(1/2) = 0.08
    assert first(text, "  CBSH2-RTC-full: status").endswith(
        "the same on 2 of 3; on the 2 both solve, CT nodes the same on 0, runtime measured / reference 0.08x on 2")
    assert "  mine: status" not in text  # no reference figures of it
    assert first(text, "measured external runs whose solution").endswith(": 1")
    assert "  room-32-32-4 k=30 scen 3: CBSH2-RTC-full claimed cost 299" in text
    # scen 1: mine's 101 against 100; scen 3: the reference's 300 is not compared with an invalid claim
    assert first(text, "optimal costs disagreeing").endswith(": 1 instances")
    assert "mine 101" in first(text, "  room-32-32-4 k=30 scen 1:")


def test_measured_rows_disagreeing_with_the_reference_figures_are_listed(tmp_path):
    ours = [("CBSH2-WDG+T+C+R", 1, "optimal", 100, 0.5, 10), ("CBSH2-RTC-full", 1, "optimal", 100, 1.0, 5)]
    ref = [("CBSH2-RTC-full", 1, "optimal", 101, 9.0, 99)]
    text = frontier_report.report_file(results(tmp_path / "f.csv", ours), ["CBSH2-WDG+T+C+R"],
                                       reference(tmp_path / "r.csv", ref))
    assert first(text, "optimal costs disagreeing").endswith(": 1 instances")
    assert "CBSH2-RTC-full (reference) 101" in first(text, "  room-32-32-4 k=30 scen 1:")
    # without a reference (other scenarios) the measured solver is still compared
    text = frontier_report.report_file(tmp_path / "f.csv", ["CBSH2-WDG+T+C+R"], None)
    assert first(text, "CBSH2-RTC-full").split()[:7] == ["CBSH2-RTC-full", "1/1", "1", "|", "0.50x", "on", "1"]
    assert first(text, "(d)").startswith("(d) n/a")


# --- the real solvers, when built (outside the project: /work/external/BUILD.md) ---

@pytest.mark.parametrize("name, env", [("CBSH2-RTC-full", "MLCBS_CBSH2RTC"), ("CBSH2-RTC-CHBP", "MLCBS_CHBP")])
def test_a_real_external_solver_solves_a_small_instance(name, env):
    exe = os.environ.get(env)
    if not exe:
        pytest.skip(f"{env} does not name the {name} executable")
    solver = external.Solver.parse(f"{name}={exe}")
    solver.check(MAPS)
    instance = mlcbs.Instance.load(*RANDOM, 30)
    out = external.run(solver, *RANDOM, 30, 30, core=min(os.sched_getaffinity(0)))
    assert (out.status, out.cost, out.problem) == ("optimal", mlcbs.solve(instance, time_limit=60).cost, "")
    assert out.hl_expanded >= 1 and out.runtime_s < 30

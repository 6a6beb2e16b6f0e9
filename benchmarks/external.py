"""External solvers beside mlcbs in the benchmarks: an executable given by path, run one process at a time pinned
to one core, its output parsed into the benchmark's row fields and its solution checked by mlcbs's validator.

    solver = external.Solver.parse("CBSH2-RTC-full=/work/external/CBSH2-RTC/build/cbs")   # NAME=PATH[:FLAGS]
    solver.check(maps)            # the executable exists, runs and solves a one-agent probe, or an InputError
    outcome = external.run(solver, map_path, scen_path, k, time_limit=30, core=1, memory_mb=4096)
    outcome.status, outcome.cost, outcome.runtime_s, outcome.hl_expanded, outcome.problem

A dialect is how an executable is called and how its output reads. CBSH2RTC is the command line of CBSH2-RTC
(Jiaoyang-Li/CBSH2-RTC) and of its fork CBSH2-RTC-CHBP (bshen95/CBSH2-RTC-CHBP):

    EXE -m MAP -a SCEN -k K -t SECONDS -o OUT.csv --outputPaths PATHS [FLAGS]

Its stats CSV has a header line and one row per run (CBS::saveResults): `runtime` (CPU seconds, clock()), `#high-level
expanded`, `#high-level generated`, `#low-level expanded`, `solution cost` (>= 0 solved; -1 time or node limit, -2
no solution, -3 node limit), `min f value`, `root g value`, ... Its paths file (CBS::savePaths, written only when
solved) has a line `Agent i: (row,col)->(row,col)->...->` per agent, row = y and col = x of the MovingAI scenario.
MLCBS is the mlcbs executable itself in the same role (its stats CSV and paths file, `--clock=cpu`): the runner's
tests drive it end to end with a real executable.

The names of PRESETS are the reference solvers of ../shared/reference (README.md there): given without FLAGS they take
the reference's flags, so that a measured row reproduces the reference's configuration.

A run's status: `optimal` (a solution the validator accepts at the reported cost), `invalid` (a claimed solution the
validator refuses, a missing paths file, or a reported cost other than the paths' sum of costs: counted unsolved and
listed by the report), `timeout` (the solver's own limit, or killed at KILL_FACTOR x the limit + KILL_SLACK s of
wall clock, as the reference's runs were), `no_solution`, `node_limit`, `crashed` (a non-zero exit, a signal, the
memory cap, or no stats row). An output that cannot be parsed is an InputError naming the file: the dialect or the
solver is wrong, and the benchmark stops (the run's files are kept for a look).
"""

from __future__ import annotations

import functools
import hashlib
import math
import os
import re
import shlex
import shutil
import signal
import subprocess
import tempfile
import threading
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Optional

import mlcbs
from mlcbs.errors import InputError
from mlcbs.files import read_rows, read_text

# The reference's configurations (../shared/reference/README.md): CBSH2-RTC's flags for each of its solver names.
_SCREEN = ["-s", "0"]
PRESETS = {
    "CBSH2-RTC-wdg": [*_SCREEN, "--heuristics", "WDG", "--rectangleReasoning", "None", "--corridorReasoning", "None",
                      "--targetReasoning", "0"],
    "CBSH2-RTC-full": [*_SCREEN, "--heuristics", "WDG", "--rectangleReasoning", "GR", "--corridorReasoning", "GC",
                       "--targetReasoning", "1"],
    "CBSH2-RTC-CHBP": [*_SCREEN, "--heuristics", "WDG", "--rectangleReasoning", "GR", "--corridorReasoning", "GC",
                       "--targetReasoning", "1", "--cluster_heuristics", "CHBP"],
}
KILL_FACTOR, KILL_SLACK = 2.0, 1.0  # a run still alive after 2x its limit (+1 s to start) is ended: a timeout
NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.+-]*")  # no ':' (the report's config_of splits a model off at it)
PROBE = ("empty-16-16.map", "empty-16-16-random-1.scen", 1)  # a one-agent solve every solver must get right


def _number(path: Path, line: int, column: str, text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not math.isfinite(value):
        raise InputError(f"{path}:{line}: column {column!r} is {text!r}, not a number")
    return value


def _one_row(path: Path, required: list[str]) -> dict:
    """The single row of a stats CSV, with its `required` columns present; an InputError naming the file."""
    rows = list(read_rows(path))
    if len(rows) != 1:
        raise InputError(f"{path}: {len(rows)} result rows, expected 1")
    missing = [c for c in required if c not in rows[0] or rows[0][c] in (None, "")]
    if missing:
        raise InputError(f"{path}:2: no {', '.join(repr(c) for c in missing)} (not this dialect's stats file)")
    return rows[0]


@dataclass(frozen=True)
class Stats:
    """A run's stats in the benchmark's field names (None when the solver does not report one)."""
    status: str
    cost: Optional[int]
    runtime_s: float
    hl_expanded: Optional[int] = None
    hl_generated: Optional[int] = None
    ll_expanded: Optional[int] = None
    lower_bound: Optional[float] = None
    root_cost: Optional[int] = None


def _cbsh2rtc_args(map_path, scen_path, k, seconds, out_csv, out_paths) -> list[str]:
    return ["-m", str(map_path), "-a", str(scen_path), "-k", str(k), "-t", f"{seconds:g}", "-o", str(out_csv),
            "--outputPaths", str(out_paths)]


_CBSH2RTC_STATUS = {-1: "timeout", -2: "no_solution", -3: "node_limit"}


def _cbsh2rtc_stats(path: Path) -> Stats:
    row = _one_row(path, ["runtime", "#high-level expanded", "solution cost"])
    num = {c: _number(path, 2, c, row[c]) for c in ("runtime", "#high-level expanded", "#high-level generated",
                                                    "#low-level expanded", "solution cost", "min f value",
                                                    "root g value") if row.get(c) not in (None, "")}
    cost = int(num["solution cost"])
    if cost < 0 and cost not in _CBSH2RTC_STATUS:
        raise InputError(f"{path}:2: 'solution cost' is {cost}, not a cost or one of {sorted(_CBSH2RTC_STATUS)}")
    opt = lambda c: None if c not in num else int(num[c])  # noqa: E731
    return Stats("optimal" if cost >= 0 else _CBSH2RTC_STATUS[cost], cost if cost >= 0 else None, num["runtime"],
                 opt("#high-level expanded"), opt("#high-level generated"), opt("#low-level expanded"),
                 num.get("min f value"), opt("root g value"))


_AGENT_LINE = re.compile(r"Agent (\d+): ((?:\(\d+,\d+\)->)*)")
_ROW_COL = re.compile(r"\((\d+),(\d+)\)->")


def _cbsh2rtc_paths(path: Path, instance: mlcbs.Instance) -> list[list[tuple[int, int]]]:
    """`Agent i: (row,col)->...->` per agent, in order, as (x, y) = (col, row) paths."""
    paths = []
    for number, line in enumerate(read_text(path).splitlines(), start=1):
        m = _AGENT_LINE.fullmatch(line.rstrip())
        if m is None or int(m.group(1)) != len(paths):
            raise InputError(f"{path}:{number}: not a line `Agent {len(paths)}: (row,col)->(row,col)->...->` "
                             "of a CBSH2-RTC paths file")
        paths.append([(int(c), int(r)) for r, c in _ROW_COL.findall(m.group(2))])
    if not paths:
        raise InputError(f"{path}: no paths in it")
    return paths


def _mlcbs_args(map_path, scen_path, k, seconds, out_csv, out_paths) -> list[str]:
    return ["-m", str(map_path), "-a", str(scen_path), "-k", str(k), "-t", f"{seconds:g}", "-o", str(out_csv),
            "--outputPaths", str(out_paths), "--clock=cpu"]


def _mlcbs_stats(path: Path) -> Stats:
    row = _one_row(path, ["status", "runtime_s", "hl_expanded"])
    num = {c: _number(path, 2, c, row[c]) for c in ("cost", "runtime_s", "hl_expanded", "hl_generated",
                                                    "ll_expanded", "lower_bound", "root_cost")
           if row.get(c) not in (None, "")}
    opt = lambda c: None if c not in num else int(num[c])  # noqa: E731
    return Stats(row["status"], opt("cost") if row["status"] == "optimal" else None, num["runtime_s"],
                 opt("hl_expanded"), opt("hl_generated"), opt("ll_expanded"), num.get("lower_bound"),
                 opt("root_cost"))


def _mlcbs_paths(path: Path, instance: mlcbs.Instance) -> list[list[tuple[int, int]]]:
    from mlcbs.show import read_paths
    return read_paths(path, instance.grid)


@dataclass(frozen=True)
class Dialect:
    """How an executable is called (args: map, scen, k, seconds, stats CSV, paths file) and how its stats and paths
    read; `clock`: what its limit and runtime count (both dialects: CPU seconds)."""
    name: str
    args: Callable[..., list[str]]
    stats: Callable[[Path], Stats]
    paths: Callable[[Path, mlcbs.Instance], list]
    clock: str = "cpu"


CBSH2RTC = Dialect("cbsh2rtc", _cbsh2rtc_args, _cbsh2rtc_stats, _cbsh2rtc_paths)
MLCBS = Dialect("mlcbs", _mlcbs_args, _mlcbs_stats, _mlcbs_paths)


def _resolve(exe: str, name: str) -> str:
    """The executable's absolute path; an InputError naming it when it is missing or cannot be run."""
    found = shutil.which(exe) if os.sep not in exe else exe
    if found is None or not os.path.exists(found):
        raise InputError(f"{exe}: no such file (the executable of external solver {name})")
    if not os.path.isfile(found):
        raise InputError(f"{found}: not a regular file (the executable of external solver {name})")
    if not os.access(found, os.X_OK):
        raise InputError(f"{found}: not executable (the executable of external solver {name}; chmod +x?)")
    return os.path.abspath(found)


@dataclass(frozen=True)
class Solver:
    """An external solver: its name in the results (`solver` column), its executable and the flags after the
    dialect's arguments."""
    name: str
    exe: str
    flags: tuple[str, ...] = ()
    dialect: Dialect = field(default=CBSH2RTC, compare=False)

    def __post_init__(self):
        if not NAME.fullmatch(self.name):
            raise InputError(f"external solver name {self.name!r}: letters, digits and _ . + - only")
        if self.name in _mlcbs_registry():
            raise InputError(f"external solver name {self.name!r} is an mlcbs configuration's; choose another")
        object.__setattr__(self, "exe", _resolve(self.exe, self.name))
        object.__setattr__(self, "flags", tuple(self.flags))

    @classmethod
    def parse(cls, spec: str, dialect: Dialect = CBSH2RTC) -> "Solver":
        """`NAME=PATH[:FLAGS]`, FLAGS one shell-quoted string; without FLAGS a PRESETS name takes the reference's."""
        name, eq, rest = spec.partition("=")
        if not eq or not name or not rest:
            raise InputError(f"--external {spec!r}: not NAME=PATH[:FLAGS]")
        exe, colon, flags = rest.partition(":")
        try:
            words = shlex.split(flags)
        except ValueError as e:
            raise InputError(f"--external {spec!r}: its flags cannot be split ({e})") from None
        if not colon and dialect is CBSH2RTC:
            words = PRESETS.get(name, [])
        return cls(name, exe, tuple(words), dialect)

    def identity(self) -> str:
        """What a results row records of the run's executable and flags (the `version` column): a hash of the
        executable's bytes, the dialect and the flags, so that a rerun under the same name with another build or other
        flags is refused instead of mixed in."""
        digest = hashlib.sha256(Path(self.exe).read_bytes())
        digest.update("\0".join([self.dialect.name, *self.flags]).encode())
        return f"ext-{digest.hexdigest()[:16]}"

    def command(self, map_path, scen_path, k, seconds, out_csv, out_paths) -> list[str]:
        return [self.exe, *self.dialect.args(map_path, scen_path, k, seconds, out_csv, out_paths), *self.flags]

    def check(self, maps: Path, core: Optional[int] = None) -> None:
        """A one-agent probe run: it must give a validated optimal solution, or an InputError says what it gave."""
        map_name, scen_name, k = PROBE
        outcome = run(self, maps / map_name, maps / scen_name, k, 10.0, core=core, keep_on_error=True)
        if outcome.status != "optimal":
            raise InputError(f"{self.exe}: external solver {self.name} gave status {outcome.status} on the probe "
                             f"{map_name} k={k} ({outcome.problem}); command: {shlex.join(outcome.command)}")


def _mlcbs_registry() -> set:
    from mlcbs import configs
    return set(configs.REGISTRY)


@dataclass
class Outcome:
    """One run's result: the dialect's stats (checked), what the process cost (from its rusage), and why a run is
    not `optimal` (problem)."""
    status: str
    cost: Optional[int] = None
    runtime_s: Optional[float] = None
    hl_expanded: Optional[int] = None
    hl_generated: Optional[int] = None
    ll_expanded: Optional[int] = None
    lower_bound: Optional[float] = None
    root_cost: Optional[int] = None
    peak_rss_mb: Optional[float] = None
    cpu_s: Optional[float] = None
    exit_code: Optional[int] = None
    problem: str = ""
    command: list = field(default_factory=list)

    def fields(self) -> dict:
        """The benchmark row's fields (empty for what is unknown)."""
        names = ["status", "cost", "lower_bound", "root_cost", "hl_expanded", "hl_generated", "ll_expanded",
                 "runtime_s", "peak_rss_mb"]
        return {n: "" if getattr(self, n) is None else getattr(self, n) for n in names}


# One external run at a time, whatever the benchmark's workers: the reference's runs were one at a time on one core.
_ONE_AT_A_TIME = threading.Lock()


def _tool(name: str) -> str:
    found = shutil.which(name)
    if found is None:
        raise InputError(f"{name}: not on PATH (util-linux; needed to pin external runs and cap their memory)")
    return found


@functools.lru_cache(maxsize=1)
def _gnu_time() -> Optional[str]:
    """GNU time, if installed: it forks the solver from a small process, so that the solver's peak RSS is its own
    (a process forked from this one starts with this one's resident pages in its rusage's maxrss)."""
    found = shutil.which("time")
    if found is None:
        return None
    try:
        out = subprocess.run([found, "--version"], capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.SubprocessError):
        return None
    return found if "GNU" in out.stdout + out.stderr else None


def _gnu_time_report(path: Path) -> tuple[Optional[float], Optional[int]]:
    """The peak RSS in MB and the signal that ended the command, from GNU time's -o file (`%M`)."""
    try:
        lines = path.read_text().split("\n")
    except OSError:
        return None, None
    lines = [x.strip() for x in lines if x.strip()]
    sig = next((int(x.rsplit(" ", 1)[1]) for x in lines if x.startswith("Command terminated by signal ")), None)
    peak = float(lines[-1]) / 1024 if lines and lines[-1].isdigit() else None
    return peak, sig


def _execute(cmd: list[str], cwd: Path, core: Optional[int], memory_mb: float, kill_after: float):
    """Runs cmd (stdin closed, stdout/stderr to files in cwd) pinned to `core`, its address space capped at
    memory_mb; SIGKILL to its process group after kill_after wall seconds. Returns (exit code, killed, CPU seconds,
    peak RSS MB or None)."""
    prefix = []
    if memory_mb:
        prefix += [_tool("prlimit"), f"--as={int(memory_mb * 2 ** 20)}"]
    if core is not None:
        prefix += [_tool("taskset"), "-c", str(core)]
    timer_tool = _gnu_time()
    if timer_tool is not None:
        prefix += [timer_tool, "-f", "%M", "-o", str(cwd / "rusage.txt")]
    with open(cwd / "stdout.txt", "wb") as out, open(cwd / "stderr.txt", "wb") as err:
        proc = subprocess.Popen(prefix + cmd, cwd=cwd, stdin=subprocess.DEVNULL, stdout=out, stderr=err,
                                start_new_session=True)
    killed = threading.Event()

    def kill():
        killed.set()
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass

    timer = threading.Timer(kill_after, kill)
    timer.start()
    try:
        _, status, usage = os.wait4(proc.pid, 0)
    finally:
        timer.cancel()
    proc.returncode = code = os.waitstatus_to_exitcode(status)  # reaped here: Popen must not wait for it again
    peak = None
    if timer_tool is not None:
        peak, sig = _gnu_time_report(cwd / "rusage.txt")
        code = -sig if sig is not None else code
    return code, killed.is_set(), usage.ru_utime + usage.ru_stime, peak


def _tail(path: Path, n: int = 300) -> str:
    """The end of a file of the run's output, on one line."""
    try:
        return " ".join(path.read_text(errors="replace").split())[-n:]
    except OSError:
        return ""


def run(solver: Solver, map_path, scen_path, k: int, time_limit: float, core: Optional[int] = None,
        memory_mb: float = 4096, kill_after: Optional[float] = None, keep_on_error: bool = False) -> Outcome:
    """Solves the first k agents of scen_path on map_path with the external solver, one run at a time, pinned to
    `core` (None: not pinned), its memory capped; the solution is checked by mlcbs.validate. An output the dialect
    cannot parse is an InputError naming the file (the run's folder is kept then, or always with keep_on_error
    when the run fails)."""
    kill_after = KILL_FACTOR * time_limit + KILL_SLACK if kill_after is None else kill_after
    instance = mlcbs.Instance.load(map_path, scen_path, k)
    tmp = Path(tempfile.mkdtemp(prefix=f"mlcbs-{solver.name}-"))
    keep = False
    try:
        out_csv, out_paths = tmp / "stats.csv", tmp / "paths.txt"
        cmd = solver.command(Path(map_path).resolve(), Path(scen_path).resolve(), k, time_limit, out_csv, out_paths)
        with _ONE_AT_A_TIME:
            code, killed, cpu_s, peak = _execute(cmd, tmp, core, memory_mb, kill_after)
        outcome = Outcome("crashed", peak_rss_mb=peak, cpu_s=cpu_s, exit_code=code, command=cmd)
        if killed:  # a timeout at the limit, as the reference's killed runs (its own clock is lost with it)
            outcome.status, outcome.runtime_s = "timeout", time_limit
            outcome.problem = f"killed after {kill_after:g} s of wall clock"
        elif code != 0 or not out_csv.exists():
            said = _tail(tmp / "stderr.txt") or _tail(tmp / "stdout.txt")
            outcome.problem = (f"exited {code}" if code >= 0 else f"killed by signal {-code}") + \
                              ("" if out_csv.exists() else ", no stats file") + (f": {said}" if said else "")
        else:
            try:
                stats = solver.dialect.stats(out_csv)
            except InputError as e:
                keep = True
                raise InputError(f"{e} (from {solver.exe})") from None
            outcome.status, outcome.cost, outcome.runtime_s = stats.status, stats.cost, stats.runtime_s
            outcome.hl_expanded, outcome.hl_generated, outcome.ll_expanded = (stats.hl_expanded, stats.hl_generated,
                                                                              stats.ll_expanded)
            outcome.lower_bound, outcome.root_cost = stats.lower_bound, stats.root_cost
            if stats.status == "optimal":
                _validate(solver, instance, out_paths, outcome)
        keep = keep or (keep_on_error and outcome.status != "optimal")
        if keep:
            outcome.problem += f" (files kept in {tmp})"
        return outcome
    except InputError:
        keep = True
        raise
    finally:
        if not keep:
            shutil.rmtree(tmp, ignore_errors=True)


def _validate(solver: Solver, instance: mlcbs.Instance, out_paths: Path, outcome: Outcome) -> None:
    """A claimed solution is `optimal` only if the validator accepts its paths at the reported cost."""
    if not out_paths.exists():
        outcome.status, outcome.problem = "invalid", "solved, but no paths file to check"
        return
    try:
        paths = solver.dialect.paths(out_paths, instance)
    except InputError as e:
        raise InputError(f"{e} (from {solver.exe})") from None
    try:
        validated = mlcbs.validate(instance, paths)
    except ValueError as e:
        outcome.status, outcome.problem = "invalid", str(e)
        return
    if validated != outcome.cost:
        outcome.status = "invalid"
        outcome.problem = f"reported cost {outcome.cost}, its paths' sum of costs is {validated}"

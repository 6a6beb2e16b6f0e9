"""The frontier suite of issue 9, where symmetry reasoning decides, run with the executable, one command:

    python -m benchmarks.frontier [--csv results/frontier/runs.csv] [--time-limit 30] [--clock cpu] [--workers 1]
        [--configs CBSH2-WDG CBSH2-WDG+T+C+R CBSH2-WDG+T+C CBSH2-WDG+T+C+R+ML CBSH2-WDG+T+C+R+ML+o0cardinals]
        [--maps-only MAP ...] [--exe mlcbs]
        [--model NAME] [--scenarios N ...]
        [--external NAME=PATH[:FLAGS] ...] [--pin CORE]

random-32-32-20 k = 45, 50, 55; room-32-32-4 k = 30, 35; maze-128-128-2 k = 20, 30; warehouse-10-20-10-2-1 k = 60,
80; scenarios 1-5 (45 instances); 30 s on the CPU clock. Configurations are names of mlcbs.configs.REGISTRY; the
learned one takes a shipped model trained on a map outside the suite (ML_MODEL, or --model); --scenarios other than
1-5 (the reference's) validate that choice away from the suite, without reference. Every configuration runs in the
same command, instance by instance in the order given, so that a partial run has every configuration of the
instances it reached and the machine's speed cancels in the ratios. Each run is a process of the executable of its
own (its memory capped by --memory-limit), its stats row appended to the CSV as it finishes with the clock and the
limit; a rerun skips the runs already there, and a CSV written with another clock or limit is refused. After the
suite, CBSH2-WDG reruns the reference's suite p1 instances that CBSH2-RTC-wdg solved (the machine-speed check: it has no
CBSH2-RTC-wdg frontier rows). The report (frontier_report) is printed and written to `<csv stem>_table.txt`.

--external NAME=PATH[:FLAGS] (repeatable) runs an external solver's executable (CBSH2-RTC's command line, see
benchmarks/external.py) on the same instances, after mlcbs's configurations of each instance, one run at a time pinned
to one core (--pin), its solution checked by mlcbs's validator. A name of the reference (CBSH2-RTC-wdg,
CBSH2-RTC-full, CBSH2-RTC-CHBP) without FLAGS takes the reference's flags. Its rows go to the same CSV (solver = NAME),
keyed and resumed as mlcbs's; the report then compares the measured rows instead of the reference's figures.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from mlcbs import configs
from mlcbs.errors import InputError, reports_input_errors
from mlcbs.experiments.report import plot_success_vs_k
from mlcbs.files import append_row, read_rows
from mlcbs.runs import InstanceSpec, Job
from benchmarks import external, frontier_report
from mlcbs.experiments.suites import FRONTIER, SUITES, Suite

SCENARIOS = FRONTIER.scenarios  # the reference measured these
# In priority order: the baseline rerun first, then the default (reasoning and the cluster heuristic), reasoning
# alone, then the learned selector.
DEFAULT_CONFIGS = ["CBSH2-WDG", "CBSH2-WDG+T+C+R+CH", "CBSH2-WDG+T+C+R", "CBSH2-WDG+T+C", "CBSH2-WDG+T+C+R+ML",
                   "CBSH2-WDG+T+C+R+ML+o0cardinals"]
# The learned configuration's model on every map: trained with target, corridor and rectangle reasoning on (schema 2)
# on a map outside the suite (31x79-w5, the paper's warehouse). Chosen by validation on scenarios 6-10 of the suite's
# (map, k) (results/frontier/validation/): it solved 37 of 45, random-20-20-25-v1-ml-s-tcr 36 (the O0 order 38).
# Before it, one v1 model per map, trained without reasoning (results/frontier-superseded/, removed; in git history up to e096337).
ML_MODEL = "31x79-w5-ml-s-tcr"
# Written beside the executable's stats columns: what the row was measured with.
SETTINGS = ["clock", "time_limit"]
REFERENCE = Path(__file__).resolve().parents[1] / ".." / "shared" / "reference" / "cbsh2rtc.csv"


def job(config: str, maps: Path, map_name: str, k: int, scen: int, model: str | None = None) -> Job:
    """A run of configuration `config` (configs.REGISTRY) on scenario `scen` of a suite map; `model`: the learned
    configurations' model (default ML_MODEL)."""
    model = (model or ML_MODEL) if configs.needs_model(config) else None
    return Job(str(maps / f"{map_name}.map"), str(maps / f"{map_name}-random-{scen}.scen"), k,
               configs.solver_name(config, model), configs.REGISTRY[config], model)


@dataclass(frozen=True)
class ExternalJob(InstanceSpec):
    """A run of an external solver (benchmarks.external) on an instance; `config` is its name, as a Job's."""
    solver: external.Solver

    @property
    def config(self) -> str:
        return self.solver.name


def key_of(job: Job | ExternalJob) -> tuple:
    """What the results file identifies a run by."""
    return Path(job.map_path).name, job.scen_name(), job.k, job.config


def runs(maps: Path, config_names: list[str], maps_only: list[str] | None = None, scenarios=SCENARIOS,
         model: str | None = None, externals: list[external.Solver] = (), suite: Suite = FRONTIER
         ) -> list[Job | ExternalJob]:
    """Instance by instance: mlcbs's configurations, then the external solvers."""
    out = []
    for map_name, ks in suite.maps:
        if maps_only and map_name not in maps_only:
            continue
        for k in ks:
            for scen in scenarios:
                out += [job(c, maps, map_name, k, scen, model) for c in config_names]
                out += [ExternalJob(str(maps / f"{map_name}.map"), str(maps / f"{map_name}-random-{scen}.scen"), k, s)
                        for s in externals]
    return out


def speed_runs(maps: Path, reference: Path) -> list[Job]:
    """CBSH2-WDG on the reference's p1 instances CBSH2-RTC-wdg solved (it has no frontier rows): the machine-speed
    check, criterion (c) of the report."""
    instances = frontier_report.speed_instances(frontier_report.load_reference(reference))
    return [job(frontier_report.BASELINE, maps, m, int(k), int(s)) for m, k, s in instances.itertuples(index=False)]


def check_settings(csv: Path, clock: str, time_limit: float, externals: list[external.Solver] = ()) -> set:
    """The keys of the runs already in `csv`; refuses a file measured with another clock or limit, or an external
    solver's rows measured under its name with another executable or flags (their `version` column)."""
    if not csv.exists() or csv.stat().st_size == 0:
        return set()
    done = set()
    identities = {s.name: s.identity() for s in externals}
    for i, row in enumerate(read_rows(csv), start=2):
        if any(c not in row for c in SETTINGS):
            raise InputError(f"{csv}: not a frontier results file (no {' / '.join(SETTINGS)} columns); use a new --csv")
        if row["clock"] != clock or float(row["time_limit"]) != time_limit:
            raise InputError(f"{csv}, line {i}: measured with clock={row['clock']} time_limit={row['time_limit']}, "
                             f"not clock={clock} time_limit={time_limit:g}; use another --csv")
        if row["solver"] in identities and row.get("version") != identities[row["solver"]]:
            raise InputError(f"{csv}, line {i}: {row['solver']} was measured with another executable or flags "
                             f"(version {row.get('version')}, now {identities[row['solver']]}); use another name "
                             "or --csv")
        done.add((Path(row["map"]).name, Path(row["scen"]).name, int(row["k"]), row["solver"]))
    return done


def stats_columns(exe: str, maps: Path) -> list[str]:
    """The executable's stats columns, from a one-agent solve (a crashed run's row gets them empty)."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "probe.csv"
        subprocess.run([exe, "-m", str(maps / "empty-16-16.map"), "-a", str(maps / "empty-16-16-random-1.scen"),
                        "-k", "1", "-o", str(out)], check=True, capture_output=True)
        return next(iter(read_rows(out))).keys()


def run_one(exe: str, run: Job, limit: float, clock: str, memory_mb: float, columns) -> dict:
    """Solves one run in a process of its own; a run the executable could not finish (killed, out of memory) is a
    row with status `crashed`, so that it counts as unsolved and the benchmark goes on."""
    measured = Job(run.map_path, run.scen_path, run.k, run.config,
                   {**run.options, "time_limit": limit, "clock": clock, "memory_limit_mb": memory_mb}, run.model)
    with tempfile.TemporaryDirectory() as tmp:
        stats = Path(tmp) / "row.csv"
        cmd = [exe, *measured.executable_args(), "-o", str(stats)]
        out = subprocess.run(cmd, capture_output=True, text=True)
        if out.returncode == 2:  # bad input: the suite itself is wrong, stop
            raise InputError(f"{' '.join(cmd)}: {out.stderr.strip()}")
        rows = list(read_rows(stats)) if stats.exists() else []
    if out.returncode == 0 and len(rows) == 1:
        row = rows[0]
        if row["solver"] != run.config:  # the registry's name must be the engine's (tests/test_configs.py)
            raise InputError(f"{' '.join(cmd)}: the executable names the solver {row['solver']}, not {run.config}")
    else:
        print(f"warning: {' '.join(cmd)} exited {out.returncode}: {out.stderr.strip()[-300:]}", file=sys.stderr)
        row = {**{c: "" for c in columns}, "solver": run.config, "status": "crashed"}
    row.update(map=Path(run.map_path).name, scen=run.scen_name(), k=run.k, clock=clock, time_limit=f"{limit:g}")
    return row


def run_external(run: ExternalJob, limit: float, clock: str, memory_mb: float, columns, core: int | None) -> dict:
    """An external solver's run as a row of the same columns as mlcbs's: the fields it reports (external.Outcome),
    the others empty, `version` its executable's and flags' identity."""
    outcome = external.run(run.solver, run.map_path, run.scen_path, run.k, limit, core=core, memory_mb=memory_mb)
    if outcome.status not in ("optimal", "timeout"):
        print(f"warning: {run.config} on {run.scen_name()} k={run.k}: {outcome.status}: {outcome.problem}",
              file=sys.stderr)
    row = {**{c: "" for c in columns}, **outcome.fields(), "solver": run.config, "version": run.solver.identity()}
    row.update(map=Path(run.map_path).name, scen=run.scen_name(), k=run.k, clock=clock, time_limit=f"{limit:g}")
    return row


def plot_success(csv: Path, suite: Suite, path: Path) -> None:
    """Success rate against k, a panel per map of the suite and a line per solver (mlcbs's configurations and the
    external ones): the CBSH2-RTC paper's figure, PNG at `path` and PDF beside it."""
    rows = pd.read_csv(csv)
    stems = rows["map"].map(lambda m: Path(m).stem)
    inside = [(stem, int(k)) in {(m, k) for m, ks in suite.maps for k in ks} for stem, k in zip(stems, rows["k"])]
    df = rows.assign(family=stems, label=rows["solver"], solved=rows["status"] == "optimal")[inside]
    if len(df):
        plot_success_vs_k(df, frontier_report.BASELINE, path)


def default_core() -> int:
    """The core external runs are pinned to: the first this process may use (run the command under taskset to
    choose)."""
    return min(os.sched_getaffinity(0))


@reports_input_errors
def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--maps", type=Path, default=Path("maps/movingai"))
    p.add_argument("--csv", type=Path, default=Path("results/frontier/runs.csv"))
    p.add_argument("--suite", choices=list(SUITES), default=FRONTIER.name,
                   help="frontier (default; beside the reference's figures) or movingai (the 33 MovingAI maps)")
    p.add_argument("--time-limit", type=float, help="seconds per run (default: the suite's, 30 or 60)")
    p.add_argument("--clock", choices=["cpu", "wall"], default="cpu")
    p.add_argument("--workers", type=int, default=1)
    p.add_argument("--configs", nargs="+", default=DEFAULT_CONFIGS, choices=list(configs.REGISTRY), metavar="NAME",
                   help=f"names of mlcbs.configs.REGISTRY, in priority order (default: {' '.join(DEFAULT_CONFIGS)})")
    p.add_argument("--maps-only", nargs="+", metavar="MAP", help="only these maps of the suite")
    p.add_argument("--scenarios", nargs="+", type=int, metavar="N",
                   help="scenario numbers (default 1-5, the reference's; others, e.g. 6-10, validate a model choice "
                        "away from the suite: the report then compares no reference)")
    p.add_argument("--model", metavar="NAME",
                   help=f"the learned configurations' shipped model on every map (default {ML_MODEL})")
    p.add_argument("--memory-limit", type=float, default=4096, help="MB per run (the executable's --memoryLimit)")
    p.add_argument("--exe", default=shutil.which("mlcbs"), help="the executable (default: mlcbs on PATH)")
    p.add_argument("--reference", type=Path, default=REFERENCE)
    p.add_argument("--no-speed-check", action="store_true",
                   help="do not rerun CBSH2-WDG on the reference's p1 instances (the machine-speed check)")
    p.add_argument("--report-only", action="store_true", help="print and write the report of the CSV, run nothing")
    p.add_argument("--external", action="append", default=[], metavar="NAME=PATH[:FLAGS]",
                   help="an external solver's executable in CBSH2-RTC's command line, run on the same instances "
                        "(repeatable); FLAGS one quoted string, default for a reference name "
                        f"({', '.join(external.PRESETS)}) the reference's flags")
    p.add_argument("--pin", type=int, metavar="CORE",
                   help="the core external runs are pinned to (default: the first this process may use)")
    a = p.parse_args(argv)
    suite = SUITES[a.suite]
    a.time_limit = suite.time_limit if a.time_limit is None else a.time_limit
    a.scenarios = list(suite.scenarios) if a.scenarios is None else a.scenarios
    unknown = sorted(set(a.maps_only or []) - {m for m, _ in suite.maps})
    if unknown:
        p.error(f"--maps-only: not maps of the {suite.name} suite: {', '.join(unknown)}")
    externals = [] if a.report_only else [external.Solver.parse(spec) for spec in a.external]
    if len({s.name for s in externals}) < len(externals):
        raise InputError(f"--external: a name given twice ({', '.join(s.name for s in externals)})")
    if externals and a.clock != external.CBSH2RTC.clock:
        raise InputError(f"--external: CBSH2-RTC's limit and runtime count CPU seconds (clock()); use --clock "
                         f"{external.CBSH2RTC.clock}, not {a.clock}")
    core = default_core() if a.pin is None else a.pin
    if externals and core not in os.sched_getaffinity(0):
        raise InputError(f"--pin {core}: not a core this process may use ({sorted(os.sched_getaffinity(0))})")
    done = check_settings(a.csv, a.clock, a.time_limit, externals)
    # The reference measured scenarios 1-5 only.
    compared = suite.name == FRONTIER.name and a.reference.exists() and set(a.scenarios) <= set(SCENARIOS)
    if not a.report_only:
        if a.exe is None:
            p.error("the mlcbs executable is not on PATH (pip install .); or give --exe")
        for s in externals:
            s.check(a.maps, core)  # a one-agent probe: the executable runs, speaks the dialect and is right
        planned = runs(a.maps, a.configs, a.maps_only, a.scenarios, a.model, externals, suite)
        if frontier_report.BASELINE in a.configs and compared and not a.no_speed_check:
            planned += speed_runs(a.maps, a.reference)  # after the suite: it is short, and only a check
        todo = [r for r in planned if key_of(r) not in done]
        print(f"{len(todo)} runs to do ({len(done)} in {a.csv}), {a.time_limit:g} s ({a.clock} clock) each, "
              f"{a.workers} at a time" + (f", external ones one at a time on core {core}" if externals else ""),
              flush=True)
        columns = stats_columns(a.exe, a.maps)

        def submit(r):
            if isinstance(r, ExternalJob):
                return pool.submit(run_external, r, a.time_limit, a.clock, a.memory_limit, columns, core)
            return pool.submit(run_one, a.exe, r, a.time_limit, a.clock, a.memory_limit, columns)

        with ThreadPoolExecutor(max_workers=max(1, a.workers)) as pool:
            futures = {submit(r): r for r in todo}
            try:
                for f in as_completed(futures):
                    row, r = f.result(), futures[f]
                    append_row(a.csv, row)
                    print(f"{Path(r.map_path).stem} k={r.k} {r.scen_name()} {r.config}: {row['status']} "
                          f"{row['runtime_s'] or '-'} s", flush=True)
            except BaseException:
                for pending in futures:  # a bad run stops the suite now, not after every queued run
                    pending.cancel()
                raise
    text = frontier_report.report_file(a.csv, a.configs, a.reference if compared else None, suite.name)
    print()
    print(text)
    table = a.csv.with_name(f"{a.csv.stem}_table.txt")
    table.write_text(text + "\n", encoding="utf-8")
    written = [table]
    if any(len(ks) > 1 for _, ks in suite.maps):
        written.append(a.csv.with_name(f"{a.csv.stem}_success_vs_k.png"))
        plot_success(a.csv, suite, written[-1])
    print(f"\n(written to {', '.join(map(str, written))})")
    return 0


if __name__ == "__main__":
    sys.exit(main())

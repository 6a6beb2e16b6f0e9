"""CBS, ICBS, CBSH-CG, CBSH-DG and CBSH2-WDG on the CBSH2 issue's suite, 60 s limit, one command:

    python -m benchmarks.cbsh2_suite [--csv results/cbsh2-suite/runs.csv] [--workers 2] [--time-limit 60]
                                           [--configs NAME ...] [--clock wall|cpu]

--configs also takes the reasoning configurations (CBSH2-WDG+T+C+R, ...; mlcbs.configs.REASONING), for the
symmetry-reasoning issue's check on this suite: the same optimal costs and more solved. --clock cpu counts the
limit in CPU seconds of the solving process (the figures do not depend on the machine's load); the clock is part
of each run's key; a CSV holds runs of one clock (another is refused, naming the file).

Rows are appended to the CSV as runs finish; run the same command again to resume. Prints one table per
(map, k): solved, median/mean runtime and CT nodes expanded on the instances solved by all configurations,
then the ratio of ICBS's to CBSH2-WDG's CT nodes on the instances both solve.

The frontier suite of the symmetry-reasoning issue is benchmarks.frontier.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import pandas as pd

from mlcbs.configs import CONFIGS, REASONING
from mlcbs.errors import reports_input_errors
from mlcbs.files import InputError
from mlcbs.experiments.report import commonly_solved_table, cost_disagreements, node_ratio
from mlcbs.runs import Job, default_workers, run_with_progress



# (map, scenarios, agent counts)
SUITE = [
    ("random-32-32-20", range(1, 26), [20, 30, 40]),
    ("room-32-32-4", range(1, 26), [20, 25, 30]),
    ("maze-128-128-2", range(1, 11), [10, 20]),
    ("warehouse-10-20-10-2-1", range(1, 11), [30, 50]),
]


SUITE_CONFIGS = {**CONFIGS, **REASONING}


def jobs(maps: Path, time_limit: float, configs: list[str], maps_only: list[str] | None = None,
         clock: str = "wall") -> list[Job]:
    # Instance by instance, every configuration of an instance in turn, CBSH2-WDG first, so that an interrupted run
    # compares them all on the instances it reached.
    priority = ["CBSH2-WDG", *REASONING, "ICBS", "CBSH-DG", "CBSH-CG", "CBS"]
    instances = [(map_name, k, i) for map_name, scens, ks in SUITE for k in ks for i in scens
                 if not maps_only or map_name in maps_only]
    return [Job(str(maps / f"{map_name}.map"), str(maps / f"{map_name}-random-{i}.scen"), k, c,
                {**SUITE_CONFIGS[c], "time_limit": time_limit, "clock": clock})
            for map_name, k, i in instances for c in sorted(configs, key=priority.index)]


def check_one_clock(csv_path: Path, clock: str) -> None:
    """Refuses to add runs on `clock` to a CSV of runs on the other (their tables would mix the two)."""
    if not csv_path.is_file():
        return
    df = pd.read_csv(csv_path, usecols=lambda c: c == "job")
    if "job" not in df:
        return  # written before the job keys: the runner refuses to append to it
    clocks = {json.loads(j).get("options", {}).get("clock", "wall") for j in df["job"].dropna()}
    if clocks - {clock}:
        raise InputError(f"{csv_path}: its runs are on the {', '.join(sorted(clocks))} clock, not {clock}; "
                         "give another --csv")


@reports_input_errors
def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--maps", type=Path, default=Path("maps/movingai"))
    p.add_argument("--csv", type=Path, default=Path("results/cbsh2-suite/runs.csv"))
    p.add_argument("--time-limit", type=float, default=60.0)
    p.add_argument("--workers", type=int, default=default_workers())
    p.add_argument("--configs", nargs="+", choices=list(SUITE_CONFIGS), default=list(CONFIGS))
    p.add_argument("--clock", choices=["wall", "cpu"], default="wall", help="what the limit counts (default wall)")
    p.add_argument("--maps-only", nargs="+", metavar="MAP", help="only these maps of the suite")
    p.add_argument("--report-only", action="store_true", help="print and write the report of the CSV, run nothing")
    a = p.parse_args(argv)
    check_one_clock(a.csv, a.clock)
    if not a.report_only:
        run_with_progress(jobs(a.maps, a.time_limit, a.configs, a.maps_only, a.clock), a.csv, a.workers)
    text = report(pd.read_csv(a.csv), a.csv, a.time_limit, a.clock, a.configs)
    print(text)
    table = a.csv.with_name(f"{a.csv.stem}_table.txt")
    table.write_text(text + "\n", encoding="utf-8")
    print(f"\n(written to {table})")
    return 0


def report(df: pd.DataFrame, csv_path: Path, time_limit: float, clock: str, configs: list[str]) -> str:
    """Per (map, k) the solved counts and the times and nodes on the instances every configuration solves."""
    lines = [f"results: {csv_path} ({time_limit:g} s limit on the {clock} clock; times and nodes on instances solved "
             "by all)", str(commonly_solved_table(df, configs))]
    if {"ICBS", "CBSH2-WDG"} <= set(configs):
        ratio, n = node_ratio(df, "ICBS", "CBSH2-WDG")
        lines.append(f"\nCT nodes expanded, ICBS / CBSH2-WDG, over the {n} instances both solve: {ratio:.1f}x")
    disagree = cost_disagreements(df)
    lines.append(f"instances where solved costs disagree between configurations: {len(disagree)}")
    if len(disagree):
        lines.append(disagree.to_string())
    return "\n".join(lines)


if __name__ == "__main__":
    sys.exit(main())

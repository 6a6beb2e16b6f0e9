"""CBSH2-WDG following the conflict-selection oracles O0, O1, O2 (and O1 with O2 tie-breaking), as in
Table 1 of the paper: the 20x20 random maps with k = 18 (50 instances: random-20-20-25-v1..v5, tests 1-10)
and lak503d (50 instances) with the protocol's game k (mlcbs.protocol: 55, scaled from the paper's 100, where
no solver gets through in 60 s here; the first k agents of each 100-agent scenario), in one command:

    python -m benchmarks.oracles [--sets random lak503d] [--time-limit 60] [--workers 2]
                                       [--csv results/oracles/benchmark.csv]

The paper allows 20 min (random) and 1 h (lak503d); the default here is 60 s, so lak503d's O1 column is
short of the paper's. Rows are appended as runs finish; run again to resume. Prints, per set, the solved
counts and, on the instances solved by all oracles, the mean CT nodes expanded, runtime, oracle time and
search time (runtime minus oracle time).
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

import pandas as pd

from mlcbs import protocol
from mlcbs.experiments.report import cost_disagreements
from mlcbs.runs import Job, default_workers, run_with_progress

SELECTORS = ["o0", "o1", "o2", "o1o2"]
# set name -> (k, [(map file, scenario file)])
SETS = {
    "random": (protocol.get("random").k, [(f"random-20-20-25-v{v}.map", f"random-20-20-25-v{v}-test{i}.scen")
                    for v in range(1, 6) for i in range(1, 11)]),
    "lak503d": (protocol.get("game").k, [("lak503d.map", f"lak503d-100agents-{i}.scen") for i in range(50)]),
}


def config_name(selector: str) -> str:
    return "CBSH2-WDG" if selector == "o0" else f"CBSH2-WDG+{selector}"


def jobs(maps: Path, sets: list[str], time_limit: float) -> list[Job]:
    out = []
    for s in sets:
        k, instances = SETS[s]
        for selector in SELECTORS:
            for map_file, scen_file in instances:
                out.append(Job(str(maps / map_file), str(maps / scen_file), k, config_name(selector),
                               {"selector": selector, "time_limit": time_limit}))
    return out


def oracle_table(df: pd.DataFrame, configs: list[str]) -> str:
    """Per map family (maps that differ only in a -vN suffix) and k: the paper's Table 1 columns."""
    df = df[df["solver"].isin(configs)].copy()
    df["family"] = df["map"].map(lambda m: re.sub(r"-v\d+\.map$", "", m).removesuffix(".map"))
    df["instance"] = df["map"] + "/" + df["scen"]
    df["solved"] = df["status"] == "optimal"
    df["search_s"] = df["runtime_s"] - df["time_oracle_s"]
    lines = []
    for (family, k), group in df.groupby(["family", "k"], sort=True):
        solved = group.pivot_table(index="instance", columns="solver", values="solved", aggfunc="first")
        present = [c for c in configs if c in solved.columns]
        common = solved.index[solved[present].fillna(False).all(axis=1)]
        lines.append(f"\n{family}  k={k}  ({len(solved)} instances, {len(common)} solved by all)")
        lines.append(f"  {'solver':<16} {'solved':>7} {'CT_nodes':>9} {'runtime_s':>10} {'oracle_s':>9} {'search_s':>9}")
        for c in present:
            mine = group[group["solver"] == c]
            both = mine[mine["instance"].isin(common)]
            mean = lambda col, fmt: format(both[col].mean(), fmt) if len(both) else "-"
            lines.append(f"  {c:<16} {int(mine['solved'].sum()):>3}/{len(mine):<3} {mean('hl_expanded', '.0f'):>9} "
                         f"{mean('runtime_s', '.3f'):>10} {mean('time_oracle_s', '.3f'):>9} {mean('search_s', '.3f'):>9}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--maps", type=Path, default=Path("maps/paper"))
    p.add_argument("--sets", nargs="+", default=list(SETS), choices=list(SETS))
    p.add_argument("--csv", type=Path, default=Path("results/oracles/benchmark.csv"))
    p.add_argument("--time-limit", type=float, default=60.0)
    p.add_argument("--workers", type=int, default=default_workers())
    a = p.parse_args(argv)
    run_with_progress(jobs(a.maps, a.sets, a.time_limit), a.csv, a.workers)
    df = pd.read_csv(a.csv)
    print(f"\nresults: {a.csv} ({a.time_limit:g} s limit; means over the instances solved by all)")
    print(oracle_table(df, [config_name(s) for s in SELECTORS]))
    disagree = cost_disagreements(df)
    print(f"\ninstances where solved costs disagree between oracles: {len(disagree)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Plain CBS on random-32-32-20: scenarios 1-25, k = 5, 10, 15, 30 s limit (the foundation issue's benchmark).

    python -m mlcbs.benchmarks.plain_cbs [--maps maps/movingai] [--time-limit 30] [--csv out.csv]

Prints, per k: solved count, median and max runtime, median CT nodes expanded. Every solution is checked by
the independent validator. With --csv, one row per run (scen, k, status, cost, ...) is written as it finishes.
"""

from __future__ import annotations

import argparse
import csv
import statistics
import sys
from pathlib import Path

import mlcbs
from mlcbs.configs import CONFIGS


def run(maps: Path, map_name: str, scens: range, ks: list[int], time_limit: float, csv_path: Path | None):
    grid = mlcbs.Grid.load(str(maps / f"{map_name}.map"))
    writer, out = None, None
    if csv_path is not None:
        out = open(csv_path, "w", newline="")
        writer = csv.writer(out)
        writer.writerow(["map", "scen", "k", "status", "cost", "lower_bound", "hl_expanded", "runtime_s"])
    rows = []
    for k in ks:
        for i in scens:
            scen = maps / f"{map_name}-random-{i}.scen"
            inst = mlcbs.Instance.from_scen(grid, str(scen), k)
            res = mlcbs.solve(inst, time_limit=time_limit, **CONFIGS["CBS"])
            if res.solved and mlcbs.validate(inst, res.paths) != res.cost:
                raise AssertionError(f"{scen} k={k}: validated cost differs from the reported cost")
            row = (map_name, i, k, res.status, res.cost, res.lower_bound, res.stats["hl_expanded"], res.stats["runtime_s"])
            rows.append(row)
            if writer:
                writer.writerow(row)
                out.flush()
    if out:
        out.close()
    return rows


def summarize(rows, ks: list[int], time_limit: float) -> str:
    lines = [f"{'k':>4} {'solved':>8} {'median_s':>10} {'max_s':>10} {'median_expanded':>16}"]
    for k in ks:
        mine = [r for r in rows if r[2] == k]
        solved = [r for r in mine if r[3] == "optimal"]
        # runtime over all runs, unsolved counted at the limit
        times = [r[7] if r[3] == "optimal" else time_limit for r in mine]
        expanded = [r[6] for r in solved]
        med_exp = statistics.median(expanded) if expanded else float("nan")
        lines.append(f"{k:>4} {len(solved):>4}/{len(mine):<3} {statistics.median(times):>10.3f} {max(times):>10.3f} {med_exp:>16.0f}")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--maps", type=Path, default=Path("maps/movingai"))
    p.add_argument("--map", default="random-32-32-20")
    p.add_argument("--scens", type=int, default=25, help="scenarios 1..N")
    p.add_argument("--k", type=int, nargs="+", default=[5, 10, 15])
    p.add_argument("--time-limit", type=float, default=30.0)
    p.add_argument("--csv", type=Path, default=None)
    a = p.parse_args(argv)
    rows = run(a.maps, a.map, range(1, a.scens + 1), a.k, a.time_limit, a.csv)
    print(f"plain CBS on {a.map}, scenarios 1-{a.scens}, {a.time_limit:g} s limit "
          "(median/max runtime over all runs, unsolved at the limit; median expanded over solved runs)")
    print(summarize(rows, a.k, a.time_limit))
    return 0


if __name__ == "__main__":
    sys.exit(main())

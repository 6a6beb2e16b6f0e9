"""The low level by safe intervals against the space-time A*, on the same instances, in one command:

    python -m benchmarks.safe_intervals [--map maps/movingai/maze-128-128-2.map] [--k 20] [--seeds 3010,3016,3021]
                                        [--model maze-128-128-2-ml-s-tcrch] [--time-limit 60]

Each instance (seeded random start/goal pairs; by default three of maze-128-128-2's evaluation instances at the top of
`main`'s grid, where agents may wait hundreds of steps for their goals) is solved under the default configuration,
with the model's selector when `--model` names one (`--model none`: O0), once with the space-time A* and once with
`safe_intervals`, one after the other in this process, on the CPU clock. Prints both searches' status, CT nodes,
low-level expansions and runtime, and the runtime ratio where both solve; exits 1 if two optimal costs differ.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import mlcbs

from mlcbs.errors import reports_input_errors
from mlcbs.learning.collect import parse_seeds
from mlcbs.runs import Job


@reports_input_errors
def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--map", type=Path, default=Path("maps/movingai/maze-128-128-2.map"))
    p.add_argument("--k", type=int, default=20)
    p.add_argument("--seeds", type=parse_seeds, default=parse_seeds("3010,3016,3021"))
    p.add_argument("--model", default="maze-128-128-2-ml-s-tcrch", help="a shipped model name, a model file, or none")
    p.add_argument("--time-limit", type=float, default=60.0)
    a = p.parse_args(argv)
    options = {"time_limit": a.time_limit, "clock": "cpu"}
    if a.model != "none":
        options["model"] = a.model
    print(f"{a.map.name} k={a.k}, {mlcbs.DEFAULT_CONFIGURATION}, selector {a.model if a.model != 'none' else 'o0'}, "
          f"{a.time_limit:g} s CPU")
    print(f"{'seed':>6} {'astar':>22} {'safe_intervals':>22} {'ll_exp_ratio':>12} {'time_ratio':>10}")
    logs, mismatches = [], 0
    for seed in a.seeds:
        instance = Job(str(a.map), f"random:{seed}", a.k, "safe_intervals", {}).instance()
        steps = mlcbs.solve(instance, **options)
        intervals = mlcbs.solve(instance, safe_intervals=True, **options)
        both = steps.status == intervals.status == "optimal"
        if both and steps.cost != intervals.cost:
            mismatches += 1
        shown = []
        for r in (steps, intervals):
            shown.append(f"{r.status[:3]} {r.stats['hl_expanded']:>6} {r.stats['runtime_s']:>7.2f}s")
        ll_ratio = intervals.stats["ll_expanded"] / max(steps.stats["ll_expanded"], 1)
        ratio = intervals.stats["runtime_s"] / max(steps.stats["runtime_s"], 1e-9)
        if both:
            logs.append(math.log(ratio))
        cost = "" if not both or steps.cost == intervals.cost else f"  COST DIFFERS: {steps.cost} / {intervals.cost}"
        shown_ratio = ratio if both else float("nan")
        print(f"{seed:>6} {shown[0]:>22} {shown[1]:>22} {ll_ratio:>12.2f} {shown_ratio:>10.2f}{cost}")
    if logs:
        mean = math.exp(sum(logs) / len(logs))
        print(f"geometric mean runtime ratio where both solve: {mean:.2f} ({len(logs)} instances)")
    return 1 if mismatches else 0


if __name__ == "__main__":
    sys.exit(main())

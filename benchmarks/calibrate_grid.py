"""The k grid of a suite of maps, one command: per map, the range of agent counts over which a configuration's
success falls from all to none of a few scenarios, and five k across it.

    python -m benchmarks.calibrate_grid [--maps maps/movingai] [--only MAP ...] [--config CBSH2-WDG+T+C+R]
        [--scenarios 1 2] [--time-limit 20] [--csv results/movingai/calibration.csv]

For each map it solves the scenarios at k = 10, 15, 22, ... (x1.5, at most the scenario's agents) until none is
solved, then halves the gap to the last k where all were solved twice. The grid runs from 0.8x the largest k where
all were solved to the first k where none was: the suite's `MOVINGAI` grid (mlcbs/experiments/suites.py). Every probe is a
row of the CSV as it finishes (CPU clock); run again, it skips the probes there and prints the grids.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from mlcbs import configs
from mlcbs.errors import reports_input_errors
from mlcbs.files import append_row, read_rows
from mlcbs.runs import Job, run_job

COLUMNS = ["map", "k", "scen", "config", "time_limit", "status", "runtime_s", "hl_expanded"]


def agents_in(scen: Path) -> int:
    """The agents a MovingAI scenario file holds (its rows after the version line)."""
    with open(scen, encoding="utf-8") as f:
        return sum(1 for line in f if line.strip()) - 1


def grid_of(solved_by_k: dict[int, int], scenarios: int) -> list[int]:
    """Five k from 0.8x the largest k all scenarios solved to the first k none solved (see the module's text)."""
    all_solved = [k for k, n in solved_by_k.items() if n == scenarios]
    none_solved = [k for k, n in solved_by_k.items() if n == 0 and k > max(all_solved, default=0)]
    lo = max(2, round(0.8 * max(all_solved, default=2)))
    hi = min(none_solved, default=max(solved_by_k))
    return sorted({round(lo + i * (hi - lo) / 4) for i in range(5)})


class Calibration:
    """The probes of one map, answered from the CSV when they are there."""

    def __init__(self, csv: Path, maps: Path, name: str, config: str, scenarios: list[int], limit: float):
        self.csv, self.maps, self.name, self.config, self.scenarios, self.limit = csv, maps, name, config, scenarios, limit
        self.done = {(r["map"], int(r["k"]), int(r["scen"]), r["config"], float(r["time_limit"])): r["status"]
                     for r in (read_rows(csv) if csv.exists() else [])}
        self.max_k = min(agents_in(maps / f"{name}-random-{s}.scen") for s in scenarios)

    def solved(self, k: int) -> int:
        """How many of the scenarios the configuration solves with k agents."""
        count = 0
        for scen in self.scenarios:
            key = (self.name, k, scen, self.config, self.limit)
            if key not in self.done:
                job = Job(str(self.maps / f"{self.name}.map"), str(self.maps / f"{self.name}-random-{scen}.scen"), k,
                          self.config,
                          {**configs.REGISTRY[self.config], "time_limit": self.limit, "clock": "cpu"})
                row = run_job(job)
                append_row(self.csv, {"map": self.name, "k": k, "scen": scen, "config": self.config,
                                      "time_limit": f"{self.limit:g}", "status": row["status"],
                                      "runtime_s": row["runtime_s"], "hl_expanded": row["hl_expanded"]})
                self.done[key] = row["status"]
                print(f"{self.name} k={k} scen {scen}: {row['status']} {float(row['runtime_s']):.2f} s", flush=True)
            count += self.done[key] == "optimal"
        return count

    def grid(self) -> list[int]:
        solved, k = {}, min(10, self.max_k)
        while True:
            solved[k] = self.solved(k)
            if solved[k] == 0 or k == self.max_k:
                break
            k = min(self.max_k, round(k * 1.5))
        for _ in range(2):
            ok = max((k for k, n in solved.items() if n == len(self.scenarios)), default=None)
            bad = min((k for k, n in solved.items() if n == 0), default=None)
            if ok is None or bad is None or bad - ok <= 2:
                break
            mid = (ok + bad) // 2
            solved[mid] = self.solved(mid)
        return grid_of(solved, len(self.scenarios))


@reports_input_errors
def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--maps", type=Path, default=Path("maps/movingai"))
    p.add_argument("--only", nargs="+", metavar="MAP", help="these maps (stems) only; default every .map in --maps")
    p.add_argument("--config", default="CBSH2-WDG+T+C+R", choices=list(configs.REGISTRY))
    p.add_argument("--scenarios", nargs="+", type=int, default=[1, 2])
    p.add_argument("--time-limit", type=float, default=20.0)
    p.add_argument("--csv", type=Path, default=Path("results/movingai/calibration.csv"))
    a = p.parse_args(argv)
    a.csv.parent.mkdir(parents=True, exist_ok=True)
    names = a.only or sorted(m.stem for m in a.maps.glob("*.map"))
    grids = {name: Calibration(a.csv, a.maps, name, a.config, a.scenarios, a.time_limit).grid() for name in names}
    print("\nMOVINGAI = [")
    for name, grid in grids.items():
        print(f"    ({name!r}, {grid}),")
    print("]")
    return 0


if __name__ == "__main__":
    sys.exit(main())

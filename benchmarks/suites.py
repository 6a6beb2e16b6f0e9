"""The benchmark suites of benchmarks.frontier: per suite, its maps (stems of `maps/movingai`), each with its k, the
MovingAI random scenarios it runs and the time limit per run."""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Suite:
    name: str
    maps: tuple[tuple[str, tuple[int, ...]], ...]   # (map stem, its k)
    scenarios: tuple[int, ...]
    time_limit: float                                # seconds per run, CPU clock


# Where symmetry reasoning decides, with the reference's 30 s (../shared/reference, suite `frontier`).
FRONTIER = Suite("frontier", (
    ("random-32-32-20", (45, 50, 55)),
    ("room-32-32-4", (30, 35)),
    ("maze-128-128-2", (20, 30)),
    ("warehouse-10-20-10-2-1", (60, 80)),
), tuple(range(1, 6)), 30.0)

# The whole MovingAI benchmark: per map five k over which CBSH2-WDG+T+C+R's success falls from all to none of
# scenarios 1-2 (benchmarks.calibrate_grid at 10 s, results/movingai/calibration.csv), run at 60 s.
MOVINGAI = Suite("movingai", (
), tuple(range(1, 6)), 60.0)

SUITES = {s.name: s for s in (FRONTIER, MOVINGAI)}

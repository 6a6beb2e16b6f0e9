"""Benchmark suites: per suite, its maps (stems of `maps/movingai`), each with its k, the MovingAI random scenarios
it runs and the time limit per run. benchmarks.frontier runs them beside external solvers; the Hydra preset
`experiment=movingai` sweeps the MovingAI one (`${suite_grid:movingai}`)."""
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
# scenarios 1-2 (benchmarks.calibrate_grid --time-limit 10, results/movingai/calibration.csv), run at 60 s.
MOVINGAI = Suite("movingai", (
    ("Berlin_1_256", (90, 162, 234, 306, 378)),
    ("Boston_0_256", (90, 130, 171, 212, 252)),
    ("Paris_1_256", (90, 130, 171, 212, 252)),
    ("brc202d", (60, 68, 76, 85, 93)),
    ("den312d", (45, 49, 54, 58, 62)),
    ("den520d", (40, 72, 104, 136, 168)),
    ("empty-16-16", (40, 46, 51, 56, 62)),
    ("empty-32-32", (90, 99, 108, 117, 126)),
    ("empty-48-48", (90, 113, 136, 159, 182)),
    ("empty-8-8", (23, 25, 28, 30, 32)),
    ("ht_chantry", (50, 56, 62, 69, 75)),
    ("ht_mansion_n", (40, 58, 76, 94, 112)),
    ("lak303d", (40, 49, 58, 66, 75)),
    ("lt_gallowstemplar_n", (18, 26, 34, 42, 50)),
    ("maze-128-128-1", (12, 15, 18, 21, 24)),
    ("maze-128-128-10", (18, 22, 26, 29, 33)),
    ("maze-128-128-2", (8, 12, 15, 18, 22)),
    ("maze-32-32-2", (22, 24, 26, 28, 30)),
    ("maze-32-32-4", (2, 14, 26, 38, 50)),
    ("orz900d", (40, 49, 58, 66, 75)),
    ("ost003d", (60, 73, 86, 99, 112)),
    ("random-32-32-10", (60, 73, 86, 99, 112)),
    ("random-32-32-20", (40, 49, 58, 66, 75)),
    ("random-64-64-10", (90, 113, 136, 159, 182)),
    ("random-64-64-20", (82, 90, 97, 104, 112)),
    ("room-32-32-4", (30, 33, 36, 38, 41)),
    ("room-64-64-16", (40, 49, 58, 66, 75)),
    ("room-64-64-8", (26, 33, 40, 47, 54)),
    ("w_woundedcoast", (40, 58, 76, 94, 112)),
    ("warehouse-10-20-10-2-1", (90, 102, 115, 128, 140)),
    ("warehouse-10-20-10-2-2", (134, 164, 193, 222, 252)),
    ("warehouse-20-40-10-2-1", (151, 166, 180, 195, 210)),
    ("warehouse-20-40-10-2-2", (202, 230, 258, 287, 315)),
), tuple(range(1, 6)), 60.0)

SUITES = {s.name: s for s in (FRONTIER, MOVINGAI)}


def sweep_grid(name: str) -> list[dict]:
    """A suite as the blocks of a Hydra sweep (hydra.sweeper.grid): per map, its k."""
    return [{"map": stem, "k": ",".join(map(str, ks))} for stem, ks in SUITES[name].maps]

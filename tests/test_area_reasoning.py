"""Area reasoning (solve(..., area=True), `--area 1`): a vertex conflict of two agents whose cost-minimal paths meet
in an area of any shape at the same time steps is split by vertex constraints on each agent's exits from it, when a
search of the two MDDs proves the split sound. It must change only how the search splits, never the optimum: the
brute-force optimum tests (test_solver_small.py) and the MovingAI agreement tests run CBSH2-WDG+A and
CBSH2-WDG+T+C+R+A+CH; the proof itself is checked against enumerated paths in tests/cpp/test_area_reasoning.cpp.
Here: the case it is for, on a real map, where rectangles do not apply."""

from __future__ import annotations

from pathlib import Path

import mlcbs
import mlcbs.configs
from conftest import solve_optimal

MAPS = Path(__file__).resolve().parent.parent / "maps" / "movingai"


def mansion_pair() -> mlcbs.Instance:
    """Agents 48 and 81 of ht_mansion_n's first scenario: they come from the east into one room and leave it by the
    same staircase of cells, in step, before parting; every pair of their shortest paths collides there."""
    grid = mlcbs.Grid.load(str(MAPS / "ht_mansion_n.map"))
    full = mlcbs.Instance.load(str(MAPS / "ht_mansion_n.map"), str(MAPS / "ht_mansion_n-random-1.scen"), 82)
    return mlcbs.Instance.from_agents(grid, [full.starts[48], full.starts[81]], [full.goals[48], full.goals[81]])


def test_two_agents_leaving_a_room_in_step_need_one_area_split():
    inst = mansion_pair()
    default = mlcbs.configs.CLUSTERS["CBSH2-WDG+T+C+R+CH"]
    with_area = mlcbs.configs.CLUSTERS["CBSH2-WDG+T+C+R+A+CH"]
    plain = solve_optimal(inst, 100, **default)
    split = solve_optimal(inst, 100, **with_area)
    assert split.cost == plain.cost == 244
    # Measured: 13 CT nodes expanded without it (one vertex split per cell of the staircase), 1 with it.
    assert split.stats["hl_expanded"] == 1 and plain.stats["hl_expanded"] >= 10
    assert mlcbs.solve(inst, **{**with_area, "area": False}).stats["hl_expanded"] == plain.stats["hl_expanded"]

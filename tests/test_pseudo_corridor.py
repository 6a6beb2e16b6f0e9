"""Pseudo-corridor reasoning (solve(..., pseudo_corridor=True), `--pseudoCorridor 1`): a head-on conflict anywhere is
split as a corridor one move long. It must change only how the search splits, never the optimum: the brute-force
optimum tests (test_solver_small.py) and the MovingAI agreement tests run CBSH2-WDG+PC and CBSH2-WDG+T+C+PC+R+CH; the
splits themselves are checked against enumerated paths in tests/cpp/test_pseudo_corridor.cpp. Here: the case it is
for, on a real map."""

from __future__ import annotations

from pathlib import Path

import mlcbs
import mlcbs.configs
from conftest import solve_optimal, solve_stopped

MAPS = Path(__file__).resolve().parent.parent / "maps" / "movingai"


def test_agents_meeting_head_on_in_a_maze_need_far_fewer_ct_nodes():
    # maze-128-128-10, scenario 1, 22 agents: corridors ten cells wide, where agents walking along a wall meet
    # head-on. Measured: the default needs 2,013 CT nodes (cost 4,242), with pseudo-corridors about 100.
    inst = mlcbs.Instance.load(str(MAPS / "maze-128-128-10.map"), str(MAPS / "maze-128-128-10-random-1.scen"), 22)
    with_pc = mlcbs.configs.CLUSTERS["CBSH2-WDG+T+C+PC+R+CH"]
    split = solve_optimal(inst, 400, **with_pc)
    assert split.cost == 4242
    solve_stopped(inst, 400, **{**with_pc, "pseudo_corridor": False})

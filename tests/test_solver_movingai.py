"""Every configuration agrees on the optimum of real MovingAI instances, and the limits stop cleanly."""

from __future__ import annotations

import pytest

import mlcbs
from conftest import solve_checked
from test_solver_small import CONFIGS

CASES = [("random-32-32-20", i, 20) for i in (1, 2, 3)] + [("room-32-32-4", i, 15) for i in (1, 2)] + \
        [("warehouse-10-20-10-2-1", 1, 30), ("maze-128-128-2", 4, 10), ("den312d", 1, 20)]


@pytest.mark.parametrize("map_name,scen,k", CASES)
def test_configurations_agree_on_the_optimum(map_name, scen, k, maps):
    inst = mlcbs.Instance.load(str(maps / f"{map_name}.map"), str(maps / f"{map_name}-random-{scen}.scen"), k)
    costs = {}
    for name, options in CONFIGS.items():
        r = solve_checked(inst, time_limit=10 if name == "CBSH2-WDG" else 4, **options)
        if r.solved:
            costs[name] = r.cost
            assert r.stats["root_h"] <= r.cost - r.stats["root_cost"]
        else:
            assert r.status == "timeout"
    assert "CBSH2-WDG" in costs, "CBSH2-WDG must solve these within 10 s"
    assert len(set(costs.values())) == 1, costs


def test_memory_limit_is_a_status_not_a_crash(maps):
    inst = mlcbs.Instance.load(str(maps / "room-32-32-4.map"), str(maps / "room-32-32-4-random-2.scen"), 30)
    r = solve_checked(inst, time_limit=30, memory_limit_mb=1)
    assert r.status == "memory_limit" and r.cost is None and r.lower_bound >= r.stats["root_cost"]


def test_statistics_of_the_cbsh2_issue_are_reported(maps):
    inst = mlcbs.Instance.load(str(maps / "random-32-32-20.map"), str(maps / "random-32-32-20-random-1.scen"), 30)
    r = solve_checked(inst)
    s = r.stats
    assert r.solver == "CBSH2-WDG" and s["root_h"] > 0
    assert s["hl_expanded"] > 0 and s["hl_generated"] >= s["hl_expanded"] and s["ll_expanded"] > 0
    assert s["pair_searches"] > 0 and s["pair_memo_hits"] + s["pair_parent_reuses"] > 0
    split = s["time_low_level_s"] + s["time_heuristic_s"] + s["time_conflicts_s"] + s["time_oracle_s"] + s["time_other_s"]
    assert split == pytest.approx(s["runtime_s"], rel=0.05, abs=1e-3)
    assert s["peak_rss_mb"] > 0


def test_solve_releases_the_gil(maps):
    # While a solve of about a second runs in a thread, the main thread must keep running Python code.
    import threading

    inst = mlcbs.Instance.load(str(maps / "room-32-32-4.map"), str(maps / "room-32-32-4-random-1.scen"), 30)
    done = threading.Event()
    worker = threading.Thread(target=lambda: (mlcbs.solve(inst, heuristic="none", time_limit=1.0), done.set()))
    ticks = 0
    worker.start()
    while not done.is_set():
        ticks += 1
    worker.join()
    assert ticks > 2_000_000  # a held GIL would allow only the ~5 ms before the solve starts (~100k ticks)


@pytest.mark.parametrize("selector", ["o1", "o2", "o1o2"])
def test_lookahead_oracles_report_their_time_apart(selector, maps):
    inst = mlcbs.Instance.load(str(maps / "random-32-32-20.map"), str(maps / "random-32-32-20-random-1.scen"), 30)
    base = solve_checked(inst, time_limit=20)
    r = solve_checked(inst, time_limit=20, selector=selector)
    assert r.solved and r.cost == base.cost and r.solver == f"CBSH2-WDG+{selector}"
    s = r.stats
    assert s["time_oracle_s"] > 0 and base.stats["time_oracle_s"] == 0
    split = s["time_low_level_s"] + s["time_heuristic_s"] + s["time_conflicts_s"] + s["time_oracle_s"] + s["time_other_s"]
    assert split == pytest.approx(s["runtime_s"], rel=0.05, abs=1e-3)
    # The oracle builds both children of every conflict of each expanded node: many more low-level calls.
    assert s["ll_calls"] > 2 * s["hl_expanded"] + inst.num_agents

"""Every configuration agrees on the optimum of real MovingAI instances, and the limits stop cleanly."""

from __future__ import annotations

import threading
import time

import pytest

import mlcbs
from conftest import SAFETY_TIME_LIMIT, solve_checked, solve_optimal, solve_stopped
from test_solver_small import CONFIGS

CASES = [("random-32-32-20", i, 20) for i in (1, 2, 3)] + [("room-32-32-4", i, 15) for i in (1, 2)] + \
        [("warehouse-10-20-10-2-1", 1, 30), ("maze-128-128-2", 4, 10), ("den312d", 1, 20)]
# CT nodes each configuration may expand per case. Measured on CASES, the most a finishing case needs: CBS 477
# and ICBS+o1 123 (without den312d, see UNFINISHED), ICBS 7,363 and CBSH-CG 5,320 (den312d), CBSH-DG 46,
# the CBSH2-WDG variants 20.
NODE_LIMITS = {"CBS": 2_000, "ICBS": 30_000, "CBSH-CG": 20_000, "CBSH-DG": 1_000, "CBSH2-WDG": 1_000,
               "CBSH2-WDG+random": 1_000, "CBSH2-WDG+o1": 1_000, "CBSH2-WDG+o2": 1_000, "CBSH2-WDG+o1o2": 1_000,
               "ICBS+o1": 2_000, "CBSH2-WDG+ML": 1_000, "CBSH2-WDG+ML+shortlist": 1_000, "CBSH2-WDG+shortlist": 1_000,
               "CBSH2-WDG+CH": 1_000, "CBSH2-WDG+T+C+R+CH": 1_000, "CBSH2-WDG+CH+o1": 1_000, "CBSH2-WDG+SIPP": 1_000,
               "CBSH2-WDG+T+C+R+CH+SIPP": 1_000, "CBSH2-WDG+A": 1_000, "CBSH2-WDG+T+C+R+A+CH": 1_000,
               "CBSH2-WDG+PC": 1_000, "CBSH2-WDG+T+C+PC+R+CH": 1_000,
               "CBSH2-WDG+T+C+PC+R+A+CH": 1_000, "CBSH2-WDG+o0-latest": 1_000,
               "CBSH2-WDG+T+C+PC+R+A+CH+PF": 2_000}
# The (case, configuration) pairs expected NOT to finish within their node limit; every other pair must.
# On den312d CBS needs 67,907 nodes (7 s) and ICBS+o1 7,363 nodes (4 s, its lookahead is costly).
UNFINISHED = {(("den312d", 1, 20), "CBS"), (("den312d", 1, 20), "ICBS+o1")}


@pytest.mark.parametrize("map_name,scen,k", CASES)
def test_configurations_agree_on_the_optimum(map_name, scen, k, maps):
    inst = mlcbs.Instance.load(str(maps / f"{map_name}.map"), str(maps / f"{map_name}-random-{scen}.scen"), k)
    costs, stopped = {}, {}
    for name, options in CONFIGS.items():
        if ((map_name, scen, k), name) in UNFINISHED:
            stopped[name] = solve_stopped(inst, NODE_LIMITS[name], **options).lower_bound
            continue
        r = solve_optimal(inst, NODE_LIMITS[name], **options)
        costs[name] = r.cost
        assert r.stats["root_h"] <= r.cost - r.stats["root_cost"], f"{name}: inadmissible root heuristic"
    assert len(set(costs.values())) == 1, costs
    optimum = next(iter(costs.values()))
    assert all(bound <= optimum for bound in stopped.values()), (stopped, optimum)


def test_memory_limit_is_a_status_not_a_crash(maps):
    # The memory check runs before the first expansion, so a 1 MB limit stops every search at once.
    inst = mlcbs.Instance.load(str(maps / "room-32-32-4.map"), str(maps / "room-32-32-4-random-2.scen"), 30)
    r = solve_checked(inst, time_limit=SAFETY_TIME_LIMIT, memory_limit_mb=1)
    assert r.status == "memory_limit" and r.cost is None and r.lower_bound >= r.stats["root_cost"]


def test_statistics_of_the_cbsh2_issue_are_reported(maps):
    inst = mlcbs.Instance.load(str(maps / "random-32-32-20.map"), str(maps / "random-32-32-20-random-1.scen"), 30)
    r = solve_optimal(inst, 1_000)  # finishes in 45 CT nodes
    s = r.stats
    assert r.solver == "CBSH2-WDG" and s["root_h"] > 0
    assert s["hl_expanded"] > 0 and s["hl_generated"] >= s["hl_expanded"] and s["ll_expanded"] > 0
    assert s["pair_searches"] > 0 and s["pair_memo_hits"] + s["pair_parent_reuses"] > 0
    split = s["time_low_level_s"] + s["time_heuristic_s"] + s["time_conflicts_s"] + s["time_oracle_s"] + s["time_other_s"]
    assert split == pytest.approx(s["runtime_s"], rel=0.05, abs=1e-3)
    assert s["peak_rss_mb"] > 0


def count_until(event: threading.Event, start=None) -> tuple[int, float]:
    """Calls start() (if given), then runs a Python loop until `event` is set; returns its iterations and
    the seconds since the call."""
    ticks, begin = 0, time.perf_counter()
    if start is not None:
        start()
    while not event.is_set():
        ticks += 1
    return ticks, time.perf_counter() - begin


def test_solve_releases_the_gil(maps):
    # While a solve runs in a thread, the main thread must keep running Python code. The solve is a fixed
    # amount of work (ICBS stopped after 5,000 CT nodes, about 0.7 s here), and the main thread's rate
    # during it is compared with the same loop's rate alone, so the verdict does not depend on the machine's
    # speed. Measured: about 50% with the GIL released (2 cores, loaded); a C call that keeps the GIL gives 1%.
    inst = mlcbs.Instance.load(str(maps / "room-32-32-4.map"), str(maps / "room-32-32-4-random-1.scen"), 30)
    alone = threading.Event()
    timer = threading.Timer(0.2, alone.set)
    base_ticks, base_s = count_until(alone, timer.start)
    timer.join()
    done, result = threading.Event(), []

    def work():
        try:
            result.append(mlcbs.solve(inst, config=mlcbs.PAPER_BASELINE, heuristic="none", node_limit=5_000, time_limit=SAFETY_TIME_LIMIT))
        finally:
            done.set()  # also if solve() raised, so that the loop below ends

    worker = threading.Thread(target=work)
    ticks, seconds = count_until(done, worker.start)
    worker.join()
    assert result[0].status == "node_limit" and result[0].stats["hl_expanded"] == 5_000
    share = (ticks / seconds) / (base_ticks / base_s)
    assert share > 0.2, f"the main thread ran at {share:.0%} of its rate during the {seconds:.2f} s solve()"


@pytest.mark.parametrize("selector", ["o1", "o2", "o1o2"])
def test_lookahead_oracles_report_their_time_apart(selector, maps):
    inst = mlcbs.Instance.load(str(maps / "random-32-32-20.map"), str(maps / "random-32-32-20-random-1.scen"), 30)
    base = solve_optimal(inst, 1_000)  # 45 CT nodes; the oracles 17 or 18
    r = solve_optimal(inst, 1_000, selector=selector)
    assert r.cost == base.cost and r.solver == f"CBSH2-WDG+{selector}"
    s = r.stats
    assert s["time_oracle_s"] > 0 and base.stats["time_oracle_s"] == 0
    split = s["time_low_level_s"] + s["time_heuristic_s"] + s["time_conflicts_s"] + s["time_oracle_s"] + s["time_other_s"]
    assert split == pytest.approx(s["runtime_s"], rel=0.05, abs=1e-3)
    # The oracle builds both children of every conflict of each expanded node: many more low-level calls.
    assert s["ll_calls"] > 2 * s["hl_expanded"] + inst.num_agents

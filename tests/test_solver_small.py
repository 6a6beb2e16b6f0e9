"""CBS on hand-made maps with answers worked out by hand, and against a brute-force optimum."""

from __future__ import annotations

import random

import pytest

import mlcbs
import mlcbs.configs
from brute_force import optimal_sum_of_costs
from conftest import solve_checked, solve_optimal, solve_stopped


# The configurations of the CBSH2 issue and the lookahead oracles; every one must return the optimum.
CONFIGS = {**mlcbs.configs.CONFIGS, "CBSH2-WDG+random": dict(heuristic="wdg", selector="random", seed=3),
           "CBSH2-WDG+o1": dict(heuristic="wdg", selector="o1"), "CBSH2-WDG+o2": dict(heuristic="wdg", selector="o2"),
           "CBSH2-WDG+o1o2": dict(heuristic="wdg", selector="o1o2"), "ICBS+o1": dict(heuristic="none", selector="o1")}
# A linear ranker with the paper's five largest ML-O weights (features 67, 5, 23, 3, 12).
PAPER_TOP_WEIGHTS = [0.0] * len(mlcbs.feature_names())
for index, weight in [(67, 0.858), (5, -0.833), (23, 0.776), (3, 0.540), (12, -0.539)]:
    PAPER_TOP_WEIGHTS[index - 1] = weight
CONFIGS["CBSH2-WDG+ML"] = dict(heuristic="wdg", selector="linear", linear_weights=PAPER_TOP_WEIGHTS)
# The shortlist: its lookahead, and the target conflicts' side-0 children it defers (built when first popped).
CONFIGS["CBSH2-WDG+ML+shortlist"] = dict(heuristic="wdg", selector="linear", linear_weights=PAPER_TOP_WEIGHTS,
                                             shortlist=3)
# O0's shortlist: f-cardinal conflicts first among O0's top 3 (f-aware prioritization).
CONFIGS["CBSH2-WDG+shortlist"] = dict(heuristic="wdg", selector="o0", shortlist=3)
# The cluster heuristic: alone, with the reasoning, and under O1's lookahead (children evaluated on threads).
CONFIGS["CBSH2-WDG+CH"] = dict(heuristic="wdg", clusters=True)
CONFIGS["CBSH2-WDG+T+C+R+CH"] = mlcbs.configs.CLUSTERS["CBSH2-WDG+T+C+R+CH"]
CONFIGS["CBSH2-WDG+CH+o1"] = dict(heuristic="wdg", selector="o1", clusters=True)
# Area reasoning, alone (it then takes the conflicts rectangles would) and beside the default's reasoning.
CONFIGS["CBSH2-WDG+A"] = dict(heuristic="wdg", area=True)
CONFIGS["CBSH2-WDG+T+C+R+A+CH"] = mlcbs.configs.CLUSTERS["CBSH2-WDG+T+C+R+A+CH"]
# Pseudo-corridor reasoning, alone and beside the default's reasoning.
CONFIGS["CBSH2-WDG+PC"] = dict(heuristic="wdg", pseudo_corridor=True)
CONFIGS["CBSH2-WDG+T+C+PC+R+CH"] = mlcbs.configs.CLUSTERS["CBSH2-WDG+T+C+PC+R+CH"]
CONFIGS["CBSH2-WDG+T+C+PC+R+A+CH"] = mlcbs.configs.CLUSTERS["CBSH2-WDG+T+C+PC+R+A+CH"]
# The low level by safe intervals, alone and under the default.
CONFIGS["CBSH2-WDG+SIPP"] = dict(heuristic="wdg", safe_intervals=True)
CONFIGS["CBSH2-WDG+T+C+R+CH+SIPP"] = mlcbs.configs.SAFE_INTERVALS["CBSH2-WDG+T+C+R+CH+SIPP"]
# O0 with its ties to the latest conflict, alone and in turns with O0 over the strongest reasoning.
CONFIGS["CBSH2-WDG+o0-latest"] = dict(heuristic="wdg", selector="o0-latest")
CONFIGS["CBSH2-WDG+T+C+PC+R+A+CH+PF"] = mlcbs.configs.PORTFOLIO["CBSH2-WDG+T+C+PC+R+A+CH+PF"]


# The hand-made instances below need at most a few dozen CT nodes with every configuration.
HAND_NODE_LIMIT = 1_000


def instance(rows, starts, goals):
    return mlcbs.Instance.from_agents(mlcbs.Grid.from_rows(rows), starts, goals)


@pytest.mark.parametrize("config", CONFIGS)
def test_corridor_swap_needs_the_pocket(config):
    # Agents swap ends of a 6-cell corridor; one ducks into the pocket above x = 3 while the other
    # passes: 5 + (5 + 2) = 12.
    rows = ["@@@.@@", "......"]
    r = solve_optimal(instance(rows, [(0, 1), (5, 1)], [(5, 1), (0, 1)]), HAND_NODE_LIMIT, **CONFIGS[config])
    assert r.cost == 12


@pytest.mark.parametrize("config", CONFIGS)
def test_agent_parked_on_the_only_path_steps_aside(config):
    # Agent 0 sits on its goal (2,1) in the corridor; agent 1 must pass. Agent 0 steps up into the
    # pocket at t = 1, waits while agent 1 passes at t = 2, and is back at t = 3: 3 + 4 = 7.
    rows = ["@@.@@", "....."]
    r = solve_optimal(instance(rows, [(2, 1), (0, 1)], [(2, 1), (4, 1)]), HAND_NODE_LIMIT, **CONFIGS[config])
    assert r.cost == 7
    assert r.paths[0][-1] == (2, 1) and len(r.paths[0]) == 4


@pytest.mark.parametrize("config", CONFIGS)
def test_two_by_two_rotation_moves_all_at_once(config):
    # Four agents each move one cell clockwise; a rotation has neither vertex nor swap conflicts: 4 x 1.
    cells = [(0, 0), (1, 0), (1, 1), (0, 1)]
    r = solve_optimal(instance(["..", ".."], cells, cells[1:] + cells[:1]), HAND_NODE_LIMIT, **CONFIGS[config])
    assert r.cost == 4


def test_two_agents_swapping_in_a_two_cell_corridor_have_no_solution_and_time_out():
    r = solve_checked(instance([".."], [(0, 0), (1, 0)], [(1, 0), (0, 0)]), time_limit=0.3)
    assert r.status == "timeout"
    assert r.cost is None and r.lower_bound >= 2


def test_goal_in_another_component_is_no_solution():
    r = solve_checked(instance([".@."], [(0, 0)], [(2, 0)]))
    assert r.status == "no_solution"


def test_node_limit_stops_with_a_valid_lower_bound():
    rows = ["@@@.@@", "......"]
    r = solve_checked(instance(rows, [(0, 1), (5, 1)], [(5, 1), (0, 1)]), node_limit=1, **CONFIGS["CBS"])
    assert r.status == "node_limit"
    assert 10 <= r.lower_bound <= 12 and r.stats["hl_expanded"] == 1


def random_rows(rng: random.Random, width: int, height: int, density: float) -> list[str]:
    return ["".join("@" if rng.random() < density else "." for _ in range(width)) for _ in range(height)]


def brute_force_case(kind: str, seed: int) -> tuple[list[str], mlcbs.Instance] | None:
    """The random map and instance of (kind, seed), or None if the seed gives none (too few free cells, or a
    largest component smaller than k). "spread": up to 6x6 with obstacles; "crowded": 3-4 agents on 3x3 to
    4x4, where most of them interact."""
    rng = random.Random(seed)
    if kind == "spread":
        width, height, k = rng.randint(3, 6), rng.randint(2, 6), rng.randint(2, 4)
    else:
        width, height, k = rng.randint(3, 4), rng.randint(3, 4), rng.randint(3, 4)
    rows = random_rows(rng, width, height, rng.choice([0.0, 0.15, 0.25]))
    if sum(row.count(".") for row in rows) < k + 1:
        return None
    try:
        return rows, mlcbs.Instance.random(mlcbs.Grid.from_rows(rows), k, seed)
    except ValueError:  # largest component smaller than k
        return None


# Valid seeds left out because some configuration needs far more search than a unit test affords (measured:
# CBSH2-WDG and its variants unfinished after 10,000 to 70,000 CT nodes and 10 s, the others after 200,000+):
# spread 29 and 125 (optimum 28), crowded 53 (optimum 46). Crowded 47 (optimum 28) is solved by all, but
# needs up to 216,393 CT nodes (CBS) and about 30 s over the configurations. Crowded 73 (4 agents on 4x3):
# CBSH2-WDG unfinished after 100,000 CT nodes and 16 s, its lower bound still rising.
TOO_HARD = {("spread", 29), ("spread", 125), ("crowded", 47), ("crowded", 53), ("crowded", 73)}


def branches(instance: mlcbs.Instance) -> bool:
    """Whether the search must branch: the root's paths (each a shortest path that avoids those planned before it)
    conflict, i.e. the root is not a goal."""
    return mlcbs.solve(instance, config="CBS", node_limit=1).stats["hl_expanded"] >= 1


def valid_seeds(kind: str, count: int) -> list[int]:
    """The first `count` seeds, from 0 up, that give a valid instance on which the search branches (a case whose root
    is already a solution tests nothing of the search), and are not TOO_HARD."""
    seeds, seed = [], 0
    while len(seeds) < count:
        case = None if (kind, seed) in TOO_HARD else brute_force_case(kind, seed)
        if case is not None and branches(case[1]):
            seeds.append(seed)
        seed += 1
    return seeds


# Chosen at collection time, so that no case is ever skipped: every one is a valid instance.
CASES = [("spread", s) for s in valid_seeds("spread", 120)] + [("crowded", s) for s in valid_seeds("crowded", 60)]
# CT nodes each configuration may expand on a solvable case; every solvable case must finish within it.
# Measured over CASES: the most any case needs (in brackets); each limit is about 3.5x that.
NODE_LIMITS = {
    "CBS": 3_500_000,             # [1,011,368] spread 266
    "ICBS": 50_000,               # [14,117] spread 255
    "CBSH-CG": 45_000,            # [13,194] spread 255
    "CBSH-DG": 25_000,            # [7,329] spread 255
    "CBSH2-WDG": 20_000,          # [5,767] spread 255
    "CBSH2-WDG+random": 40_000,   # [11,105] spread 255
    "CBSH2-WDG+o1": 25_000,       # [6,996] spread 255
    "CBSH2-WDG+o2": 50_000,       # [14,108] spread 255
    "CBSH2-WDG+o1o2": 25_000,     # [6,754] spread 255
    "ICBS+o1": 50_000,            # [14,127] spread 255
    "CBSH2-WDG+ML": 21_000,       # [6,068] spread 255
    "CBSH2-WDG+ML+shortlist": 26_000,  # [7,383] spread 255
    "CBSH2-WDG+shortlist": 21_000,     # [5,938] spread 255
    "CBSH2-WDG+CH": 14_000,       # [3,898] spread 255
    "CBSH2-WDG+T+C+R+CH": 3_200,  # [905] spread 266
    "CBSH2-WDG+CH+o1": 12_000,    # [3,331] spread 255
    "CBSH2-WDG+SIPP": 20_000,     # as CBSH2-WDG: on these maps agents rarely wait long enough for safe intervals
    "CBSH2-WDG+T+C+R+CH+SIPP": 3_200,
    "CBSH2-WDG+A": 20_000,
    "CBSH2-WDG+T+C+R+A+CH": 3_200,
    "CBSH2-WDG+PC": 20_000,
    "CBSH2-WDG+T+C+PC+R+CH": 3_200,
    "CBSH2-WDG+T+C+PC+R+A+CH": 3_200,
    "CBSH2-WDG+o0-latest": 20_000,
    "CBSH2-WDG+T+C+PC+R+A+CH+PF": 6_400,  # both searches' nodes
}
# On the cases with no solution, which CBS cannot prove, every configuration must stop at this limit.
UNSOLVABLE_NODE_LIMIT = 100


@pytest.fixture(scope="module")
def optimum_cache():
    return {}


def test_the_brute_force_cases_are_as_many_as_before():
    assert set(NODE_LIMITS) == set(CONFIGS)
    assert len(CASES) == len(set(CASES)) == 180 and not TOO_HARD & set(CASES)


@pytest.mark.parametrize("config", CONFIGS)
@pytest.mark.parametrize("kind,seed", CASES)
def test_cost_equals_brute_force_optimum(kind, seed, config, optimum_cache):
    rows, inst = brute_force_case(kind, seed)
    key = (kind, seed)
    if key not in optimum_cache:
        optimum_cache[key] = optimal_sum_of_costs(rows, inst.starts, inst.goals)
    best = optimum_cache[key]
    if best is None:  # CBS cannot prove unsolvability: it must stop at its limit and not claim a solution
        solve_stopped(inst, UNSOLVABLE_NODE_LIMIT, **CONFIGS[config])
        return
    r = solve_optimal(inst, NODE_LIMITS[config], **CONFIGS[config])
    assert r.cost == best, (rows, inst.starts, inst.goals)
    assert r.stats["root_h"] <= best - r.stats["root_cost"], "inadmissible root heuristic"


@pytest.mark.parametrize("config", CONFIGS)
def test_same_seed_same_search(config, maps):
    inst = mlcbs.Instance.load(str(maps / "random-32-32-20.map"), str(maps / "random-32-32-20-random-3.scen"), 18)
    options = {**CONFIGS[config], "seed": 5}
    a = solve_optimal(inst, HAND_NODE_LIMIT, **options)  # at most 6 CT nodes
    b = solve_optimal(inst, HAND_NODE_LIMIT, **options)
    assert a.cost == b.cost and a.paths == b.paths
    for key in ("hl_expanded", "hl_generated", "ll_expanded", "root_cost"):
        assert a.stats[key] == b.stats[key]


def test_seeded_random_instances_are_reproducible_and_in_one_component(maps):
    grid = mlcbs.Grid.load(str(maps / "random-32-32-20.map"))
    a, b = mlcbs.Instance.random(grid, 30, 11), mlcbs.Instance.random(grid, 30, 11)
    assert a.starts == b.starts and a.goals == b.goals
    assert len(set(a.starts)) == 30 and len(set(a.goals)) == 30
    s0 = a.starts[0]
    assert all(grid.distance(s0, c) is not None for c in a.starts + a.goals)


def test_unknown_option_names_raise_value_error():
    inst = instance(["..."], [(0, 0)], [(2, 0)])
    with pytest.raises(ValueError, match="argument heuristic: 'xyz' is not one of none, cg, dg, wdg"):
        mlcbs.solve(inst, heuristic="xyz")
    with pytest.raises(ValueError, match="argument selector: 'best' is not one of o0, o0-latest, earliest"):
        mlcbs.solve(inst, selector="best")

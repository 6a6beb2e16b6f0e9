"""Target reasoning (solve(..., target=True), `--target 1`): a conflict with an agent resting at its goal is split
by length constraints. It must change only how the search splits, never the optimum: checked against the
brute-force optimum on small grids, including goal passings, with every configuration; and it must turn the
instances it is for (agents passing the goals of agents that arrived early) from hopeless into quick."""

from __future__ import annotations

import shutil
import subprocess

import pytest

import mlcbs
import mlcbs.configs
from brute_force import optimal_sum_of_costs
from conftest import REPO, solve_optimal, solve_stopped
from test_oracles import CASES as PAPER_CASES, NODE_LIMIT as PAPER_NODE_LIMIT, paper_instance
from test_solver_small import CASES, PAPER_TOP_WEIGHTS, UNSOLVABLE_NODE_LIMIT, brute_force_case

# Every configuration of the brute-force test, with target reasoning; the node limits are 3.5x to 4.2x the most
# any of the brute-force cases needs with target reasoning (measured, in brackets; without it, CBSH2-WDG needs up
# to 5,767 and ICBS up to 14,117: test_solver_small.py).
CONFIGS = {f"{name}+T": {**options, "target": True} for name, options in mlcbs.configs.CONFIGS.items()}
CONFIGS.update({"CBSH2-WDG+T+o1": dict(heuristic="wdg", selector="o1", target=True),
                "CBSH2-WDG+T+o2": dict(heuristic="wdg", selector="o2", target=True),
                "CBSH2-WDG+T+o1o2": dict(heuristic="wdg", selector="o1o2", target=True),
                "CBSH2-WDG+T+ML": dict(heuristic="wdg", selector="linear", linear_weights=PAPER_TOP_WEIGHTS,
                                           target=True)})
NODE_LIMITS = {
    "CBS+T": 1_000_000,            # [285,650] spread 12
    "ICBS+T": 15_000,              # [4,094] spread 255
    "CBSH-CG+T": 12_000,           # [3,196] spread 255
    "CBSH-DG+T": 8_500,            # [2,427] spread 255
    "CBSH2-WDG+T": 5_500,          # [1,550] spread 255
    "CBSH2-WDG+T+o1": 5_500,       # [1,555] spread 255
    "CBSH2-WDG+T+o2": 8_000,       # [2,249] spread 148
    "CBSH2-WDG+T+o1o2": 7_000,     # [1,972] spread 255
    "CBSH2-WDG+T+ML": 8_500,   # [2,424] spread 255
}


def instance(rows, starts, goals):
    """The brute force's '#' walls are '@' in a map."""
    return mlcbs.Instance.from_agents(mlcbs.Grid.from_rows([r.replace("#", "@") for r in rows]), starts, goals)


def test_the_configurations_name_target_reasoning():
    assert set(NODE_LIMITS) == set(CONFIGS)
    inst = instance(["..."], [(0, 0)], [(2, 0)])
    for name, options in CONFIGS.items():
        assert mlcbs.solve(inst, config=mlcbs.PAPER_BASELINE, **options).solver == name
    assert mlcbs.solve(inst, config=mlcbs.PAPER_BASELINE).solver == "CBSH2-WDG"
    assert mlcbs.solve(inst).solver == mlcbs.DEFAULT_CONFIGURATION  # the default of every door


@pytest.fixture(scope="module")
def optimum_cache():
    return {}


@pytest.mark.parametrize("config", CONFIGS)
@pytest.mark.parametrize("kind,seed", CASES)
def test_cost_equals_brute_force_optimum_with_target_reasoning(kind, seed, config, optimum_cache):
    rows, inst = brute_force_case(kind, seed)
    if (kind, seed) not in optimum_cache:
        optimum_cache[(kind, seed)] = optimal_sum_of_costs(rows, inst.starts, inst.goals)
    best = optimum_cache[(kind, seed)]
    if best is None:
        solve_stopped(inst, UNSOLVABLE_NODE_LIMIT, **CONFIGS[config])
        return
    r = solve_optimal(inst, NODE_LIMITS[config], **CONFIGS[config])
    assert r.cost == best, (rows, inst.starts, inst.goals)
    assert r.stats["root_h"] <= best - r.stats["root_cost"], "inadmissible root heuristic"


# Goal passings worked out by hand (the brute force agrees): rows, starts, goals, optimum.
GOAL_PASSINGS = {
    # Agent 0's goal (3,0) lies on agent 1's only way; agent 0 waits below it until agent 1 has passed: 4 + 5.
    "wait_below_the_goal": (["......", "###.##"], [(3, 1), (0, 0)], [(3, 0), (5, 0)], 9),
    # Agent 0 starts on its goal in a corridor and must step into the pocket and come back: 2 + 3.
    "parked_on_the_goal": (["#.##", "...."], [(1, 1), (0, 1)], [(1, 1), (3, 1)], 5),
    # Agents 1 and 2 both pass agent 0's goal (1,1) below its pocket (side 1 of the split constrains both):
    # agent 1 passes at t = 1, agent 2 follows from the lower pocket at t = 2, agent 0 comes down at t = 3:
    # 3 + 5 + 5.
    "two_pass_one_goal": (["#.####", "......", "#.####"], [(1, 0), (0, 1), (1, 2)], [(1, 1), (5, 1), (4, 1)], 13),
    # Each agent's goal lies on the other's way, in one corridor with a pocket at x = 2 between them: 9.
    "crossing_goals": ([".....", "##.##"], [(0, 0), (4, 0)], [(3, 0), (1, 0)], 9),
    # A long wait: agent 1 is at (5,1) at t = 5; agent 0 waits in its pocket and comes down at t = 6: 6 + 7.
    "late_pass": (["#####.##", "........"], [(5, 0), (0, 1)], [(5, 1), (7, 1)], 13),
    # The same in two lanes at once: 2 x (4 + 5).
    "two_lanes": (["###.##", "......", "######", "###.##", "......"], [(3, 0), (0, 1), (3, 3), (0, 4)],
                  [(3, 1), (5, 1), (3, 4), (5, 4)], 18),
}
PASSING_CONFIGS = {**mlcbs.configs.CONFIGS, "CBSH2-WDG+o1": dict(heuristic="wdg", selector="o1"),
                   "CBSH2-WDG+o2": dict(heuristic="wdg", selector="o2")}


@pytest.mark.parametrize("name", GOAL_PASSINGS)
@pytest.mark.parametrize("config", PASSING_CONFIGS)
def test_goal_passings_with_and_without_target_reasoning(name, config):
    rows, starts, goals, by_hand = GOAL_PASSINGS[name]
    assert optimal_sum_of_costs(rows, starts, goals) == by_hand
    inst = instance(rows, starts, goals)
    off = solve_optimal(inst, 10_000, **PASSING_CONFIGS[config])
    on = solve_optimal(inst, 10_000, **{**PASSING_CONFIGS[config], "target": True})
    assert off.cost == on.cost == by_hand


def lanes(n: int, width: int, pocket: int):
    """n lanes, each a corridor of `width` cells with a pocket above x = `pocket`: agent A starts in the pocket
    and its goal is the cell below; agent B walks the corridor from x = 0 to its far end and reaches A's goal at
    t = pocket. A must wait in the pocket until B has passed: A's cost is pocket + 1, B's width - 1."""
    rows, starts, goals = [], [], []
    for i in range(n):
        rows += ["".join("." if x == pocket else "@" for x in range(width)), "." * width]
        if i < n - 1:
            rows.append("@" * width)
        starts += [(pocket, 3 * i), (0, 3 * i + 1)]
        goals += [(pocket, 3 * i + 1), (width - 1, 3 * i + 1)]
    return instance(rows, starts, goals)


def test_target_reasoning_turns_a_hopeless_instance_into_a_quick_one():
    # Vertex splits forbid A its goal one time step at a time (each a CT node, for each lane, in every
    # combination): without target reasoning CBSH2-WDG needs 17,633 CT nodes here (2.6 s). With it, each lane's
    # conflict is one split whose side 1 has no path: one expansion per lane, and WDG's root bound is exact.
    inst = lanes(4, 44, 40)
    solve_stopped(inst, 2_000)
    r = solve_optimal(inst, 10, target=True)
    assert r.cost == 4 * (41 + 43) and r.stats["root_h"] == r.cost - r.stats["root_cost"]
    assert r.stats["hl_expanded"] == 4 and r.solver == "CBSH2-WDG+T"
    for heuristic in ("none", "cg", "dg"):  # the split alone, without WDG's help, is as quick
        assert solve_optimal(inst, 10, heuristic=heuristic, target=True).cost == r.cost


def test_same_seed_same_search_with_target_reasoning(maps):
    inst = mlcbs.Instance.load(str(maps / "random-32-32-20.map"), str(maps / "random-32-32-20-random-1.scen"), 30)
    for options in ({}, {"selector": "o1"}, {"selector": "random", "seed": 3}):
        a = solve_optimal(inst, 1_000, target=True, **options)
        b = solve_optimal(inst, 1_000, target=True, **options)
        assert a.paths == b.paths and a.stats["hl_expanded"] == b.stats["hl_expanded"]
        assert a.stats["ll_expanded"] == b.stats["ll_expanded"]
        assert a.cost == solve_optimal(inst, 1_000, **options).cost


def test_recording_with_target_reasoning_writes_the_same_schema(tmp_path):
    inst = mlcbs.Instance.load(str(REPO / "maps" / "movingai" / "random-32-32-20.map"),
                               str(REPO / "maps" / "movingai" / "random-32-32-20-random-1.scen"), 30)
    svm, side = tmp_path / "t.svmrank", tmp_path / "t.csv"
    with mlcbs.DatasetWriter(str(svm), str(side), "t") as writer:
        r = solve_optimal(inst, 1_000, selector="o1", recorder=writer, target=True, threads=1)
    assert writer.nodes_written > 0 and r.solver == "CBSH2-WDG+T+o1"
    lines = svm.read_text().splitlines()
    n = len(mlcbs.feature_names())
    assert all([p.split(":")[0] for p in line.split()[2:]] == [str(i) for i in range(1, n + 1)] for line in lines)
    assert any(float(line.split()[2 + 67].split(":")[1]) != 0 for line in lines)  # 68 is_target_reasoning marks some
    sidecar = side.read_text()
    assert "target" in sidecar  # target conflicts keep their kind (the paper's features treat them as vertex ones)


def test_the_executable_takes_target(tmp_path, maps):
    exe = shutil.which("mlcbs")  # as the other executable tests: the one `pip install .` put on PATH
    assert exe is not None, "the mlcbs executable is not on PATH (pip install .)"
    m, s = maps / "random-32-32-20.map", maps / "random-32-32-20-random-1.scen"
    base = ["-m", str(m), "-a", str(s), "-k", "30", "-t", "60", "--nodeLimit", "1000", "--config", "CBSH2-WDG"]
    on = subprocess.run([exe, *base, "--target", "1", "-o", str(tmp_path / "s.csv")], capture_output=True, text=True)
    off = subprocess.run([exe, *base, "--target", "0"], capture_output=True, text=True)
    assert on.returncode == 0 and off.returncode == 0, on.stderr + off.stderr
    assert on.stdout.strip().endswith("solver=CBSH2-WDG+T") and off.stdout.strip().endswith("solver=CBSH2-WDG")
    cost = lambda out: out.split()[1]
    assert cost(on.stdout) == cost(off.stdout) == "cost=637"
    assert ",CBSH2-WDG+T," in (tmp_path / "s.csv").read_text()
    bad = subprocess.run([exe, *base, "--target", "2"], capture_output=True, text=True)
    assert bad.returncode == 2 and "option --target: '2' is not 0 or 1" in bad.stderr


def test_the_hydra_solver_config_turns_it_on(tmp_path):
    from hydra import compose, initialize_config_dir

    from mlcbs.experiments import experiment as app
    with initialize_config_dir(config_dir=str(app.config_dir()), version_base=None):
        settings = app.settings_of(compose("config", overrides=["solver=cbsh2-t"]))
        assert settings.solver.name == "CBSH2-WDG+T" and app.solve_options(settings)["target"] is True
        assert app.solve_options(settings)["target"] is True
        plain = app.settings_of(compose("config", overrides=["solver=cbsh2"]))
        assert app.solve_options(plain)["target"] is False


@pytest.mark.parametrize("v,i", [(v, i) for h, v, i in PAPER_CASES if h == "wdg"])
def test_paper_instances_have_the_same_optimum_with_target_reasoning(v, i):
    # The 20x20 random maps of the paper (k = 18): with target reasoning CBSH2-WDG needs at most 71 CT nodes where
    # it needs up to 529 without (v2 test1: 529 -> 66); the lookahead oracle builds its children with its splits.
    inst = paper_instance(v, i)
    base = solve_optimal(inst, PAPER_NODE_LIMIT)
    for selector in ("o0", "o1"):
        assert solve_optimal(inst, PAPER_NODE_LIMIT, selector=selector, target=True).cost == base.cost, selector

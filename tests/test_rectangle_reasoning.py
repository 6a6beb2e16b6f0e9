"""Rectangle reasoning (solve(..., rectangle=True), `--rectangle 1`): a vertex conflict of two agents crossing a
rectangle of equally short paths is split by barrier constraints. It must change only how the search splits, never
the optimum: checked against the brute-force optimum on small grids -- the random cases of test_solver_small.py and
crossings made for it (two agents in one layer, obstacles, other agents, every symmetry of the square) -- with every
configuration; and it must turn the instances it is for (agents crossing open areas) from slow into quick. The
split's soundness itself is checked against enumerated paths in tests/cpp/test_rectangle.cpp."""

from __future__ import annotations

import random
import shutil
import subprocess
from collections import deque
from pathlib import Path

import pytest

import mlcbs
import mlcbs.configs
from brute_force import optimal_sum_of_costs
from conftest import solve_optimal, solve_stopped
from test_oracles import CASES as PAPER_CASES, NODE_LIMIT as PAPER_NODE_LIMIT, paper_instance
from test_solver_small import CASES, PAPER_TOP_WEIGHTS, UNSOLVABLE_NODE_LIMIT, brute_force_case

FIXTURES = Path(__file__).resolve().parent / "fixtures" / "rectangle"

CONFIGS = {f"{name}+R": {**options, "rectangle": True} for name, options in mlcbs.configs.CONFIGS.items()}
CONFIGS.update({"CBSH2-WDG+T+R": dict(heuristic="wdg", target=True, rectangle=True),
                "CBSH2-WDG+R+o1": dict(heuristic="wdg", selector="o1", rectangle=True),
                "CBSH2-WDG+R+o2": dict(heuristic="wdg", selector="o2", rectangle=True),
                "CBSH2-WDG+R+ML": dict(heuristic="wdg", selector="linear", linear_weights=PAPER_TOP_WEIGHTS,
                                           rectangle=True)})
# Node limits: 3x to 5x the most any case needs with rectangle reasoning, over the random cases of
# test_solver_small.py (the configurations run on them) and the crossings below (measured, in brackets: the random
# cases, then the crossings). On the random cases the reasoning changes nothing: their conflicts are few and small.
NODE_LIMITS = {
    "CBS+R": 3_500_000,           # [1,011,368] [44]
    "ICBS+R": 50_000,             # [14,117] [40]
    "CBSH-CG+R": 15_000,          # [-] [29]
    "CBSH-DG+R": 10_000,          # [-] [29]
    "CBSH2-WDG+R": 20_000,        # [5,767] [9]
    "CBSH2-WDG+T+R": 5_500,       # [1,550] [9]
    "CBSH2-WDG+R+o1": 25_000,     # [6,996] [9]
    "CBSH2-WDG+R+o2": 5_000,      # [-] [19]
    "CBSH2-WDG+R+ML": 7_000,  # [-] [11]
}


def grid_instance(rows, starts, goals):
    """The brute force's '#' walls are '@' in a map."""
    return mlcbs.Instance.from_agents(mlcbs.Grid.from_rows([r.replace("#", "@") for r in rows]), starts, goals)


def _reachable(rows, a, b):
    seen, todo = {a}, deque([a])
    while todo:
        x, y = todo.popleft()
        for nxt in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
            if (0 <= nxt[1] < len(rows) and 0 <= nxt[0] < len(rows[0]) and rows[nxt[1]][nxt[0]] == "."
                    and nxt not in seen):
                seen.add(nxt)
                todo.append(nxt)
    return b in seen


def crossing_case(seed: int):
    """A grid of 4x4 to 8x8 with 0-20% obstacles and a crossing: a1 from the left side towards the lower right, a2
    from the top side towards the lower right, both in one layer (at (x, y) at time x + y - r on a shortest path),
    so that every pair of their shortest paths may collide in a rectangle; with 0-2 other agents, in one of the 8
    symmetries of the square (so every frame and both agent orders occur). Returns (rows, starts, goals)."""
    rng = random.Random(seed)
    w, h = rng.randint(4, 8), rng.randint(4, 8)
    density = rng.choice([0.0, 0.0, 0.1, 0.2])
    while True:
        rows = [["." if rng.random() >= density else "#" for _ in range(w)] for _ in range(h)]
        r = rng.randint(0, min(w, h) - 3)
        s1, s2 = (0, r), (r, 0)
        g1 = (rng.randint(r + 1, w - 1), rng.randint(r, h - 1))
        g2 = (rng.randint(r, min(g1[0], w - 1)), rng.randint(max(g1[1], r + 1), h - 1))
        agents = [(s1, g1), (s2, g2)]
        for _ in range(rng.choice([0, 1, 1, 2, 2])):
            agents.append(((rng.randrange(w), rng.randrange(h)), (rng.randrange(w), rng.randrange(h))))
        starts, goals = [a[0] for a in agents], [a[1] for a in agents]
        if len(set(starts)) < len(starts) or len(set(goals)) < len(goals) or s1 == g1 or s2 == g2:
            continue
        for x, y in starts + goals:
            rows[y][x] = "."
        if all(_reachable(rows, s, g) for s, g in zip(starts, goals)):
            break
    flip_x, flip_y, transpose = rng.random() < 0.5, rng.random() < 0.5, rng.random() < 0.5

    def move(p):
        x, y = p
        x, y = (w - 1 - x if flip_x else x), (h - 1 - y if flip_y else y)
        return (y, x) if transpose else (x, y)

    out = [["#"] * (h if transpose else w) for _ in range(w if transpose else h)]
    for y in range(h):
        for x in range(w):
            X, Y = move((x, y))
            out[Y][X] = rows[y][x]
    order = list(range(len(starts)))[::-1 if rng.random() < 0.5 else 1]
    return ["".join(row) for row in out], [move(starts[i]) for i in order], [move(goals[i]) for i in order]


CROSSINGS = list(range(200))


@pytest.fixture(scope="module")
def optimum_cache():
    return {}


def check_against_brute_force(rows, inst, config, key, optimum_cache):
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
@pytest.mark.parametrize("seed", CROSSINGS)
def test_crossings_cost_the_brute_force_optimum_with_rectangle_reasoning(seed, config, optimum_cache):
    rows, starts, goals = crossing_case(seed)
    check_against_brute_force(rows, grid_instance(rows, starts, goals), config, ("crossing", seed), optimum_cache)


@pytest.mark.parametrize("config", ["CBS+R", "ICBS+R", "CBSH2-WDG+R", "CBSH2-WDG+T+R", "CBSH2-WDG+R+o1"])
@pytest.mark.parametrize("kind,seed", CASES)
def test_random_cases_cost_the_brute_force_optimum_with_rectangle_reasoning(kind, seed, config, optimum_cache):
    rows, inst = brute_force_case(kind, seed)
    check_against_brute_force(rows, inst, config, (kind, seed), optimum_cache)


def test_the_crossings_exercise_rectangle_reasoning():
    # The crossings are meant for the reasoning: on many of them it must change the search (fewer CT nodes), and on
    # none may it need more than a few nodes more than without it.
    fewer = more = 0
    for seed in CROSSINGS:
        rows, starts, goals = crossing_case(seed)
        inst = grid_instance(rows, starts, goals)
        off = mlcbs.solve(inst, config=mlcbs.PAPER_BASELINE, node_limit=NODE_LIMITS["CBSH2-WDG+R"], time_limit=60)
        on = mlcbs.solve(inst, config=mlcbs.PAPER_BASELINE, node_limit=NODE_LIMITS["CBSH2-WDG+R"], time_limit=60, rectangle=True)
        if off.status == on.status == "optimal":
            assert off.cost == on.cost
            fewer += on.stats["hl_expanded"] < off.stats["hl_expanded"]
            more += on.stats["hl_expanded"] > off.stats["hl_expanded"]
    assert fewer >= 30 and fewer > 3 * more, (fewer, more)  # measured: 34 and 5


def test_the_configurations_name_rectangle_reasoning():
    assert set(NODE_LIMITS) == set(CONFIGS)
    inst = grid_instance(["..."], [(0, 0)], [(2, 0)])
    for name, options in CONFIGS.items():
        assert mlcbs.solve(inst, config=mlcbs.PAPER_BASELINE, **options).solver == name
    assert mlcbs.solve(inst, config=mlcbs.PAPER_BASELINE).solver == "CBSH2-WDG"
    assert mlcbs.solve(inst).solver == mlcbs.DEFAULT_CONFIGURATION  # the default of every door


def test_rectangle_reasoning_turns_a_crossing_of_an_open_area_into_one_split():
    # Two agents cross an empty 48 x 48 area in one layer: every pair of their shortest paths collides somewhere in
    # a 43 x 43 rectangle. Vertex splits move the collision one cell at a time: CBSH2-WDG expands 43 CT nodes (0.7 s
    # on a shared 2-core machine). One rectangle split (cardinal) settles it: the root is the only expansion.
    m = FIXTURES / "empty-48-48.map"
    inst = mlcbs.Instance.load(str(m), str(FIXTURES / "empty-48-48-crossing.scen"), 2)
    off = solve_optimal(inst, 1_000)
    on = solve_optimal(inst, 10, rectangle=True)
    assert off.cost == on.cost == 2 * 88 + 1
    assert off.stats["hl_expanded"] >= 40 and on.stats["hl_expanded"] == 1 and on.solver == "CBSH2-WDG+R"
    for heuristic in ("none", "cg", "dg"):  # the split alone, without WDG's help, is as quick
        assert solve_optimal(inst, 10, heuristic=heuristic, rectangle=True).cost == on.cost
    solve_stopped(inst, 10_000, heuristic="none")  # ICBS without it: hopeless


def test_rectangle_reasoning_turns_many_crossings_from_a_large_ct_into_a_small_one():
    # 14 agents in an empty 16 x 16 grid (random starts and goals, reduced to the agents that keep CBSH2 busy): many
    # crossing pairs, whose symmetric collisions make WDG's bound too weak. CBSH2-WDG expands 1,152 CT nodes,
    # with target reasoning 64; with rectangle reasoning 30 (with both, 23; without WDG, 62 against 4,595).
    inst = mlcbs.Instance.load(str(FIXTURES / "empty-16-16.map"), str(FIXTURES / "empty-16-16-crossings.scen"), 14)
    solve_stopped(inst, 1_000)
    solve_stopped(inst, 1_000, heuristic="none")
    on = solve_optimal(inst, 40, rectangle=True)
    assert on.cost == solve_optimal(inst, 2_000).cost == 175
    assert solve_optimal(inst, 40, rectangle=True, target=True).cost == 175
    assert solve_optimal(inst, 80, rectangle=True, heuristic="none").cost == 175


def test_same_seed_same_search_with_rectangle_reasoning(maps):
    inst = mlcbs.Instance.load(str(maps / "random-32-32-20.map"), str(maps / "random-32-32-20-random-1.scen"), 30)
    for options in ({}, {"selector": "o1"}, {"selector": "random", "seed": 3}, {"target": True}):
        a = solve_optimal(inst, 1_000, rectangle=True, **options)
        b = solve_optimal(inst, 1_000, rectangle=True, **options)
        assert a.paths == b.paths and a.stats["hl_expanded"] == b.stats["hl_expanded"]
        assert a.stats["ll_expanded"] == b.stats["ll_expanded"]
        assert a.cost == solve_optimal(inst, 1_000, **options).cost


def test_recording_with_rectangle_reasoning_writes_the_same_schema(tmp_path):
    # The lookahead builds each conflict's children with its barrier constraints (the search's own split).
    inst = mlcbs.Instance.load(str(FIXTURES / "empty-16-16.map"), str(FIXTURES / "empty-16-16-crossings.scen"), 14)
    svm, side = tmp_path / "r.svmrank", tmp_path / "r.csv"
    with mlcbs.DatasetWriter(str(svm), str(side), "r") as writer:
        r = solve_optimal(inst, 100, selector="o1", recorder=writer, rectangle=True, threads=2)
    assert writer.nodes_written > 0 and r.solver == "CBSH2-WDG+R+o1" and r.cost == 175
    lines = svm.read_text().splitlines()
    n = len(mlcbs.feature_names())
    assert all([p.split(":")[0] for p in line.split()[2:]] == [str(i) for i in range(1, n + 1)] for line in lines)
    # (Here 70-72 come out 0 after the per-node normalisation, which zeroes a column constant over a node;
    # tests/test_feature_schema.py checks them on an instance where rectangle conflicts sit beside others.)


def test_the_executable_takes_rectangle(tmp_path):
    exe = shutil.which("mlcbs")  # as the other executable tests: the one `pip install .` put on PATH
    assert exe is not None, "the mlcbs executable is not on PATH (pip install .)"
    base = ["-m", str(FIXTURES / "empty-48-48.map"), "-a", str(FIXTURES / "empty-48-48-crossing.scen"), "-k", "2",
            "-t", "60", "--config", "CBSH2-WDG"]
    on = subprocess.run([exe, *base, "--rectangle", "1", "-o", str(tmp_path / "s.csv")], capture_output=True, text=True)
    both = subprocess.run([exe, *base, "--rectangle", "1", "--target", "1"], capture_output=True, text=True)
    off = subprocess.run([exe, *base, "--rectangle", "0"], capture_output=True, text=True)
    assert on.returncode == both.returncode == off.returncode == 0, on.stderr + both.stderr + off.stderr
    assert on.stdout.strip().endswith("solver=CBSH2-WDG+R") and off.stdout.strip().endswith("solver=CBSH2-WDG")
    assert both.stdout.strip().endswith("solver=CBSH2-WDG+T+R")
    field = lambda out, name: next(p.split("=")[1] for p in out.split() if p.startswith(name + "="))
    assert field(on.stdout, "cost") == field(off.stdout, "cost") == "177"
    assert field(on.stdout, "hl_expanded") == "1" and int(field(off.stdout, "hl_expanded")) >= 40
    assert ",CBSH2-WDG+R," in (tmp_path / "s.csv").read_text()
    bad = subprocess.run([exe, *base, "--rectangle", "2"], capture_output=True, text=True)
    assert bad.returncode == 2 and "option --rectangle: '2' is not 0 or 1" in bad.stderr
    assert "--rectangle" in subprocess.run([exe, "--help"], capture_output=True, text=True).stdout


def test_the_hydra_solver_configs_turn_it_on():
    from hydra import compose, initialize_config_dir

    from mlcbs.experiments import experiment as app
    with initialize_config_dir(config_dir=str(app.config_dir()), version_base=None):
        settings = app.settings_of(compose("config", overrides=["solver=cbsh2-r"]))
        assert settings.solver.name == "CBSH2-WDG+R" and app.solve_options(settings)["rectangle"] is True
        assert app.solve_options(settings)["rectangle"] is True and app.solve_options(settings)["target"] is False
        both = app.settings_of(compose("config", overrides=["solver=cbsh2-tr"]))
        assert both.solver.name == "CBSH2-WDG+T+R" and app.solve_options(both)["target"] is True
        assert app.solve_options(both)["rectangle"] is True
        plain = app.settings_of(compose("config", overrides=["solver=cbsh2"]))
        assert app.solve_options(plain)["rectangle"] is False


@pytest.mark.parametrize("v,i", [(v, i) for h, v, i in PAPER_CASES if h == "wdg"])
def test_paper_instances_have_the_same_optimum_with_rectangle_reasoning(v, i):
    # The 20x20 random maps of the paper (k = 18); the lookahead oracle builds its children with the barriers.
    inst = paper_instance(v, i)
    base = solve_optimal(inst, PAPER_NODE_LIMIT)
    for options in ({"selector": "o0"}, {"selector": "o1"}, {"target": True}):
        assert solve_optimal(inst, PAPER_NODE_LIMIT, rectangle=True, **options).cost == base.cost, options

"""Hand-checked tests for the brute-force reference solver (tests/brute_force.py).

Model reminder: vertex and swap conflicts are forbidden; following into a cell
vacated in the same step and rotating cycles are allowed; cost of an agent =
time of its final arrival at its goal; finished agents keep occupying goals.
"""
import itertools
import random

import pytest

from brute_force import optimal_sum_of_costs as solve


def test_no_agents():
    assert solve(["..."], [], []) == 0


def test_single_agent_is_bfs_distance_around_wall():
    # Manhattan distance 3, but the wall in column 2 forces going down to
    # row 2 and back up: 3 horizontal + 2 down + 2 up = 7.
    rows = ["..#.",
            "..#.",
            "...."]
    assert solve(rows, [(0, 0)], [(3, 0)]) == 7


def test_start_equals_goal_costs_zero():
    assert solve(["...", "..."], [(1, 1)], [(1, 1)]) == 0
    # ...also next to an agent whose shortest path does not need that cell.
    assert solve(["...", "..."], [(1, 1), (0, 0)], [(1, 1), (2, 0)]) == 2


def test_two_agents_open_3x3_no_interaction():
    # A walks the top row, B the bottom row: 2 + 2.
    assert solve(["...", "...", "..."], [(0, 0), (0, 2)], [(2, 0), (2, 2)]) == 4


def test_two_agents_crossing_center_vertex_conflict():
    # Both unique shortest paths go through the centre (1,1) at t=1, so one
    # agent must wait (or detour) one step: 2 + 3 = 5.
    rows = ["...", "...", "..."]
    assert solve(rows, [(0, 1), (1, 0)], [(2, 1), (1, 2)]) == 5


def test_swap_on_2x2_cycle():
    # Adjacent agents exchanging places: the direct swap is forbidden, so one
    # goes the long way round the 4-cycle (3) while the other follows (1) = 4.
    # 3 is impossible: a cost-2 agent would have to wait then step, but then
    # the other agent could not reach its (occupied) goal at t=1.
    assert solve(["..", ".."], [(0, 0), (1, 0)], [(1, 0), (0, 0)]) == 4


def test_corridor_swap_with_side_pocket():
    # Corridor y=1 from x=0..3, dead-end pocket at (1,0).
    # A: (0,1)->(3,1), B: (3,1)->(0,1); BFS lower bound 3 + 3 = 6.
    # Someone must use the pocket, which costs that agent 2 extra moves.
    # Best: A ducks into the pocket and B follows A's vacated cells:
    #   t : 0     1     2     3     4     5
    #   A : (0,1) (1,1) (1,0) (1,1) (2,1) (3,1)   cost 5
    #   B : (3,1) (2,1) (1,1) (0,1)               cost 3
    # Total 8.  (B using the pocket instead makes both wait: 5 + 5 = 10.)
    rows = ["#.##",
            "...."]
    assert solve(rows, [(0, 1), (3, 1)], [(3, 1), (0, 1)]) == 8


def test_corridor_swap_without_pocket_is_unsolvable():
    # On a path graph agents can never change their order.
    assert solve(["...."], [(0, 0), (3, 0)], [(3, 0), (0, 0)]) is None
    assert solve([".."], [(0, 0), (1, 0)], [(1, 0), (0, 0)]) is None


def test_four_agents_rotate_clockwise_on_2x2():
    # Each agent's goal is the next cell clockwise; all four move at t=1 as a
    # 4-cycle (no vertex conflict, no pairwise swap): 1 + 1 + 1 + 1 = 4.
    cw = [(0, 0), (1, 0), (1, 1), (0, 1)]
    goals = cw[1:] + cw[:1]
    assert solve(["..", ".."], cw, goals) == 4


def test_parked_agent_must_step_aside_and_return():
    # B starts on its goal (1,1), the only way through for A (0,1)->(3,1).
    # B ducks into the pocket at t=1 while A follows into (1,1); B returns at
    # t=2 as A moves on:
    #   t : 0     1     2     3
    #   A : (0,1) (1,1) (2,1) (3,1)   cost 3
    #   B : (1,1) (1,0) (1,1)         cost 2 (leaves at >=1, back at >=2)
    # Total 5 (the BFS lower bound would be 3 + 0).
    rows = ["#.##",
            "...."]
    assert solve(rows, [(0, 1), (1, 1)], [(3, 1), (1, 1)]) == 5


def test_parked_agent_blocking_corridor_is_unsolvable():
    # Same as above without the pocket: A and B would have to change order.
    assert solve(["...."], [(0, 0), (1, 0)], [(3, 0), (1, 0)]) is None


def test_goal_holding_agent_waits_for_other_to_pass():
    # A's goal (3,0) lies on B's only path (0,0)->(5,0); B is on (3,0) at t=3
    # at the earliest.  A could arrive at t=1 but would block B forever, so its
    # final arrival must be after B passes: A waits at (3,1), follows B into
    # (3,0) at t=4.  A = 4, B = 5, total 9 (BFS lower bound 1 + 5 = 6).
    rows = ["......",
            "###.##"]
    assert solve(rows, [(3, 1), (0, 0)], [(3, 0), (5, 0)]) == 9


def test_duplicate_starts_or_goals_unsolvable():
    assert solve(["..."], [(0, 0), (0, 0)], [(1, 0), (2, 0)]) is None
    assert solve(["..."], [(0, 0), (2, 0)], [(1, 0), (1, 0)]) is None


def test_unreachable_goal():
    assert solve([".#."], [(0, 0)], [(2, 0)]) is None


def test_blocked_start_raises():
    with pytest.raises(ValueError):
        solve([".#."], [(1, 0)], [(2, 0)])


def test_s_and_g_are_passable():
    assert solve(["S#G", "..."], [(0, 0)], [(2, 0)]) == 4


def test_max_states_exceeded_raises():
    rows = ["......"] * 6
    with pytest.raises(RuntimeError):
        solve(rows, [(0, 0), (5, 5), (0, 5), (5, 0)],
              [(5, 5), (0, 0), (5, 0), (0, 5)], max_states=5)


def _random_instance(rng, size=5, obstacle_p=0.2, agents=3):
    while True:
        rows = ["".join("#" if rng.random() < obstacle_p else "."
                        for _ in range(size)) for _ in range(size)]
        free = [(x, y) for y in range(size) for x in range(size)
                if rows[y][x] == "."]
        if len(free) >= 2 * agents:
            cells = rng.sample(free, 2 * agents)
            return rows, cells[:agents], cells[agents:]


def test_random_instances_consistency():
    # Self-consistency only: >= BFS lower bound, and invariant under
    # permuting the agents (the search order of agents must not matter).
    rng = random.Random(7)
    for _ in range(15):
        rows, starts, goals = _random_instance(rng)
        cost = solve(rows, starts, goals)
        for perm in itertools.islice(itertools.permutations(range(3)), 1, 3):
            assert solve(rows, [starts[i] for i in perm],
                         [goals[i] for i in perm]) == cost
        if cost is not None:
            lb = sum(solve(rows, [s], [g]) or 0 for s, g in zip(starts, goals))
            assert cost >= lb

"""Brute-force optimal sum-of-costs MAPF solver, used only as a test reference.

Model
-----
* Grid given as ``rows`` (one string per row); '.', 'G' and 'S' are passable,
  anything else is blocked.  Coordinates are ``(x, y)``: x = column, y = row,
  ``(0, 0)`` is the top-left cell.
* Time is discrete.  At every step each agent either waits or moves to a
  passable 4-neighbour.
* Forbidden: two agents on the same cell at the same time (vertex conflict) and
  two agents exchanging cells between t and t+1 (swap/edge conflict).
  Following (moving into a cell that is vacated in the same step) and rotating
  cycles of 3+ agents are allowed.
* An agent's cost is the time step at which it reaches its goal for the last
  time and stays there forever (0 if it starts there and never moves).  A
  finished agent keeps occupying its goal.  Objective: sum of costs.

Search
------
A* over joint states ``(positions, done_flags)``.  A non-done agent pays 1 per
time step (moving or waiting); a done agent is frozen on its goal and pays 0.
An agent standing on its goal may be declared done at zero cost; it is never
forced to, so plans where an agent reaches its goal, leaves and comes back are
covered.  Heuristic = sum of exact BFS distances of the non-done agents
(admissible and consistent).  The state space is finite, so exhausting it
proves that no solution exists.
"""
from __future__ import annotations

import heapq
from collections import deque

PASSABLE = frozenset(".GS")
STEPS = ((0, 0), (1, 0), (-1, 0), (0, 1), (0, -1))  # wait first


def _bfs(cells: set, src: tuple) -> dict:
    dist = {src: 0}
    queue = deque([src])
    while queue:
        x, y = cell = queue.popleft()
        for dx, dy in STEPS[1:]:
            nxt = (x + dx, y + dy)
            if nxt in cells and nxt not in dist:
                dist[nxt] = dist[cell] + 1
                queue.append(nxt)
    return dist


def _joint_moves(pos: tuple, done: tuple, nbrs: dict) -> list:
    """All conflict-free joint successors of ``pos``.

    Agents are assigned one at a time (a product with pruning): a candidate
    cell is dropped as soon as it collides (vertex) or swaps with an agent
    already assigned.
    """
    index = {p: j for j, p in enumerate(pos)}
    partial = [()]
    for i, here in enumerate(pos):
        options = (here,) if done[i] else nbrs[here]
        partial = [p + (c,) for p in partial for c in options
                   if c not in p  # vertex conflict
                   and not (index.get(c, i) < i and p[index[c]] == here)]  # swap
    return partial


def optimal_sum_of_costs(rows: list[str], starts: list[tuple[int, int]],
                         goals: list[tuple[int, int]],
                         max_states: int = 2_000_000) -> int | None:
    """Optimal sum of costs, or None if no conflict-free solution exists.

    Raises RuntimeError if more than ``max_states`` states are expanded and
    ValueError on malformed input (length mismatch, start/goal not passable).
    """
    cells = {(x, y) for y, row in enumerate(rows)
             for x, ch in enumerate(row) if ch in PASSABLE}
    starts = tuple(tuple(s) for s in starts)
    goals = tuple(tuple(g) for g in goals)
    if len(starts) != len(goals):
        raise ValueError("starts and goals differ in length")
    if any(c not in cells for c in starts + goals):
        raise ValueError("a start or goal is not a passable cell")
    n = len(starts)
    if len(set(starts)) < n or len(set(goals)) < n:
        return None  # collide at t=0, or two agents can never both finish
    dists = [_bfs(cells, g) for g in goals]
    if any(s not in d for s, d in zip(starts, dists)):
        return None  # some goal is unreachable
    nbrs = {(x, y): [(x + dx, y + dy) for dx, dy in STEPS
                     if (x + dx, y + dy) in cells] for x, y in cells}

    def h(pos, done):
        return sum(d[p] for d, p, f in zip(dists, pos, done) if not f)

    start = (starts, (False,) * n)
    best = {start: 0}
    heap = [(h(*start), 0, start)]  # (f, -g, state): ties prefer deeper g
    expanded = 0

    def push(state, g):
        if g < best.get(state, g + 1):
            best[state] = g
            heapq.heappush(heap, (g + h(*state), -g, state))

    while heap:
        _, neg_g, state = heapq.heappop(heap)
        g = -neg_g
        if g > best[state]:
            continue  # stale entry
        pos, done = state
        if all(done):
            return g
        expanded += 1
        if expanded > max_states:
            raise RuntimeError(f"brute force exceeded max_states={max_states}")
        for i in range(n):  # zero-cost: freeze an agent standing on its goal
            if not done[i] and pos[i] == goals[i]:
                push((pos, done[:i] + (True,) + done[i + 1:]), g)
        step_cost = g + done.count(False)
        for new in _joint_moves(pos, done, nbrs):
            if new != pos:  # all-wait is a useless self-loop
                push((new, done), step_cost)
    return None

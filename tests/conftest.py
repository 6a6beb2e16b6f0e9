"""Shared helpers: the repository's maps and a solve-and-validate helper used by every solver test."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

import mlcbs

REPO = Path(__file__).resolve().parent.parent
MAPS = REPO / "maps" / "movingai"
sys.path.insert(0, str(Path(__file__).resolve().parent))  # brute_force

# Tests bound the search by CT nodes expanded (node_limit), which is deterministic: the same inputs and seed
# give the same search on every machine. The wall-clock limit is only a safety net against a hang, far above
# what any test needs, so that no verdict depends on the speed of the machine.
SAFETY_TIME_LIMIT = 120.0


def solve_checked(instance: mlcbs.Instance, **options) -> mlcbs.SolveResult:
    """Solve; if solved, the independent validator must accept the paths at the reported cost. The options apply to
    the paper's baseline, CBSH2-WDG, unless they name another configuration (config=...): the solver tests vary one
    option at a time from it."""
    options.setdefault("config", mlcbs.PAPER_BASELINE)
    result = mlcbs.solve(instance, **options)
    if result.solved:
        assert mlcbs.validate(instance, result.paths) == result.cost
        assert result.lower_bound == result.cost
    else:
        assert result.paths == []
    return result


def solve_optimal(instance: mlcbs.Instance, node_limit: int, **options) -> mlcbs.SolveResult:
    """solve_checked within `node_limit` CT nodes (and the safety time limit); the search must finish with
    the optimum: any other status fails the test, it is never a skip or a pass."""
    result = solve_checked(instance, time_limit=SAFETY_TIME_LIMIT, node_limit=node_limit, **options)
    assert result.status == "optimal", (
        f"expected 'optimal' within {node_limit} CT nodes, got {result.status!r} after "
        f"{result.stats['hl_expanded']} nodes, {result.stats['runtime_s']:.2f} s (lower bound {result.lower_bound})")
    return result


def solve_stopped(instance: mlcbs.Instance, node_limit: int, **options) -> mlcbs.SolveResult:
    """solve_checked where the search is expected not to finish within `node_limit` CT nodes: it must stop
    with 'node_limit' after exactly that many expansions, claiming no solution."""
    result = solve_checked(instance, time_limit=SAFETY_TIME_LIMIT, node_limit=node_limit, **options)
    assert (result.status, result.stats["hl_expanded"]) == ("node_limit", node_limit), (
        f"expected 'node_limit' after {node_limit} CT nodes, got {result.status!r} after "
        f"{result.stats['hl_expanded']} nodes (cost {result.cost})")
    assert result.cost is None and result.paths == [] and result.lower_bound >= result.stats["root_cost"]
    return result


@pytest.fixture
def maps() -> Path:
    return MAPS

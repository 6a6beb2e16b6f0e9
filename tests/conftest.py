"""Shared helpers: the repository's maps and a solve-and-validate helper used by every solver test."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

import mlcbs

REPO = Path(__file__).resolve().parent.parent
MAPS = REPO / "maps" / "movingai"
sys.path.insert(0, str(Path(__file__).resolve().parent))  # brute_force


def solve_checked(instance: mlcbs.Instance, **options) -> mlcbs.SolveResult:
    """Solve; if solved, the independent validator must accept the paths at the reported cost."""
    result = mlcbs.solve(instance, **options)
    if result.solved:
        assert mlcbs.validate(instance, result.paths) == result.cost
        assert result.lower_bound == result.cost
    else:
        assert result.paths == []
    return result


@pytest.fixture
def maps() -> Path:
    return MAPS

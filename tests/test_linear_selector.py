"""The learned-ranker path: features computed in the search feed a linear selector."""

from __future__ import annotations

import pytest

import mlcbs
from conftest import solve_optimal

# CT nodes a solve may expand here; the most any of these needs is 848 (random-32-32-20 scenario 1, k = 40).
NODE_LIMIT = 5_000


def weights(**by_name) -> list[float]:
    names = mlcbs.feature_names()
    w = [0.0] * len(names)
    for name, value in by_name.items():
        w[names.index(name)] = value
    return w


def test_feature_names_follow_the_paper_indices():
    names = mlcbs.feature_names()
    assert len(names) == 72 == len(set(names)) and mlcbs.FEATURE_SCHEMA_VERSION == 2
    assert names[0] == "is_edge" and names[2] == "is_cardinal" and names[66] == "dependency_weight"
    # Schema 2 adds the symmetry-reasoning features after the paper's 67 (schema 1 is its prefix).
    assert names[67:] == ["is_target_reasoning", "is_corridor", "is_rectangle", "corridor_length", "rectangle_area"]


@pytest.mark.parametrize("scen,k", [(1, 40), (2, 35)])
def test_cardinality_weights_reproduce_o0_exactly(scen, k, maps):
    # Cardinal scores 1, semi-cardinal 0.5, non-cardinal 0: the linear order is O0's class order, and the
    # remaining ties go by O0's key and the same generator, so the whole search must be identical.
    inst = mlcbs.Instance.load(str(maps / "random-32-32-20.map"), str(maps / f"random-32-32-20-random-{scen}.scen"), k)
    o0 = solve_optimal(inst, NODE_LIMIT)
    lin = solve_optimal(inst, NODE_LIMIT, selector="linear", linear_weights=weights(is_cardinal=1.0, is_semi_cardinal=0.5))
    assert lin.solver == "CBSH2-WDG+ML"
    assert (lin.cost, lin.paths) == (o0.cost, o0.paths)
    for key in ("hl_expanded", "hl_generated", "ll_calls", "bypasses"):
        assert lin.stats[key] == o0.stats[key], key


def test_a_different_ranking_changes_the_search_but_not_the_optimum(maps):
    inst = mlcbs.Instance.load(str(maps / "room-32-32-4.map"), str(maps / "room-32-32-4-random-1.scen"), 20)
    o0 = solve_optimal(inst, NODE_LIMIT)
    late = solve_optimal(inst, NODE_LIMIT, selector="linear", linear_weights=weights(t=1.0))  # latest first
    assert late.cost == o0.cost
    assert late.stats["hl_expanded"] != o0.stats["hl_expanded"]


@pytest.mark.parametrize("bad", [[], [1.0] * 67, [1.0] * 73])
def test_weights_of_the_wrong_size_are_refused(bad, maps):
    inst = mlcbs.Instance.load(str(maps / "empty-16-16.map"), str(maps / "empty-16-16-random-1.scen"), 4)
    with pytest.raises(ValueError, match="72 weights" if bad else "needs weights"):
        mlcbs.solve(inst, selector="linear", linear_weights=bad)


def test_o0_at_nodes_with_cardinal_conflicts_is_an_explicit_option(maps):
    # The authors' solver used O0 whenever a node had two or more cardinal conflicts; here it is opt-in.
    inst = mlcbs.Instance.load(str(maps / "room-32-32-4.map"), str(maps / "room-32-32-4-random-1.scen"), 20)
    latest = weights(t=1.0)
    plain = solve_optimal(inst, NODE_LIMIT, selector="linear", linear_weights=latest)
    mixed = solve_optimal(inst, NODE_LIMIT, selector="linear", linear_weights=latest, o0_when_cardinals=True)
    assert mixed.cost == plain.cost
    assert mixed.solver == "CBSH2-WDG+ML+o0cardinals" and plain.solver == "CBSH2-WDG+ML"
    assert mixed.stats["hl_expanded"] != plain.stats["hl_expanded"]

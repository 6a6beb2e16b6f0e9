"""The lookahead oracles change only which conflict is split, never the optimum: checked on the paper's
20x20 random maps (k = 18), where the oracles' early child evaluation meets bypass often."""

from __future__ import annotations

import pytest

import mlcbs
from conftest import REPO, solve_optimal

PAPER_MAPS = REPO / "maps" / "paper"
# (map version, test scenario) per heuristic. Every selector must finish each case within NODE_LIMIT CT
# nodes. Measured (CT nodes expanded, the largest of o0, o1, o2, o1o2): CG at most 5,012 (v3 test6, O0),
# WDG at most 529 (v2 test1, O0). Left out, because some selector needs far more than a unit test affords:
# v5 test4 (O0 and O1 unfinished after 60 s with either heuristic; replaced by v5 test8), and with CG
# v2 test1 (O0: 15,889 nodes, 17 s) and v3 test1 (O0: 54,802 nodes; O1: 23,319 nodes, 14 s), replaced by
# v2 test5 and v3 test6.
SCENARIOS = {
    "cg": [(1, 1), (1, 2), (1, 3), (1, 4), (2, 2), (2, 3), (2, 4), (2, 5), (3, 2), (3, 3), (3, 4), (3, 6),
           (4, 1), (4, 2), (4, 3), (4, 4), (5, 1), (5, 2), (5, 3), (5, 8)],
    "wdg": [(1, 1), (1, 2), (1, 3), (1, 4), (2, 1), (2, 2), (2, 3), (2, 4), (3, 1), (3, 2), (3, 3), (3, 4),
            (4, 1), (4, 2), (4, 3), (4, 4), (5, 1), (5, 2), (5, 3), (5, 8)],
}
NODE_LIMIT = 25_000
CASES = [(h, v, i) for h, scenarios in SCENARIOS.items() for v, i in scenarios]


def paper_instance(v: int, i: int) -> mlcbs.Instance:
    return mlcbs.Instance.load(str(PAPER_MAPS / f"random-20-20-25-v{v}.map"),
                               str(PAPER_MAPS / f"random-20-20-25-v{v}-test{i}.scen"), 18)


@pytest.mark.parametrize("heuristic,v,i", CASES)
def test_oracles_find_the_same_optimum_as_o0(heuristic, v, i):
    inst = paper_instance(v, i)
    base = solve_optimal(inst, NODE_LIMIT, heuristic=heuristic)
    for selector in ("o1", "o2", "o1o2"):
        r = solve_optimal(inst, NODE_LIMIT, heuristic=heuristic, selector=selector)
        assert r.cost == base.cost, selector


def test_bypass_after_a_lookahead_reclassifies_the_adopted_agents_conflicts():
    # Regression: the child a bypass adopts was classified under its extra constraint; keeping those labels
    # made cardinal conflicts out of non-cardinal ones and CG/WDG overestimated (cost 262 instead of 261).
    # Each heuristic finishes in 26 CT nodes.
    inst = paper_instance(5, 2)
    for heuristic in ("cg", "dg", "wdg"):
        r = solve_optimal(inst, 1_000, heuristic=heuristic, selector="o1")
        assert r.cost == 261, heuristic
        assert r.stats["bypasses"] > 0

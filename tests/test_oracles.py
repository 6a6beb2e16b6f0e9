"""The lookahead oracles change only which conflict is split, never the optimum: checked on the paper's
20x20 random maps (k = 18), where the oracles' early child evaluation meets bypass often."""

from __future__ import annotations

import pytest

import mlcbs
from conftest import REPO, solve_checked

PAPER_MAPS = REPO / "maps" / "paper"
INSTANCES = [(v, i) for v in range(1, 6) for i in range(1, 5)]


@pytest.mark.parametrize("heuristic", ["cg", "wdg"])
@pytest.mark.parametrize("v,i", INSTANCES)
def test_oracles_find_the_same_optimum_as_o0(v, i, heuristic):
    inst = mlcbs.Instance.load(str(PAPER_MAPS / f"random-20-20-25-v{v}.map"),
                               str(PAPER_MAPS / f"random-20-20-25-v{v}-test{i}.scen"), 18)
    base = solve_checked(inst, time_limit=5, heuristic=heuristic)
    if not base.solved:
        pytest.skip("O0 needs more than 5 s")
    for selector in ("o1", "o2", "o1o2"):
        r = solve_checked(inst, time_limit=10, heuristic=heuristic, selector=selector)
        if r.solved:
            assert r.cost == base.cost, selector
        else:
            assert r.lower_bound <= base.cost


def test_bypass_after_a_lookahead_reclassifies_the_adopted_agents_conflicts():
    # Regression: the child a bypass adopts was classified under its extra constraint; keeping those labels
    # made cardinal conflicts out of non-cardinal ones and CG/WDG overestimated (cost 262 instead of 261).
    inst = mlcbs.Instance.load(str(PAPER_MAPS / "random-20-20-25-v5.map"),
                               str(PAPER_MAPS / "random-20-20-25-v5-test2.scen"), 18)
    for heuristic in ("cg", "dg", "wdg"):
        r = solve_checked(inst, time_limit=20, heuristic=heuristic, selector="o1")
        assert (r.status, r.cost) == ("optimal", 261), heuristic
        assert r.stats["bypasses"] > 0

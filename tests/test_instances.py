"""Instances: loading the first k rows, writing .scen files back, and never overwriting a file."""

from __future__ import annotations

import pytest

import mlcbs


def test_first_k_rows_are_the_agents(maps):
    grid = mlcbs.Grid.load(str(maps / "random-32-32-20.map"))
    inst = mlcbs.Instance.from_scen(grid, str(maps / "random-32-32-20-random-1.scen"), 3)
    # the first rows of random-32-32-20-random-1.scen: (5,16)->(31,24), (21,29)->(24,22), (27,1)->(28,23)
    assert inst.starts == [(5, 16), (21, 29), (27, 1)]
    assert inst.goals == [(31, 24), (24, 22), (28, 23)]


def test_written_scen_reloads_to_the_same_agents_and_is_never_overwritten(tmp_path, maps):
    grid = mlcbs.Grid.load(str(maps / "room-32-32-4.map"))
    inst = mlcbs.Instance.random(grid, 25, seed=4)
    path = tmp_path / "mine.scen"
    inst.write_scen(str(path), "room-32-32-4.map")
    again = mlcbs.Instance.from_scen(grid, str(path), 25)
    assert again.starts == inst.starts and again.goals == inst.goals
    row = path.read_text().splitlines()[1].split("\t")
    assert row[1:4] == ["room-32-32-4.map", "32", "32"]
    assert int(row[8]) == grid.distance(inst.starts[0], inst.goals[0])  # a 4-connected length
    before = path.read_bytes()
    with pytest.raises(ValueError, match="refusing to overwrite it"):
        inst.write_scen(str(path), "room-32-32-4.map")
    assert path.read_bytes() == before

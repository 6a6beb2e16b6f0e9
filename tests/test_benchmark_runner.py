"""The benchmark runner appends rows as runs finish and resumes without redoing finished runs."""

from __future__ import annotations

import shutil

import numpy as np
import pandas as pd

import mlcbs
from conftest import REPO, SAFETY_TIME_LIMIT
from benchmarks import builds, learned, safe_intervals, shortlist_cost
from mlcbs.experiments.report import commonly_solved_table, cost_disagreements, node_ratio
from mlcbs.runs import Job, run_jobs
from mlcbs.configs import CONFIGS
from mlcbs.learning.ranker import save_model


def jobs(maps, scens, configs):
    m = str(maps / "empty-16-16.map")
    # At most 1 CT node each (ICBS and CBSH2-WDG, scenarios 1-3): a node limit decides, not the machine's speed.
    options = {"time_limit": SAFETY_TIME_LIMIT, "node_limit": 1_000}
    return [Job(m, str(maps / f"empty-16-16-random-{i}.scen"), 8, c, {**CONFIGS[c], **options})
            for c in configs for i in scens]


def test_rows_are_appended_and_a_rerun_resumes(tmp_path, maps):
    out = tmp_path / "runs.csv"
    first = list(run_jobs(jobs(maps, [1, 2], ["ICBS"]), out))
    assert len(first) == 2
    again = list(run_jobs(jobs(maps, [1, 2, 3], ["ICBS", "CBSH2-WDG"]), out))
    assert len(again) == 4  # only the runs not yet in the file
    df = pd.read_csv(out)
    assert len(df) == 6 and df["status"].eq("optimal").all()
    assert set(df.columns) >= {"map", "scen", "k", "solver", "status", "cost", "hl_expanded", "runtime_s"}
    # both configurations are optimal, so they agree on every cost
    assert cost_disagreements(df).empty
    wrong = df.copy()
    wrong.loc[0, "cost"] += 1
    assert len(cost_disagreements(wrong)) == 1
    table = commonly_solved_table(df, ["ICBS", "CBSH2-WDG"])
    assert "empty-16-16.map  k=8  (3 instances, 3 solved by all)" in table
    ratio, n = node_ratio(df, "ICBS", "CBSH2-WDG")
    icbs, wdg = (df[df["solver"] == c]["hl_expanded"].sum() for c in ("ICBS", "CBSH2-WDG"))
    assert n == 3 and ratio == icbs / max(1, wdg)


def test_a_csv_with_other_columns_is_refused_and_kept(tmp_path, maps):
    out = tmp_path / "old.csv"
    out.write_text("map,scen,k,solver,cost\nx.map,x.scen,8,ICBS,3\n")
    before = out.read_text()
    try:
        list(run_jobs(jobs(maps, [1], ["ICBS"]), out))
    except ValueError as e:
        assert str(out) in str(e) and "columns" in str(e)
    else:
        raise AssertionError("a CSV with foreign columns was appended to")
    assert out.read_text() == before


def test_learned_benchmark_on_random_instances(tmp_path, capsys):
    weights = np.zeros(len(mlcbs.feature_names()))
    weights[mlcbs.feature_names().index("is_cardinal")] = 1.0
    save_model(tmp_path / "cardinal.json", weights, {}, {})
    args = [str(tmp_path / "cardinal.json"), str(REPO / "maps" / "paper" / "random-20-20-25-v1.map"), "--k", "10",
            "--seeds", "1-3", "--time-limit", str(SAFETY_TIME_LIMIT), "--csv", str(tmp_path / "runs.csv"),
            "--workers", "1"]  # the command takes a time limit only; these instances need 1 CT node each
    assert learned.main(args) == 0
    out = capsys.readouterr().out
    assert "(3 instances, 3 solved by all)" in out and "PAR10 ML:cardinal" in out
    df = pd.read_csv(tmp_path / "runs.csv")
    assert set(df["scen"]) == {"random:1", "random:2", "random:3"} and len(df) == 6
    assert df["status"].eq("optimal").all()


def test_shortlist_cost_benchmark_prints_a_ratio_per_seed(capsys):
    # 20 CT nodes of game at k = 30 on two validation seeds: a node limit decides, not the machine's speed.
    args = ["--map", str(REPO / "maps" / "paper" / "lak503d.map"), "--k", "30", "--seeds", "2001-2002",
            "--nodes", "20"]
    assert shortlist_cost.main(args) == 0
    lines = capsys.readouterr().out.splitlines()
    rows = [line.split() for line in lines if line.split() and line.split()[0] in ("2001", "2002")]
    assert len(rows) == 2 and all(float(r[1]) > 0 and float(r[2]) > 0 and float(r[3]) > 0 for r in rows)
    assert lines[-1].startswith("geometric mean time ratio per CT node: ")


def test_safe_intervals_benchmark_compares_the_two_low_levels(capsys):
    # Two quick instances of a 32x32 random map under O0; both searches must solve them at the same cost.
    args = ["--map", str(REPO / "maps" / "movingai" / "random-32-32-20.map"), "--k", "20", "--seeds", "1-2",
            "--model", "none", "--time-limit", str(SAFETY_TIME_LIMIT)]
    assert safe_intervals.main(args) == 0
    lines = capsys.readouterr().out.splitlines()
    rows = [line.split() for line in lines if line.split() and line.split()[0] in ("1", "2")]
    assert len(rows) == 2 and all(r[1] == r[4] == "opt" for r in rows)
    assert lines[-1].startswith("geometric mean runtime ratio where both solve: ") and "(2 instances)" in lines[-1]


def test_builds_benchmark_times_two_builds_and_flags_a_different_search(tmp_path, capsys):
    exe = shutil.which("mlcbs")
    assert exe is not None, "`pip install .` puts the executable on PATH"
    args = ["--map", str(REPO / "maps" / "paper" / "lak503d.map"), "--k", "30", "--seeds", "2001",
            "--nodes", "30", "--shortlist-nodes", "10", "--old", exe]
    assert builds.main(args + ["--new", exe]) == 0
    out = capsys.readouterr().out
    assert "CBSH2-WDG: new / old geometric mean" in out and "ML-S shortlist 5: new / old" in out
    assert "DIFFERENT SEARCH" not in out
    # A "build" that searches differently (no bypass: 19 CT nodes instead of 13) must be flagged and fail.
    other = tmp_path / "mlcbs-nobypass"
    other.write_text(f'#!/bin/sh\nexec "{exe}" "$@" --bypass 0\n')
    other.chmod(0o755)
    assert builds.main(args + ["--new", str(other)]) == 1
    assert "DIFFERENT SEARCH" in capsys.readouterr().out

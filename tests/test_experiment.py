"""The Hydra experiment app: a real multirun from the repository's conf/, resumable, with clear errors."""

from __future__ import annotations

import subprocess
import sys

import pandas as pd

from conftest import REPO


def experiment(*overrides, tmp_path):
    return subprocess.run([sys.executable, "-m", "mlcbs.experiment", *overrides,
                           f"hydra.sweep.dir={tmp_path / 'multirun'}", f"hydra.run.dir={tmp_path / 'run'}"],
                          cwd=REPO, capture_output=True, text=True)


def test_a_multirun_sweep_writes_one_row_per_run_and_resumes(tmp_path):
    results = tmp_path / "runs.csv"
    sweep = ["--multirun", "map=random-20-20-25-v1,empty-16-16", "solver=cbsh2,icbs,ml", "k=8,12", "scen=1,2",
             f"results={results}"]
    done = experiment(*sweep, tmp_path=tmp_path)
    assert done.returncode == 0, done.stderr[-3000:]
    df = pd.read_csv(results)
    assert len(df) == 24 and df["status"].eq("optimal").all()
    assert set(df["solver"]) == {"CBSH2-WDG", "ICBS", "ML"}
    assert df.groupby(["map", "scen", "k"])["cost"].nunique().eq(1).all()  # every solver finds the optimum
    again = experiment(*sweep, tmp_path=tmp_path)
    assert again.returncode == 0 and again.stdout.count("already in") == 24
    assert len(pd.read_csv(results)) == 24


def test_seeded_random_instances_and_errors(tmp_path):
    results = tmp_path / "runs.csv"
    done = experiment("map=warehouse-31x79", "instance_seed=3", "k=10", f"results={results}", tmp_path=tmp_path)
    assert done.returncode == 0, done.stderr[-3000:]
    assert pd.read_csv(results)["scen"].tolist() == ["random:3"]
    no_scen = experiment("map=warehouse-31x79", "k=10", f"results={results}", tmp_path=tmp_path)
    assert no_scen.returncode != 0 and "set instance_seed" in no_scen.stderr
    bad_model = experiment("solver=ml", "solver.model=nowhere.json", f"results={results}", tmp_path=tmp_path)
    assert bad_model.returncode != 0 and "nowhere.json" in bad_model.stderr

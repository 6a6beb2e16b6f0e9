"""The Hydra experiment app: real multiruns over the installed (or source-tree) conf/, exact resume by the job's
full configuration, structured-config checks before anything runs, configs found from any directory."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pandas as pd
import pytest

import mlcbs
from conftest import REPO
from mlcbs import runs
from mlcbs.runs import Job


def experiment(*overrides, tmp_path, cwd=REPO, env=None):
    return subprocess.run([sys.executable, "-m", "mlcbs.experiments.experiment", *overrides,
                           f"hydra.sweep.dir={tmp_path / 'multirun'}", f"hydra.run.dir={tmp_path / 'run'}"],
                          cwd=cwd, capture_output=True, text=True, env=env)


def test_a_multirun_sweep_writes_one_row_per_run_and_resumes(tmp_path):
    results = tmp_path / "runs.csv"
    sweep = ["--multirun", "map=random-20-20-25-v1,empty-16-16", "solver=cbsh2,icbs,ml", "k=8,12", "scen=1,2",
             f"results={results}"]
    done = experiment(*sweep, tmp_path=tmp_path)
    assert done.returncode == 0, done.stderr[-3000:]
    df = pd.read_csv(results)
    assert len(df) == 24 and df["status"].eq("optimal").all()
    assert set(df["solver"]) == {"CBSH2-WDG", "ICBS", "ML"}
    assert df["job_key"].is_unique
    assert df.groupby(["map", "scen", "k"])["cost"].nunique().eq(1).all()  # every solver finds the optimum
    assert df["model"].notna().sum() == 8 and df[df["solver"] == "ML"]["model_sha256"].str.len().eq(64).all()
    again = experiment(*sweep, tmp_path=tmp_path)
    assert again.returncode == 0, again.stderr[-3000:]
    assert "24 jobs, checked in" in again.stdout and "24 already done, 0 to run" in again.stdout
    assert len(pd.read_csv(results)) == 24
    # a single run of a done job is skipped by the job itself
    one = experiment("map=empty-16-16", "solver=icbs", "k=8", "scen=2", f"results={results}", tmp_path=tmp_path)
    assert one.returncode == 0 and "already in" in one.stdout + one.stderr
    assert len(pd.read_csv(results)) == 24


def test_two_runs_that_differ_only_in_a_solver_option_are_both_run_and_kept(tmp_path):
    results = tmp_path / "runs.csv"
    sweep = ["-m", "map=random-20-20-25-v1", "solver=cbsh2", "solver.selector=o0,o1", "k=10", "scen=1",
             f"results={results}"]
    done = experiment(*sweep, tmp_path=tmp_path)
    assert done.returncode == 0, done.stderr[-3000:]
    df = pd.read_csv(results)
    assert len(df) == 2 and set(df["solver"]) == {"CBSH2-WDG", "CBSH2-WDG+o1"} and df["job_key"].nunique() == 2
    assert sorted(json.loads(j)["options"]["selector"] for j in df["job"]) == ["o0", "o1"]
    assert df["cost"].nunique() == 1
    # one more option (the pair budget) is a third run; the rerun of the first two is not
    more = experiment(*sweep[:-2], "solver.selector=o0", "solver.pair_node_budget=4", "k=10", "scen=1",
                      f"results={results}", tmp_path=tmp_path)
    assert more.returncode == 0, more.stderr[-3000:]
    assert len(pd.read_csv(results)) == 3
    again = experiment(*sweep, tmp_path=tmp_path)
    assert again.returncode == 0 and "2 already done, 0 to run" in again.stdout
    # the report tells the configurations apart: O1 by its name, the two pair budgets by their option
    from mlcbs.experiments import report
    df = report.load([results])
    assert sorted(df["label"]) == ["CBSH2-WDG+o1", "CBSH2-WDG[pair_node_budget=16]", "CBSH2-WDG[pair_node_budget=4]"]


def test_seeded_random_instances_and_errors(tmp_path):
    results = tmp_path / "runs.csv"
    done = experiment("map=warehouse-31x79", "instance_seed=3", "k=10", f"results={results}", tmp_path=tmp_path)
    assert done.returncode == 0, done.stderr[-3000:]
    assert pd.read_csv(results)["scen"].tolist() == ["random:3"]
    protocol_set = experiment("map=warehouse-31x79", "instance=2", "k=10", f"results={results}", tmp_path=tmp_path)
    assert protocol_set.returncode == 0, protocol_set.stderr[-3000:]
    assert pd.read_csv(results)["scen"].tolist() == ["random:3", "random:3003"]  # evaluation seeds 3001, 3002, 3003
    no_scen = experiment("map=warehouse-31x79", "k=10", f"results={results}", tmp_path=tmp_path)
    assert no_scen.returncode != 0 and "set instance_seed or instance" in no_scen.stderr
    bad_model = experiment("solver=ml", "solver.model=nowhere.json", f"results={results}", tmp_path=tmp_path)
    assert bad_model.returncode != 0 and "nowhere.json" in bad_model.stderr
    assert len(pd.read_csv(results)) == 2


@pytest.mark.parametrize("override, message", [
    ("k=abc", "abc"), ("solver.heuristic=fast", "solver.heuristic=fast"), ("time_limit=-1", "time_limit=-1.0"),
    ("solver.selector=linear", "selector=linear needs a model"), ("+solver.colour=red", "colour"),
    ("clock=cycles", "clock=cycles: one of wall, cpu")])
def test_a_sweep_with_a_bad_job_config_fails_before_anything_runs(tmp_path, override, message):
    results = tmp_path / "runs.csv"
    done = experiment("-m", "map=empty-16-16", "k=8", "scen=1,2", override, f"results={results}", tmp_path=tmp_path)
    assert done.returncode != 0
    assert message in done.stderr, done.stderr[-2000:]
    assert not results.exists()  # the good jobs did not run either


def test_a_missing_shipped_model_stops_the_sweep_at_once_naming_it(tmp_path):
    results = tmp_path / "runs.csv"
    # The six protocol maps have their models; random-32-32-20 has none.
    done = experiment("-m", "map=random-32-32-20", "k=10", "scen=1,2", "solver=cbsh2,ml-o", f"results={results}",
                      tmp_path=tmp_path)
    assert done.returncode != 0
    assert "no shipped model random-32-32-20-ml-o for map random-32-32-20" in done.stderr, done.stderr[-2000:]
    assert not results.exists()


def test_configs_are_found_from_any_directory_and_config_dir_adds_presets(tmp_path):
    env = {**os.environ, "MLCBS_ROOT": str(REPO)}  # where the maps are when the package is installed
    results = tmp_path / "runs.csv"
    done = experiment("map=empty-16-16", "k=8", f"results={results}", tmp_path=tmp_path, cwd=tmp_path, env=env)
    assert done.returncode == 0, done.stderr[-3000:]
    assert len(pd.read_csv(results)) == 1
    mine = tmp_path / "myconf"
    (mine / "experiment").mkdir(parents=True)
    (mine / "experiment" / "tiny.yaml").write_text(
        "# @package _global_\ndefaults:\n  - override /map: empty-16-16\n  - override /solver: icbs\nk: 6\n")
    added = experiment("--config-dir", str(mine), "experiment=tiny", f"results={results}", tmp_path=tmp_path,
                       cwd=tmp_path, env=env)
    assert added.returncode == 0, added.stderr[-3000:]
    df = pd.read_csv(results)
    assert df.iloc[-1][["map", "k", "solver"]].tolist() == ["empty-16-16.map", 6, "ICBS"]
    # a file of the package's replaced by the folder's
    (mine / "solver").mkdir()
    (mine / "solver" / "icbs.yaml").write_text("defaults:\n  - base_solver\n  - _self_\nname: MY-ICBS\n"
                                                "heuristic: none\n")
    replaced = experiment("-cd", str(mine), "experiment=tiny", f"results={results}", tmp_path=tmp_path, cwd=tmp_path,
                          env=env)
    assert replaced.returncode == 0, replaced.stderr[-3000:]
    assert pd.read_csv(results).iloc[-1]["solver"] == "MY-ICBS"


def test_a_sweep_preset_without_multirun_is_refused(tmp_path):
    done = experiment("experiment=main", f"results={tmp_path / 'r.csv'}", tmp_path=tmp_path)
    assert done.returncode != 0 and "is a sweep: run it with --multirun" in done.stderr


def test_the_job_key_covers_every_solve_option_and_the_model_content(tmp_path):
    # runs.SOLVE_DEFAULTS is every option of the table (mlcbs.solve's keywords but config and the recorder), at the
    # paper's baseline configuration and the table's other defaults: what a job that does not set them runs.
    table = {o["name"]: o["default"] for o in mlcbs.OPTIONS}
    assert set(table) == set(runs.SOLVE_DEFAULTS)
    expected = {**table, **mlcbs.configurations()[mlcbs.PAPER_BASELINE]}
    for name, value in runs.SOLVE_DEFAULTS.items():
        assert (list(value) if name == "linear_weights" else value) == expected[name], name
    m = str(REPO / "maps" / "movingai" / "empty-16-16.map")
    scen = str(REPO / "maps" / "movingai" / "empty-16-16-random-1.scen")
    base = Job(m, scen, 8, "X", {})
    assert Job(m, scen, 8, "X", dict(runs.SOLVE_DEFAULTS)).key() == base.key()  # defaults written out: same job
    changed = {"time_limit": 5.0, "node_limit": 7, "seed": 1, "selector": "o1", "heuristic": "dg", "bypass": False,
               "pair_node_budget": 3, "memory_limit_mb": 100.0, "o0_when_cardinals": True, "reuse_lookahead": False,
               "threads": 2, "target": True, "clock": "cpu", "corridor": True, "rectangle": True, "shortlist": 5,
               "clusters": True, "safe_intervals": True, "area": True, "pseudo_corridor": True, "portfolio": True}
    assert set(changed) == set(runs.SOLVE_DEFAULTS) - {"linear_weights"}
    keys = {Job(m, scen, 8, "X", {name: value}).key() for name, value in changed.items()}
    assert len(keys) == len(changed) and base.key() not in keys
    assert Job(m, scen, 9, "X", {}).key() != base.key() and Job(m, scen, 8, "Y", {}).key() != base.key()
    weights = [0.0] * len(mlcbs.feature_names())
    model = tmp_path / "m.json"
    mlcbs.save_model(model, weights, {}, {})
    linear = {"selector": "linear"}
    first = Job(m, scen, 8, "ML", linear, model=str(model)).key()
    text = model.read_text()
    model.write_text(text.replace('"training": {}', '"training": {"C": 1}'))
    assert Job(m, scen, 8, "ML", linear, model=str(model)).key() != first  # the file's content is in the key
    copy = tmp_path / "copy" / "m.json"
    copy.parent.mkdir()
    copy.write_bytes(model.read_bytes())
    assert Job(m, scen, 8, "ML", linear, model=str(copy)).key() == Job(m, scen, 8, "ML", linear, model=str(model)).key()
    assert Job(m, scen, 8, "ML", {**linear, "linear_weights": weights}).key() != \
        Job(m, scen, 8, "ML", {**linear, "linear_weights": [1.0] + weights[1:]}).key()
    with pytest.raises(mlcbs.InputError, match="unknown solve options"):
        Job(m, scen, 8, "X", {"time_limt": 5}).key()
    identity = base.identity()
    # Options added later are keyed only when set, so that results keyed before them stay valid.
    assert all(name not in identity["options"] for name in runs.LATER_OPTIONS)
    # ... at the behaviour runs had before the option existed, which the defaults are today.
    assert all(runs.SOLVE_DEFAULTS[name] == before for name, before in runs.LATER_OPTIONS.items())
    assert identity["version"] == mlcbs.__version__ and len(identity["map_sha256"]) == 64


def test_every_solver_config_is_named_as_the_engine_names_its_options():
    # The Hydra solver group against the engine: a config's name is what solve() calls its options (the registry of
    # named configurations, mlcbs.configurations(), is the same naming); the ML ones name their model's kind.
    from hydra import compose, initialize_config_dir

    from mlcbs.experiments import experiment as app
    inst = mlcbs.Instance.random(mlcbs.Grid.load(REPO / "maps" / "paper" / "random-20-20-25-v1.map"), 6, 1)
    names = sorted(p.stem for p in (app.config_dir() / "solver").glob("*.yaml"))
    assert {"cbsh2", "cbsh2-tcr", "ml-s", "ml-s-tcr", "ml-o-tcr", "ml-s-tcrch", "ml-o-tcrch"} <= set(names)
    with initialize_config_dir(config_dir=str(app.config_dir()), version_base=None):
        for name in names:
            settings = app.settings_of(compose("config", overrides=[f"solver={name}", "map=random-20-20-25-v1"]))
            options = {**app.solve_options(settings), "node_limit": 1}
            if settings.solver.model is None:
                assert mlcbs.solve(inst, **options).solver == settings.solver.name, name
                if settings.solver.name in mlcbs.configurations():
                    assert {k: options[k] for k in mlcbs.configurations()[settings.solver.name]} == \
                           mlcbs.configurations()[settings.solver.name], name
            else:
                engine = mlcbs.solve(inst, **{**options, "linear_weights": [0.0] * 72}).solver
                reasoning = "".join(f"+{c}" for c, o in (("T", "target"), ("C", "corridor"), ("R", "rectangle"))
                                    if options[o])
                searched = reasoning + ("+CH" if options["clusters"] else "")
                assert engine == f"CBSH2-WDG{searched}+ML", name
                named = {"": [], "+T+C+R": ["TCR"], "+T+C+R+CH": ["TCR+CH"]}[searched]
                assert settings.solver.name.split("+", 1)[1:] == named, name
        # A variant of the paper's learned selector is named as one, never ML-S.
        for override, variant in (("solver.o0_when_cardinals=true", "+o0cardinals"), ("solver.shortlist=5", "+shortlist5")):
            job = app.job_from(app.settings_of(compose("config", overrides=["solver=ml-s", "map=random-20-20-25-v1",
                                                                            override])))
            assert job.config == "ML-S" + variant
        assert app.job_from(app.settings_of(compose("config", overrides=["solver=ml-s", "map=random-20-20-25-v1"]))
                            ).config == "ML-S"
        # So is O0's lookahead over its top 5, and any override of a solver without a model that its engine name
        # shows (area reasoning, safe intervals, no bypass).
        for solver, override, name in (("cbsh2-tcr-ch", "shortlist=5", "CBSH2-WDG+T+C+R+CH+shortlist5"),
                                       ("cbsh2-tcr-ch", "shortlist=0", "CBSH2-WDG+T+C+R+CH"),
                                       ("cbsh2", "shortlist=3", "CBSH2-WDG+shortlist3"),
                                       ("cbsh2-tcr-ch", "area=true", "CBSH2-WDG+T+C+R+A+CH"),
                                       ("cbsh2-tcr-ch", "safe_intervals=true", "CBSH2-WDG+T+C+R+CH+SIPP"),
                                       ("cbsh2", "bypass=false", "CBSH2-WDG-nobypass"),
                                       ("cbsh2", "pair_node_budget=8", "CBSH2-WDG")):
            job = app.job_from(app.settings_of(compose("config", overrides=[
                f"solver={solver}", "map=random-20-20-25-v1", f"solver.{override}"])))
            assert job.config == name


def test_map_paths_resolve_outside_the_clone(tmp_path, monkeypatch):
    # From any folder: the installed package's maps (a wheel carries maps/), or the source tree's in a checkout.
    from mlcbs import protocol
    from mlcbs.experiments import experiment as app
    monkeypatch.chdir(tmp_path)
    found = app.resolve_path("maps/paper/random-20-20-25-v1.map")
    assert found.is_file() and found.parent.parent.parent in protocol.data_roots()
    assert protocol.get("random").map_file() == found
    with pytest.raises(mlcbs.InputError, match="not found under"):
        app.resolve_path("maps/paper/no-such.map")


def test_workers_are_the_cores_this_process_may_use(monkeypatch):
    from mlcbs import runs
    monkeypatch.delenv("SLURM_CPUS_PER_TASK", raising=False)
    assert runs.usable_cores() == len(os.sched_getaffinity(0))
    monkeypatch.setenv("SLURM_CPUS_PER_TASK", "3")  # a SLURM job's allocation, whatever the node has
    assert runs.usable_cores() == runs.default_workers() == 3

"""The presets: the quickstart end to end at a tiny size (seconds), and the sweeps' job lists (a dry run: the
sweeper composes and checks every job without running it) against the paper's protocol and the benchmark
scripts they replace."""

from __future__ import annotations

import json
import re
import subprocess
import sys

import pandas as pd
import pytest
from hydra import compose, initialize_config_dir

import mlcbs
from conftest import REPO
from mlcbs.experiments import experiment as app
from mlcbs import protocol
from benchmarks import cbsh2_suite, oracles


def run(*overrides, tmp_path):
    return subprocess.run([sys.executable, "-m", "mlcbs.experiments.experiment", *overrides,
                           f"hydra.sweep.dir={tmp_path / 'multirun'}", f"hydra.run.dir={tmp_path / 'run'}"],
                          cwd=REPO, capture_output=True, text=True, timeout=900)


def dry_run(*overrides, tmp_path) -> list[dict]:
    done = run("-m", *overrides, "hydra.sweeper.dry_run=true", f"results={tmp_path / 'none.csv'}", tmp_path=tmp_path)
    assert done.returncode == 0, done.stderr[-3000:]
    jobs = [dict(o.split("=", 1) for o in line.split()) for line in done.stdout.splitlines()
            if line and not line.startswith(("[", "dry run"))]
    assert f"dry run: {len(jobs)} jobs, 0 already done, {len(jobs)} to run" in done.stdout
    assert not (tmp_path / "none.csv").exists()
    return jobs


def job_config(*overrides):
    with initialize_config_dir(config_dir=str(app.config_dir()), version_base=None):
        return app.settings_of(compose("config", overrides=list(overrides)))


def test_the_quickstart_runs_end_to_end_at_a_tiny_size(tmp_path):
    out = tmp_path / "quick"
    tiny = ["experiment=quickstart", f"report.out={out}", "collect.instances=2", "collect.max_nodes_per_instance=30",
            "collect.time_limit=20", "instances=3", "workers=2"]
    done = run(*tiny, tmp_path=tmp_path)
    assert done.returncode == 0, done.stderr[-3000:]
    assert "| 18 | CBSH2-WDG | 3 |" in done.stdout and "| 18 | ML-S | 3 |" in done.stdout  # the printed table
    for name in ("model.json", "runs.csv", "table.md", "table.csv", "ratios.md", "success_vs_k.png",
                 "success_vs_time.png", "runtime_scatter.png", "data/train/manifest.csv", "data/ml-s.svmrank"):
        assert (out / name).is_file(), name
    assert (out / "success_vs_time.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    df = pd.read_csv(out / "runs.csv")
    assert sorted(df["solver"]) == ["CBSH2-WDG"] * 3 + ["ML-S"] * 3
    assert set(df["scen"]) == {f"random:{s}" for s in protocol.seeds("evaluation")[:3]}
    assert df["model"].dropna().str.endswith("model.json").sum() == 3
    assert len(list((tmp_path / "run" / "jobs").glob("*.log"))) == 6  # one log per solve
    model = (out / "model.json").read_bytes()
    again = run(*tiny, tmp_path=tmp_path)  # resumes: same data, same model, no new solve
    assert again.returncode == 0, again.stderr[-3000:]
    assert (out / "model.json").read_bytes() == model
    assert len(pd.read_csv(out / "runs.csv")) == 6


def test_main_sweeps_the_stated_k_per_map_on_the_protocol_s_evaluation_instances(tmp_path):
    jobs = dry_run("experiment=main", "solver=cbsh2", "instances=2", tmp_path=tmp_path)
    grid = {}
    for j in jobs:
        grid.setdefault(j["map"], set()).add(int(j["k"]))
    assert grid == {"warehouse-31x79": {30, 40, 48}, "room-32-32-4": {22, 26, 30}, "maze-128-128-2": {15, 17, 20},
                    "random-20-20-25-v1": {18, 22, 26}, "Paris_1_256": {180, 220, 260}, "lak503d": {35, 45, 55}}
    # The protocol's collection k is the smallest, except on maze and game (nothing solves it in 60 s).
    for m in protocol.MAPS:
        if m.short not in ("maze", "game"):
            assert min(grid[{"31x79-w5": "warehouse-31x79"}.get(m.stem, m.stem)]) == m.k
    assert len(jobs) == 6 * 3 * 2 and {j["instance"] for j in jobs} == {"0", "1"}
    # the maps are the protocol's six
    paths = {job_config(f"map={m}").map.path for m in grid}
    assert paths == {m.path for m in protocol.MAPS}
    # a command-line value for a grid key picks from the grid: room's block only, at k = 26
    picked = dry_run("experiment=main", "solver=cbsh2,ml-s", "map=room-32-32-4", "k=26", "instances=3",
                     tmp_path=tmp_path)
    assert sorted((j["map"], j["k"], j["solver"], j["instance"]) for j in picked) == \
        sorted(("room-32-32-4", "26", s, str(i)) for s in ("cbsh2", "ml-s") for i in range(3))


def test_main_at_the_paper_s_scale(tmp_path):
    jobs = dry_run("experiment=main", "scale=paper", "solver=cbsh2", "instances=1", tmp_path=tmp_path)
    assert len(jobs) == 60  # the paper's 60 (map, k) points: 6,000 instances at 100 each
    ks = {}
    for j in jobs:
        ks.setdefault(j["map"], []).append(int(j["k"]))
    assert ks["random-20-20-25-v1"] == list(range(17, 30)) and ks["lak503d"] == list(range(95, 131, 5))
    paper = job_config("experiment=main", "scale=paper", "map=Paris_1_256", "k=200")
    assert (paper.instances, app.time_limit_of(paper)) == (100, 3600.0)
    assert app.time_limit_of(job_config("experiment=main", "scale=paper", "map=room-32-32-4", "k=20")) == 600.0
    small = job_config("experiment=main", "map=Paris_1_256", "k=200")
    assert (small.instances, app.time_limit_of(small)) == (20, 60.0)
    # beyond the protocol's 25 evaluation seeds, the following ones (disjoint from every other set)
    last = job_config("experiment=main", "scale=paper", "map=room-32-32-4", "k=20", "instance=99")
    assert app.scen_of(last) == f"random:{protocol.seeds('evaluation')[0] + 99}"


def test_oracles_is_table_1_of_the_benchmark_script(tmp_path):
    jobs = dry_run("experiment=oracles", "solver=cbsh2,cbsh2-o1,cbsh2-o2,cbsh2-o1o2", tmp_path=tmp_path)
    assert len(jobs) == 4 * 100
    maps = {m: job_config(f"map={m}").map for m in {j["map"] for j in jobs}}
    instances = {(int(j["k"]), re.sub(r".*/", "", maps[j["map"]].path),
                  re.sub(r".*/", "", maps[j["map"]].scen_pattern.format(scen=j["scen"]))) for j in jobs}
    expected = {(k, m, s) for k, pairs in oracles.SETS.values() for m, s in pairs}
    assert instances == expected
    assert {int(j["k"]) for j in jobs} == {protocol.get("random").k, protocol.get("game").k}
    selectors = {app.solve_options(job_config(f"solver={s}"))["selector"] for s in {j["solver"] for j in jobs}}
    assert selectors == set(oracles.SELECTORS)
    # ML-S on the random maps is the random map's model, on lak503d its own
    ml = job_config("experiment=oracles", "solver=ml-s", "map=random-20-20-25-v3", "k=18", "scen=1")
    assert app.model_of(ml) == "random-20-20-25-v1-ml-s"
    assert app.model_of(job_config("experiment=oracles", "solver=ml-s", "map=lak503d", "k=100", "scen=0")) == \
        "lak503d-ml-s"


def test_suite_is_the_cbsh2_suite_of_the_benchmark_script(tmp_path):
    jobs = dry_run("experiment=suite", "solver=cbsh2", tmp_path=tmp_path)
    found = {(j["map"], int(j["k"]), int(j["scen"])) for j in jobs}
    expected = {(m, k, i) for m, scens, ks in cbsh2_suite.SUITE for k in ks for i in scens}
    assert found == expected and len(jobs) == len(expected)
    with initialize_config_dir(config_dir=str(app.config_dir()), version_base=None):
        solvers = compose("config", overrides=["experiment=suite"], return_hydra_config=True).hydra.sweeper.params.solver
    names = {"cbs": "CBS", "icbs": "ICBS", "cbsh-cg": "CBSH-CG", "cbsh-dg": "CBSH-DG", "cbsh2": "CBSH2-WDG"}
    assert sorted(solvers.split(",")) == sorted(names)
    for name, config in names.items():
        settings = job_config(f"solver={name}")
        resolved = app.solve_options(settings)
        options = {k: resolved[k] for k in ("heuristic", "selector", "bypass", "target", "corridor", "pseudo_corridor",
                                            "rectangle", "area", "clusters", "safe_intervals", "portfolio")}
        assert (settings.solver.name, options) == (config, cbsh2_suite.CONFIGS[config])


def test_movingai_sweeps_the_benchmark_suite_on_all_33_maps(tmp_path):
    from mlcbs.experiments.suites import MOVINGAI
    jobs = dry_run("experiment=movingai", "solver=cbsh2-tcr-ch", "scen=1", tmp_path=tmp_path)
    found = {(j["map"], int(j["k"])) for j in jobs}
    assert found == {(m, k) for m, ks in MOVINGAI.maps for k in ks} and len(jobs) == len(found)
    shipped = {p.stem for p in (REPO / "maps" / "movingai").glob("*.map")}
    assert {m for m, _ in MOVINGAI.maps} == shipped and len(shipped) == 33
    for stem, ks in MOVINGAI.maps:  # every k fits every shipped scenario of the map
        for scen in MOVINGAI.scenarios:
            rows = (REPO / "maps" / "movingai" / f"{stem}-random-{scen}.scen").read_text().splitlines()
            assert max(ks) <= len(rows) - 1, (stem, scen)


def test_accuracy_writes_table_2(tmp_path):
    out = tmp_path / "acc"
    done = run("experiment=accuracy", f"accuracy.data={tmp_path / 'nodata'}", "accuracy.maps=[random,game]",
               f"report.out={out}", tmp_path=tmp_path)
    assert done.returncode == 0, done.stderr[-3000:]
    table = (out / "table2.md").read_text()
    assert "| random | ML-S | no test set" in table and "| game | ML-O | no test set" in table
    assert "| random | ML-S |" in done.stdout


def test_the_slurm_launcher_preset_takes_its_time_from_the_limits():
    with initialize_config_dir(config_dir=str(app.config_dir()), version_base=None):
        cfg = compose("config", overrides=["experiment=main", "scale=paper", "hydra/launcher=slurm",
                                           "hydra.launcher.partition=cpu", "hydra.launcher.array_parallelism=64"],
                      return_hydra_config=True)
        launcher = cfg.hydra.launcher
        assert launcher._target_.endswith("SlurmLauncher")
        assert (launcher.timeout_min, launcher.partition, launcher.array_parallelism) == (70, "cpu", 64)
        assert json.loads(json.dumps(launcher.mem_gb)) == 8


def test_the_cbsh2_suite_runs_reasoning_on_either_clock_and_keeps_a_csv_to_one(tmp_path):
    from mlcbs.runs import run_jobs
    jobs = cbsh2_suite.jobs(REPO / "maps" / "movingai", 5, ["CBSH2-WDG+T+C+R"], ["warehouse-10-20-10-2-1"], "cpu")
    assert {j.options["clock"] for j in jobs} == {"cpu"} and all(j.options["rectangle"] for j in jobs)
    csv = tmp_path / "suite.csv"
    assert len(list(run_jobs(jobs[:1], csv))) == 1  # one solve, its row written
    cbsh2_suite.check_one_clock(csv, "cpu")
    with pytest.raises(mlcbs.InputError, match="suite.csv: its runs are on the cpu clock, not wall"):
        cbsh2_suite.check_one_clock(csv, "wall")


def test_a_preset_reports_next_to_its_results_file(tmp_path):
    with initialize_config_dir(config_dir=str(app.config_dir()), version_base=None):
        for preset, folder in (("main", "results/main"), ("oracles", "results/oracles"), ("suite", "results/suite")):
            assert compose("config", overrides=[f"experiment={preset}"]).report.out == folder
    # A sweep into another results file writes its tables there, not over the preset's own (results/main).
    results = tmp_path / "elsewhere" / "runs.csv"
    done = run("-m", "experiment=main", "map=random-20-20-25-v1", "k=18", "instances=1", "solver=cbsh2", "time_limit=1",
               f"results={results}", tmp_path=tmp_path)
    assert done.returncode == 0, done.stderr[-3000:]
    assert (tmp_path / "elsewhere" / "table.md").is_file() and len(pd.read_csv(results)) == 1

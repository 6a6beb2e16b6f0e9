"""A model runs under the configuration it was trained for, at every door: alone, it brings its configuration; asked
for another, the map's model trained for that one is taken; a mix the user forces warns."""

from __future__ import annotations

import json
import shutil
import subprocess
import warnings

import pytest

import mlcbs
from conftest import MAPS, REPO

EXE = shutil.which("mlcbs")
MAP, SCEN = MAPS / "random-32-32-20.map", MAPS / "random-32-32-20-random-1.scen"
PLAIN, TCR, DEFAULT = "random-20-20-25-v1-ml-s", "random-20-20-25-v1-ml-s-tcr", "random-20-20-25-v1-ml-s-tcrch"


def cli(*args):
    return subprocess.run([EXE, *map(str, ["-m", MAP, "-a", SCEN, "-k", 25, *args])], capture_output=True, text=True,
                          timeout=120)


def python(**options):
    inst = mlcbs.Instance.load(str(MAP), str(SCEN), 25)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result = mlcbs.solve(inst, time_limit=60, **options)
    return result, [str(w.message) for w in caught]


def solver_of(done: subprocess.CompletedProcess) -> str:
    assert done.returncode == 0, done.stderr
    return done.stdout.split("solver=", 1)[1].strip()


def nodes_of(done: subprocess.CompletedProcess) -> int:
    return int(done.stdout.split("hl_expanded=", 1)[1].split()[0])


def test_models_know_the_configuration_they_were_trained_for():
    assert mlcbs.read_model(PLAIN).configuration == "CBSH2-WDG"
    assert mlcbs.read_model(TCR).configuration == "CBSH2-WDG+T+C+R"
    assert mlcbs.read_model(DEFAULT).configuration == mlcbs.DEFAULT_CONFIGURATION == "CBSH2-WDG+T+C+R+CH"
    assert mlcbs.read_model(REPO / "tests/fixtures/model_without_provenance.json").configuration == "CBSH2-WDG"


@pytest.mark.parametrize("model, configuration", [(PLAIN, "CBSH2-WDG"), (TCR, "CBSH2-WDG+T+C+R"),
                                                  (DEFAULT, "CBSH2-WDG+T+C+R+CH")])
def test_a_model_alone_runs_its_configuration_at_both_doors(model, configuration):
    done = cli("--model", model)
    result, said = python(model=model)
    assert solver_of(done) == result.solver == f"{configuration}+ML:{model}"
    assert nodes_of(done) == result.stats["hl_expanded"] and done.stderr == "" and said == []


def test_asking_for_another_configuration_takes_the_maps_model_trained_for_it():
    done = cli("--model", PLAIN, "--config", "CBSH2-WDG+T+C+R")
    result, said = python(model=PLAIN, config="CBSH2-WDG+T+C+R")
    assert solver_of(done) == result.solver == f"CBSH2-WDG+T+C+R+ML:{TCR}"
    assert f"using {TCR}, trained for CBSH2-WDG+T+C+R" in done.stderr and f"using {TCR}" in said[0]
    assert nodes_of(done) == result.stats["hl_expanded"] == nodes_of(cli("--model", TCR))
    # The default's own model, from either sibling.
    for model in (PLAIN, TCR):
        done = cli("--model", model, "--config", "CBSH2-WDG+T+C+R+CH")
        assert solver_of(done) == f"CBSH2-WDG+T+C+R+CH+ML:{DEFAULT}" and f"using {DEFAULT}" in done.stderr


@pytest.mark.parametrize("forced, python_options", [(["--config", "CBSH2-WDG+T"], {"config": "CBSH2-WDG+T"}),
                                                    (["--target", "1"], {"target": True})])
def test_a_mix_the_user_forces_runs_and_warns(forced, python_options):
    done = cli("--model", PLAIN, *forced)
    result, said = python(model=PLAIN, **python_options)
    assert solver_of(done) == result.solver == f"CBSH2-WDG+T+ML:{PLAIN}"
    assert done.stderr.startswith(f"mlcbs: warning: model {PLAIN} was trained for CBSH2-WDG"), done.stderr
    assert len(said) == 1 and said[0].startswith(f"model {PLAIN} was trained for CBSH2-WDG")


def test_the_cluster_heuristic_forced_on_a_model_trained_without_it_warns():
    done = cli("--model", TCR, "--clusterHeuristic", "1")
    result, said = python(model=TCR, clusters=True)
    assert solver_of(done) == result.solver == f"CBSH2-WDG+T+C+R+CH+ML:{TCR}"
    assert "clusters off in training, on here" in done.stderr and "clusters off in training, on here" in said[0]


def test_a_models_configuration_key_is_read_and_checked(tmp_path):
    text = (REPO / "python/mlcbs/shipped_models" / f"{PLAIN}.json").read_text()
    mine = tmp_path / "mine.json"
    mine.write_text(json.dumps({**json.loads(text), "configuration": "CBSH2-WDG+T"}))
    assert mlcbs.read_model(mine).configuration == "CBSH2-WDG+T"
    assert solver_of(cli("--model", mine)) == "CBSH2-WDG+T+ML:mine"
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({**json.loads(text), "configuration": "CBSH2-XYZ"}))
    done = cli("--model", bad)
    assert done.returncode == 2 and f"{bad}: unknown configuration 'CBSH2-XYZ'" in done.stderr
    with pytest.raises(mlcbs.InputError, match="unknown configuration 'CBSH2-XYZ'"):
        mlcbs.read_model(bad)


def test_hydra_runs_ml_s_under_its_models_configuration():
    from hydra import compose, initialize_config_dir

    from mlcbs.experiments import experiment as app
    with initialize_config_dir(config_dir=str(app.config_dir()), version_base=None):
        plain = app.settings_of(compose("config", overrides=["solver=ml-s", "map=random-20-20-25-v1"]))
        assert app.solve_options(plain)["target"] is False and app.job_from(plain).model == PLAIN
        tcr = app.settings_of(compose("config", overrides=["solver=ml-s-tcr", "map=random-20-20-25-v1"]))
        assert app.solve_options(tcr)["rectangle"] is True and app.job_from(tcr).model == TCR
        default = app.settings_of(compose("config", overrides=["solver=ml-s-tcrch", "map=random-20-20-25-v1"]))
        assert app.solve_options(default)["clusters"] is True and app.job_from(default).model == DEFAULT
        asked = app.settings_of(compose("config", overrides=["solver=ml-s", "solver.config=CBSH2-WDG+T+C+R",
                                                             "map=random-20-20-25-v1"]))
        assert app.solve_options(asked)["corridor"] is True and app.job_from(asked).model == TCR

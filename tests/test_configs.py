"""The registry of named configurations (mlcbs.configs): every name is the solver name the engine prints, through
Python and through the executable, and the Hydra solver presets of those names have the same options."""

import dataclasses
import shutil
import subprocess
from pathlib import Path

import pytest
from omegaconf import OmegaConf

import mlcbs
from mlcbs.files import read_rows
from mlcbs import configs
from mlcbs.runs import Job
from mlcbs.experiments.experiment import SolverConfig, resolved_solver

REPO = Path(__file__).resolve().parents[1]
MAPS = REPO / "maps" / "movingai"
MODEL = "room-32-32-4-ml-o"
EXE = shutil.which("mlcbs")
if EXE is None:
    pytest.fail("the mlcbs executable is not on PATH (pip install .)", pytrace=False)


def test_registry_holds_the_paper_reasoning_and_learned_configurations():
    assert list(configs.CONFIGS) == ["CBS", "ICBS", "CBSH-CG", "CBSH-DG", "CBSH2-WDG"]
    assert list(configs.REASONING) == [f"CBSH2-WDG+{r}" for r in ("T", "C", "R", "T+C", "T+R", "C+R", "T+C+R", "A",
                                                                         "PC")]
    assert list(configs.CLUSTERS) == ["CBSH2-WDG+T+C+R+CH", "CBSH2-WDG+T+C+R+A+CH", "CBSH2-WDG+T+C+PC+R+CH",
                                      "CBSH2-WDG+T+C+PC+R+A+CH"]
    assert list(configs.SAFE_INTERVALS) == ["CBSH2-WDG+T+C+R+CH+SIPP"]
    assert list(configs.PORTFOLIO) == ["CBSH2-WDG+T+C+PC+R+A+CH+PF"]
    assert list(configs.ML) == ["CBSH2-WDG+T+C+R+ML", "CBSH2-WDG+T+C+R+ML+o0cardinals"]
    assert list(configs.LOOKAHEAD) == ["CBSH2-WDG+T+C+R+shortlist5"]
    assert configs.REGISTRY == {**configs.CONFIGS, **configs.REASONING, **configs.CLUSTERS,
                                **configs.SAFE_INTERVALS, **configs.PORTFOLIO, **configs.ML, **configs.LOOKAHEAD}


@pytest.mark.parametrize("name", [n for n in configs.REGISTRY if not configs.needs_model(n)])
def test_name_is_the_solver_name_of_python_and_the_executable(name, tmp_path):
    inst = mlcbs.Instance.load(MAPS / "empty-16-16.map", MAPS / "empty-16-16-random-1.scen", k=2)
    assert mlcbs.solve(inst, **configs.REGISTRY[name]).solver == name
    assert executable_solver(tmp_path, name) == name


@pytest.mark.parametrize("name", list(configs.ML))
def test_learned_name_is_the_executables_with_the_model(name, tmp_path):
    assert configs.solver_name(name, MODEL) == f"{name}:{MODEL}"
    assert executable_solver(tmp_path, name, MODEL) == f"{name}:{MODEL}"
    assert configs.config_of(f"{name}:{MODEL}") == name and configs.config_of("CBSH2-WDG+T") == "CBSH2-WDG+T"
    # Python names the same search the same way: +ML, and the model when it is given by name
    weights = mlcbs.load_model(MODEL)
    inst = mlcbs.Instance.load(MAPS / "empty-16-16.map", MAPS / "empty-16-16-random-1.scen", k=2)
    assert mlcbs.solve(inst, **configs.REGISTRY[name], linear_weights=weights).solver == name
    assert mlcbs.solve(inst, **configs.REGISTRY[name], model=MODEL).solver == f"{name}:{MODEL}"
    with pytest.raises(ValueError, match="needs a model"):
        configs.solver_name(name)
    with pytest.raises(ValueError, match="takes no model"):
        configs.solver_name("CBSH2-WDG", MODEL)


def executable_solver(tmp_path: Path, name: str, model: str | None = None) -> str:
    """The solver name the executable prints for a run of configuration `name` (mlcbs.runs.Job's arguments)."""
    stats = tmp_path / "stats.csv"
    stats.unlink(missing_ok=True)
    job = Job(str(MAPS / "empty-16-16.map"), str(MAPS / "empty-16-16-random-1.scen"), 2,
              configs.solver_name(name, model), configs.REGISTRY[name], model)
    done = subprocess.run([EXE, *job.executable_args(), "-o", stats], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return next(iter(read_rows(stats)))["solver"]


def test_hydra_solver_presets_of_registry_names_have_its_options():
    checked = set()
    for path in sorted((REPO / "conf" / "solver").glob("*.yaml")):
        preset = OmegaConf.to_container(OmegaConf.load(path))
        if preset.get("name") not in configs.REGISTRY:
            continue
        options = resolved_solver(SolverConfig(**{k: v for k, v in preset.items() if k != "defaults"}))
        expected = {"selector": "o0", "bypass": True, **configs.REGISTRY[preset["name"]]}
        assert {k: options[k] for k in expected} == expected, path
        checked.add(preset["name"])
    assert {"CBS", "ICBS", "CBSH2-WDG", "CBSH2-WDG+T", "CBSH2-WDG+T+C", "CBSH2-WDG+T+R"} <= checked

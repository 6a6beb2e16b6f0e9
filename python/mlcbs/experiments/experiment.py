"""The paper's experiments from Hydra: one solve per job, presets for the paper's tables, resumable sweeps.

    mlcbs-experiment k=30 scen=2                                    # one run (python -m mlcbs.experiments.experiment works too)
    mlcbs-experiment -m map=room-32-32-4 solver=cbsh2,icbs k=20,25 scen=1,2,3
    mlcbs-experiment experiment=quickstart                          # collect, train, compare ML-S with CBSH2
    mlcbs-experiment -m experiment=main [scale=paper] [hydra/launcher=joblib|slurm]

The configs are the package's copy of the repository's `conf/` (found from any directory); `--config-dir DIR`
adds DIR before it, so DIR's files (a new preset, another `config.yaml`) take precedence. Every job's config is
checked against the dataclasses below (ExperimentConfig) when it starts, and by the sweeper for every job of a
sweep before any runs. Groups: `map` (path, scenario pattern), `solver` (every option of mlcbs.solve; `model` a
shipped model name or a file; `{map}` in it is the map's stem, or its `models_of`), `experiment` (presets,
conf/experiment/*.yaml), `scale` (small: each preset's own size; paper: the paper's).

The instance of a job is, by precedence: `instance_seed` (a seeded random instance in the map's largest
component), `instance` (the instance-th seed of the protocol set `instance_set`, mlcbs.protocol), or `scen` (the
map's scenario file number). `k: null` takes the protocol's collection k of the map.

Each finished run appends one row to `results` (mlcbs.runs: the stats CSV columns, then the job's key and full
configuration); a run whose key is there already is skipped, so rerunning a sweep resumes it.
"""

from __future__ import annotations

import faulthandler
import functools
import logging
import math
import sys
from dataclasses import dataclass, field, make_dataclass
from pathlib import Path
from typing import Any, Dict, List, Optional

import hydra
from hydra.core.config_store import ConfigStore
from omegaconf import MISSING, DictConfig, OmegaConf
from omegaconf.errors import OmegaConfBaseException

from mlcbs import protocol
from mlcbs.errors import report
from mlcbs.files import InputError, read_text
from mlcbs import _core
from mlcbs._core import DEFAULT_CONFIGURATION, configurations
from mlcbs.model_files import is_model_name, models, shipped_models_dir
from mlcbs.options import OPTIONS, PYTHON_TYPES, option_defaults, selector_variant, solver_name
from mlcbs.runs import Job, check_results_file, is_done, record, run_job

log = logging.getLogger("mlcbs.experiments.experiment")

_SOURCE_ROOT = Path(__file__).resolve().parents[3]  # the repository, when running from a source tree


def config_dir() -> Path:
    """The package's configs (installed from the repository's conf/), else the source tree's conf/."""
    installed = Path(__file__).resolve().parents[1] / "conf"
    return installed if (installed / "config.yaml").is_file() else _SOURCE_ROOT / "conf"


PIPELINES = ("quickstart", "accuracy")


# ---- structured configs: the schema every job's config is checked against -------------------------------------

@dataclass
class MapConfig:
    path: str = MISSING                    # a .map file; relative paths: see resolve_path
    scen_pattern: Optional[str] = None     # scenario files, `{scen}` the number; null: seeded instances only
    models_of: Optional[str] = None        # the map stem whose shipped models apply (default: this map's stem)


# The options set per experiment rather than per solver (ExperimentConfig), and the weights (from solver.model).
EXPERIMENT_OPTIONS = ("time_limit", "clock", "seed", "linear_weights")


def _solver_config() -> type:
    """SolverConfig, made from the option table (mlcbs.options): a name, a named configuration (mlcbs.configurations();
    null: the model's, the one it was trained for, or without a model the strongest) and every other option of
    mlcbs.solve, null meaning the configuration's value (else the table's default), and a model for selector=linear.
    The job's key includes every option, resolved."""
    fields = [("name", str, MISSING), ("config", Optional[str], None)]
    fields += [(o["name"], Optional[PYTHON_TYPES[o["type"]]], None) for o in OPTIONS
               if o["name"] not in EXPERIMENT_OPTIONS]
    fields.append(("model", Optional[str], None))  # a shipped model name or a model file, for selector=linear
    return make_dataclass("SolverConfig", fields, namespace={"__doc__": _solver_config.__doc__})


SolverConfig = _solver_config()


def resolved_solver(s, configuration: Optional[str] = None) -> dict:
    """A solver config's options, every one written out: the table's defaults, then its configuration's (or
    `configuration`, the one its model runs under), then the options it sets."""
    named = configurations()
    config = configuration or s.config or DEFAULT_CONFIGURATION
    if config not in named:
        raise InputError(f"solver {s.name}: config={config} is not a configuration (one of {', '.join(named)})")
    given = {o["name"]: getattr(s, o["name"]) for o in OPTIONS if o["name"] not in EXPERIMENT_OPTIONS}
    return {**{k: v for k, v in option_defaults().items() if k not in EXPERIMENT_OPTIONS}, **named[config],
            **{k: v for k, v in given.items() if v is not None}}


@dataclass
class CollectConfig:
    """Collection and training for the quickstart; null takes the protocol's value (mlcbs.protocol)."""
    instances: Optional[int] = None        # training instances: the first N of the protocol's train seeds
    time_limit: Optional[float] = None     # per instance (protocol: COLLECT_TIME_LIMIT)
    max_nodes_per_instance: Optional[int] = None   # (protocol: COLLECT_MAX_NODES_PER_INSTANCE)
    max_nodes: Optional[int] = None        # nodes in the training set (protocol: ML_S_NODES)
    max_per_instance: Optional[int] = None  # at most this many from one instance (protocol: ML_S_MAX_PER_INSTANCE)
    selector: str = "o1"                   # the oracle followed
    C: float = 0.01
    data: str = "data/quickstart"          # the collection folder and the merged training set


@dataclass
class ReportConfig:
    out: Optional[str] = None              # after a sweep or a pipeline, write tables and plots here
    baseline: str = "CBSH2-WDG"            # the solver the others are compared with


@dataclass
class AccuracyConfig:
    data: str = "data"                     # merged test sets <data>/<stem>-test.svmrank
    maps: Optional[List[str]] = None       # protocol maps (short names); null: all six
    models: Optional[str] = None           # a folder of <stem>-ml-s.json / -ml-o.json (default: the shipped)


@dataclass
class ExperimentConfig:
    map: MapConfig = field(default_factory=MapConfig)
    solver: SolverConfig = field(default_factory=SolverConfig)
    k: Optional[int] = 20                  # agents; null: the protocol's k for the map
    scen: int = 1
    instance_seed: Optional[int] = None
    instance: Optional[int] = None
    instance_set: str = "evaluation"
    seed: int = 0                          # the solver's tie-breaking seed
    time_limit: float = 60.0
    time_limit_by_map: Dict[str, float] = field(default_factory=dict)   # map stem -> seconds
    clock: str = "wall"                    # what the limits count: wall seconds, or the solve's CPU seconds (the
                                           # same budget however loaded the machine; runtime_s is then CPU time)
    instances: int = 20                    # instances per (map, k) in the presets' sweeps
    scale: str = "small"
    results: str = "results/experiments.csv"
    root: Optional[str] = None             # a folder holding maps/ (besides the current one and the source tree)
    pipeline: Optional[str] = None         # quickstart | accuracy: a run that is not one solve
    workers: int = 0                       # a pipeline's parallel solves; 0: the cores the process may use
    collect: CollectConfig = field(default_factory=CollectConfig)
    report: ReportConfig = field(default_factory=ReportConfig)
    accuracy: AccuracyConfig = field(default_factory=AccuracyConfig)

    def __post_init__(self) -> None:
        s = resolved_solver(self.solver)
        for o in OPTIONS:
            if o.get("choices") and o["name"] in s and s[o["name"]] not in o["choices"]:
                raise InputError(f"solver.{o['name']}={s[o['name']]}: one of {', '.join(o['choices'])}")
        if (s["selector"] == "linear") != (self.solver.model is not None):
            raise InputError(f"solver {self.solver.name}: selector=linear needs a model and a model needs "
                             f"selector=linear (selector={s['selector']}, model={self.solver.model})")
        for name, value in [("time_limit", self.time_limit), *((f"time_limit_by_map.{m}", v)
                                                              for m, v in self.time_limit_by_map.items())]:
            if not (math.isfinite(value) and value > 0):
                raise InputError(f"{name}={value}: must be a positive number of seconds")
        if self.clock not in ("wall", "cpu"):
            raise InputError(f"clock={self.clock}: one of wall, cpu")
        if self.k is not None and self.k < 1:
            raise InputError(f"k={self.k}: must be at least 1")
        for name in ("instance", "instance_seed", "scen", "seed", "instances", "workers"):
            value = getattr(self, name)
            if value is not None and value < 0:
                raise InputError(f"{name}={value}: must not be negative")
        if self.pipeline is not None and self.pipeline not in PIPELINES:
            raise InputError(f"pipeline={self.pipeline}: one of {', '.join(PIPELINES)}")
        if self.instance_set not in protocol.SEEDS:
            raise InputError(f"instance_set={self.instance_set}: one of {', '.join(protocol.SEEDS)}")


@functools.lru_cache(maxsize=1)
def _schema() -> DictConfig:
    return OmegaConf.structured(ExperimentConfig)  # merge() copies it: one is enough


def settings_of(cfg: DictConfig) -> ExperimentConfig:
    """The job's config checked against ExperimentConfig (types, unknown keys, values); InputError naming the
    problem."""
    try:
        job_keys = [k for k in cfg.keys() if k != "hydra"]  # a sweeper's composed config has the hydra node
        plain = OmegaConf.to_container(OmegaConf.masked_copy(cfg, job_keys), resolve=True)
        merged = OmegaConf.merge(_schema(), plain)
        return OmegaConf.to_object(merged)
    except OmegaConfBaseException as e:
        raise InputError(f"config: {str(e).splitlines()[0]} ({getattr(e, 'full_key', '') or 'top level'})") from None


# The schemas of the map and solver groups: each conf/map and conf/solver file extends them (`defaults:
# [base_map]`), so every option can be overridden from the command line and is type-checked when composed.
ConfigStore.instance().store(group="map", name="base_map", node=MapConfig)
ConfigStore.instance().store(group="solver", name="base_solver", node=SolverConfig)


# ---- from a config to a job -------------------------------------------------------------------------------------

def resolve_path(path: str, root: Optional[str] = None) -> Path:
    """An input path: absolute as given; relative to the current directory, then to `root`, then to the package's
    own maps (an installed wheel) or the source tree it runs from (protocol.data_roots()), the first that exists.
    InputError listing the places searched."""
    p = Path(path)
    if p.is_absolute():
        if not p.exists():
            raise InputError(f"{p}: no such file")
        return p
    bases = [Path.cwd(), *([Path(root)] if root else []), *protocol.data_roots()]
    for base in bases:
        if (base / p).exists():
            return base / p
    raise InputError(f"{path}: not found under {', '.join(str(b) for b in dict.fromkeys(bases))} (run from the "
                     "repository root, or set root=FOLDER or MLCBS_ROOT to the folder holding maps/)")


def instance_seeds(which: str, n: int) -> list[int]:
    """The first n seeds of a protocol set. The paper's scale needs more evaluation instances (100) than the
    protocol's set holds: further seeds continue after the set's last one, and must not meet another set."""
    seeds = protocol.seeds(which)
    if n <= len(seeds):
        return seeds[:n]
    more = list(range(seeds[-1] + 1, seeds[-1] + 1 + n - len(seeds)))
    others = {s for name in protocol.SEEDS if name != which for s in protocol.seeds(name)}
    if others & set(more):
        raise InputError(f"{n} instances of set {which}: seeds {min(others & set(more))}... belong to another set")
    return seeds + more


def map_stem(settings: ExperimentConfig) -> str:
    return Path(settings.map.path).stem


def k_of(settings: ExperimentConfig) -> int:
    if settings.k is not None:
        return settings.k
    try:
        return protocol.get(map_stem(settings)).k
    except InputError:
        raise InputError(f"k=null takes the protocol's k, but map {map_stem(settings)} is not a protocol map "
                         f"({', '.join(m.stem for m in protocol.MAPS)}): set k") from None


def time_limit_of(settings: ExperimentConfig) -> float:
    return float(settings.time_limit_by_map.get(map_stem(settings), settings.time_limit))


def model_of(settings: ExperimentConfig) -> Optional[str]:
    """solver.model with `{map}` replaced by the map's stem (or its models_of): a shipped model name (checked
    here, so that a map without its model is a clear error naming it) or a model file path."""
    if settings.solver.model is None:
        return None
    owner = settings.map.models_of or map_stem(settings)
    model = settings.solver.model.replace("{map}", owner)
    if is_model_name(model):
        if model not in models():
            raise InputError(f"solver {settings.solver.name}: no shipped model {model} for map {map_stem(settings)} "
                             f"(shipped: {', '.join(models()) or 'none'}; train it, or set solver.model=FILE)")
        return model
    return str(resolve_path(model, settings.root))


def scen_of(settings: ExperimentConfig) -> str:
    if settings.instance_seed is not None:
        return f"random:{settings.instance_seed}"
    if settings.instance is not None:
        return f"random:{instance_seeds(settings.instance_set, settings.instance + 1)[settings.instance]}"
    if settings.map.scen_pattern is None:
        raise InputError(f"map {settings.map.path} has no scenario files: set instance_seed or instance")
    return str(resolve_path(settings.map.scen_pattern.format(scen=settings.scen), settings.root))


def bound_model(settings: ExperimentConfig) -> Optional[dict]:
    """The model a job runs and the configuration it runs under, as at every door (model_binding.hpp): the model
    solver.model names, under the configuration it was trained for; solver.config asking for another, the map's
    model trained for that one, else that model with a warning. None without a model."""
    model = model_of(settings)
    if model is None:
        return None
    bound = _core.bind_model(model, config=settings.solver.config,
                             models_dir=str(shipped_models_dir()) if is_model_name(model) else None)
    if bound["note"]:
        log.warning(f"solver {settings.solver.name}: {bound['note']}")
    return bound


def solve_options(settings: ExperimentConfig, bound: Optional[dict] = None) -> dict:
    """Every option of the job's solve, written out (the solver's resolved, under its model's configuration when it
    has one, the experiment's limits and seed)."""
    bound = bound if bound is not None else bound_model(settings)
    return {**resolved_solver(settings.solver, bound and bound["configuration"]), "seed": settings.seed,
            "time_limit": time_limit_of(settings), "clock": settings.clock}


# The first part of the engine's solver names (options.solver_name): the paper's five configurations.
_ENGINE_NAMES = ("CBS", "ICBS", "CBSH-CG", "CBSH-DG", "CBSH2-WDG")


def job_from(settings: ExperimentConfig) -> Job:
    """The solve a (checked) job config describes."""
    map_path = str(resolve_path(settings.map.path, settings.root))
    bound = bound_model(settings)
    model = None if bound is None else bound["name"] if is_model_name(model_of(settings)) else bound["path"]
    options = solve_options(settings, bound)
    # A run is named by what ran. A solver named as the engine names configurations (CBSH2-WDG+T+C+R+CH, ICBS)
    # takes the engine's name of its options, so that an override (solver.area=true) shows in it; a name of the
    # user's own is kept. A learned selector's variant is named as one (ML-S+o0cardinals, ML-S+shortlist5), never
    # in the plain one's place.
    name = settings.solver.name
    if options["selector"] != "linear":
        if name.split("+", 1)[0] in _ENGINE_NAMES:
            name = solver_name(**options)
    else:
        variant = selector_variant(options)
        if variant and not name.endswith(variant):
            name += variant
    return Job(map_path, scen_of(settings), k_of(settings), name, options, model=model)


def job_and_results(cfg: DictConfig) -> tuple[Optional[Job], Path]:
    """The job of a composed config (None for a pipeline) and its results file; used by the sweeper to check
    every job and skip the done ones before launching."""
    settings = settings_of(cfg)
    if settings.pipeline is not None:
        return None, Path(settings.results)
    return job_from(settings), Path(settings.results)


# ---- resolvers usable in the configs -----------------------------------------------------------------------------

def _protocol(name: str, field_name: Optional[str] = None):
    """${protocol:CONSTANT} (e.g. COLLECT_TIME_LIMIT) or ${protocol:MAP,FIELD} (e.g. random,k)."""
    if field_name is None:
        if not name.isupper() or not hasattr(protocol, name):
            raise InputError(f"${{protocol:{name}}}: not a constant of mlcbs.protocol")
        return getattr(protocol, name)
    return getattr(protocol.get(name), field_name)


def _job_minutes(time_limit, by_map=None) -> int:
    """${job_minutes:${time_limit},${time_limit_by_map}}: a cluster job's time for the longest solve, in minutes."""
    limits = [float(time_limit), *(float(v) for v in (by_map or {}).values())]
    return int(math.ceil(max(limits) / 60)) + 10


def _folder_of(path: str) -> str:
    """${folder_of:${results}}: the folder of a results file, where a preset writes its report, so that a sweep run
    into another results file never replaces the tables of the preset's own (results/main/ and the like)."""
    return str(Path(path).parent)


def _suite_grid(name: str) -> list:
    """${suite_grid:movingai}: a benchmark suite's maps and k as sweep blocks (mlcbs.experiments.suites)."""
    from mlcbs.experiments.suites import sweep_grid
    return sweep_grid(name)


for _name, _resolver in (("protocol", _protocol), ("job_minutes", _job_minutes), ("folder_of", _folder_of),
                         ("suite_grid", _suite_grid)):
    if not OmegaConf.has_resolver(_name):
        OmegaConf.register_new_resolver(_name, _resolver)


# ---- the Hydra app ------------------------------------------------------------------------------------------------

def _refuse_unswept_grid(cfg: DictConfig) -> None:
    from hydra.core.hydra_config import HydraConfig
    from hydra.types import RunMode
    if not HydraConfig.initialized():
        return
    hc = HydraConfig.get()
    if hc.mode == RunMode.RUN and hc.sweeper.get("grid"):
        raise InputError(f"experiment={hc.runtime.choices.get('experiment')} is a sweep: run it with --multirun (-m)")


def run_one(cfg: DictConfig) -> str:
    """One job: a pipeline, or one solve appended to the results file unless its key is there already. Returns
    the run's status ('done' when skipped)."""
    _refuse_unswept_grid(cfg)
    settings = settings_of(cfg)
    if settings.pipeline is not None:
        from mlcbs.experiments import presets
        job = None if settings.pipeline != "quickstart" else presets.PipelineJob(
            str(resolve_path(settings.map.path, settings.root)), k_of(settings),
            instance_seeds(settings.instance_set, settings.instances), solve_options(settings))
        return presets.run_pipeline(settings, job)
    job = job_from(settings)
    results = Path(settings.results)
    check_results_file(results)
    key = job.key()
    if is_done(results, key):
        log.info(f"{job.config} {Path(job.map_path).name} {job.scen_name()} k={job.k}: already in {results} "
                 f"(job {key})")
        return "done"
    row = run_job(job)
    if not record(results, row):
        log.info(f"job {key}: written meanwhile by another process; not written twice")
    log.info(f"{row['solver']} {row['map']} {row['scen']} k={row['k']}: {row['status']} cost={row['cost']} "
             f"nodes={row['hl_expanded']} {row['runtime_s']:.3f}s -> {results} (job {key})")
    return str(row["status"])


@hydra.main(version_base=None, config_path=str(config_dir()), config_name="config")
def run(cfg: DictConfig) -> Any:
    try:
        return run_one(cfg)
    except (InputError, OSError) as e:
        from hydra.core.hydra_config import HydraConfig
        from hydra.types import RunMode
        if HydraConfig.initialized() and HydraConfig.get().mode == RunMode.RUN:
            sys.exit(report(e))  # one line and status 2 (bad input) or 4 (cannot write), as the other commands
        raise  # in a sweep the sweeper reports it with the same status (hydra_plugins.mlcbs_hydra.sweeper)


APP_CONFIG_DIR: Optional[str] = None  # set while the app runs: hydra_plugins.mlcbs_hydra.search_path reads it


def main() -> None:
    """The console script. `--config-dir DIR` (`-cd DIR`) makes DIR the main config folder, with the package's
    configs after it (hydra_plugins.mlcbs_hydra.search_path), so that DIR's files add to or override them."""
    global APP_CONFIG_DIR
    faulthandler.enable()  # a crash in the engine prints the Python stack: the job it was running
    APP_CONFIG_DIR = str(config_dir())
    args = sys.argv[1:]
    given = None
    for i, arg in enumerate(args):
        if arg in ("--config-dir", "-cd") and i + 1 < len(args):
            given = Path(args[i + 1]).resolve()
            args[i:i + 2] = ["--config-path", str(given)]
            break
        if arg.startswith("--config-dir="):
            given = Path(arg.split("=", 1)[1]).resolve()
            args[i] = f"--config-path={given}"
            break
    if given is not None:
        try:
            check_config_dir(given)
        except InputError as e:
            sys.exit(report(e))
    sys.argv[1:] = args
    run()


def check_config_dir(folder: Path) -> None:
    """The refusals of mlcbs.files for a user's config folder, before Hydra reads it (which would skip a FIFO,
    hang on a device and end in a traceback on text that is not UTF-8): a folder, whose .yaml files are regular
    UTF-8 YAML files of at most 1 MB."""
    import yaml

    if not folder.is_dir():
        raise InputError(f"{folder}: not a config folder (no such directory)")
    for path in sorted(folder.rglob("*.yaml")):
        text = read_text(path, max_bytes=1 << 20)
        try:
            yaml.safe_load(text)
        except yaml.YAMLError as e:
            mark = getattr(e, "problem_mark", None)
            where = f"{path}:{mark.line + 1}" if mark is not None else str(path)
            raise InputError(f"{where}: not YAML ({getattr(e, 'problem', None) or e})") from None
        except RecursionError:
            raise InputError(f"{path}: not a config (nested too deeply)") from None
        except ValueError as e:  # a number PyYAML cannot convert (an integer of thousands of digits)
            raise InputError(f"{path}: not a config ({e})") from None


if __name__ == "__main__":
    from mlcbs.experiments.experiment import main as _main  # the task function must live in mlcbs.experiments.experiment, not __main__
    _main()

"""Hydra-driven experiments: one solve per job, configured from the repository's `conf/` folder.

    python -m mlcbs.experiment k=30 scen=2                            # one run with the defaults
    python -m mlcbs.experiment --multirun map=room-32-32-4 solver=cbsh2,icbs k=20,25 scen=1,2,3

Groups: `map` (path and scenario pattern), `solver` (heuristic, selector, bypass, model: a shipped model
name or a file; `ml-s` / `ml-o` take the shipped `<map>-ml-s` / `<map>-ml-o` of the map). Every finished
run appends a row to `results` (the stats CSV columns); runs already there are skipped, so re-running a
sweep resumes it. Run from the repository root (relative paths are taken from there), or pass
`--config-dir` yourself.
"""

from __future__ import annotations

import sys
from pathlib import Path

import hydra
from omegaconf import DictConfig

from .benchmarks.runner import Job, append_row, done_keys, run_job
from .files import InputError
from .model_files import is_model_name, load_model, models


def model_of(cfg: DictConfig) -> str:
    """solver.model with `{map}` replaced by the map file's stem: a shipped model name (checked here, so that
    a map without its model is a clear error) or a model file path."""
    map_name = Path(cfg.map.path).stem
    model = str(cfg.solver.model).replace("{map}", map_name)
    if is_model_name(model) and model not in models():
        raise InputError(f"solver {cfg.solver.name}: no shipped model {model} for map {map_name} "
                         f"(shipped: {', '.join(models()) or 'none'})")
    return model


def job_from(cfg: DictConfig) -> Job:
    if cfg.instance_seed is not None:
        scen = f"random:{cfg.instance_seed}"
    elif cfg.map.scen_pattern is None:
        raise ValueError(f"map {cfg.map.path} has no scenario files: set instance_seed")
    else:
        scen = cfg.map.scen_pattern.format(scen=cfg.scen)
    options = {"heuristic": cfg.solver.heuristic, "selector": cfg.solver.selector, "bypass": cfg.solver.bypass,
               "seed": cfg.seed, "time_limit": cfg.time_limit}
    if cfg.solver.model is not None:
        options["linear_weights"] = load_model(model_of(cfg))
    return Job(cfg.map.path, scen, cfg.k, cfg.solver.name, options)


@hydra.main(version_base=None, config_path=None, config_name="config")
def run(cfg: DictConfig) -> None:
    job = job_from(cfg)
    results = Path(cfg.results)
    if job.key() in done_keys(results):
        print(f"{' '.join(job.key())}: already in {results}")
        return
    row = run_job(job)
    append_row(results, row)
    print(f"{row['solver']} {row['map']} {row['scen']} k={row['k']}: {row['status']} cost={row['cost']} "
          f"nodes={row['hl_expanded']} {row['runtime_s']:.3f}s -> {results}")


def main() -> None:
    if not any(a.startswith(("--config-dir", "-cd")) for a in sys.argv[1:]):
        conf = Path.cwd() / "conf"
        if not (conf / "config.yaml").exists():
            sys.exit(f"mlcbs.experiment: {conf / 'config.yaml'} not found; run from the repository root "
                     "or pass --config-dir")
        sys.argv[1:1] = ["--config-dir", str(conf)]
    run()


if __name__ == "__main__":
    main()

"""Moved to mlcbs.runs (the run model shared by Hydra jobs, benchmarks and collection); re-exported here so that
existing imports (`from mlcbs.benchmarks.runner import Job, run_jobs, ...`) keep working."""

from __future__ import annotations

from pathlib import Path

from mlcbs.files import InputError, header_of, read_rows
from mlcbs.runs import (RUN_COLUMNS, SOLVE_DEFAULTS, Job, append_row, check_results_file, default_workers,  # noqa: F401
                        is_done, record, run_in_pool, run_job, run_jobs, run_with_progress)
from mlcbs.runs import done_keys as done_job_keys  # noqa: F401


def done_keys(csv_path: Path) -> set:
    """The (map, scen, k, solver, seed) of the complete rows of a results file, as older versions identified
    runs (a torn last line is not a row). Resuming uses the job keys instead (mlcbs.runs.done_keys): a name
    does not tell apart two runs that differ in an option."""
    header = header_of(csv_path)
    if header is None:
        return set()
    missing = {"map", "scen", "k", "solver", "seed"} - set(header)
    if missing:
        raise InputError(f"{csv_path}: its columns are not those this version writes (missing {sorted(missing)}); "
                         "use a new file")
    return {(r["map"], r["scen"], r["k"], r["solver"], r["seed"]) for r in read_rows(csv_path)}

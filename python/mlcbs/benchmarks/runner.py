"""Runs solver jobs in worker processes and appends one CSV row per finished run, so that an interrupted
benchmark loses nothing and, run again with the same CSV, resumes with the jobs not yet done."""

from __future__ import annotations

import os
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Iterator

import mlcbs
from mlcbs.files import InputError, append_row, header_of, read_rows

RUN_COLUMNS = ["map", "scen", "k", "solver", "seed", "status", "cost", "lower_bound"]


@dataclass(frozen=True)
class Job:
    """One solve. The instance is the first k rows of `scen_path`, or, when `scen_path` is "random:S", k
    start/goal pairs drawn with seed S in the map's largest component (the paper's protocol)."""
    map_path: str
    scen_path: str
    k: int
    config: str                      # a name for the options, written in the `solver` column
    options: dict = field(default_factory=dict, hash=False, compare=False)

    def key(self) -> tuple:
        return (Path(self.map_path).name, self.scen_name(), str(self.k), self.config, str(self.options.get("seed", 0)))

    def scen_name(self) -> str:
        return self.scen_path if self.scen_path.startswith("random:") else Path(self.scen_path).name

    def instance(self) -> mlcbs.Instance:
        if self.scen_path.startswith("random:"):
            return mlcbs.Instance.random(mlcbs.Grid.load(self.map_path), self.k, int(self.scen_path[len("random:"):]))
        return mlcbs.Instance.load(self.map_path, self.scen_path, self.k)


def run_job(job: Job) -> dict:
    """Solves one job; the solution is checked by the independent validator before it is reported."""
    instance = job.instance()
    result = mlcbs.solve(instance, **job.options)
    if result.solved and mlcbs.validate(instance, result.paths) != result.cost:
        raise AssertionError(f"{job.scen_path} k={job.k} {job.config}: validated cost differs from the reported one")
    row = {"map": Path(job.map_path).name, "scen": job.scen_name(), "k": job.k, "solver": job.config,
           "seed": job.options.get("seed", 0), "status": result.status,
           "cost": "" if result.cost is None else result.cost, "lower_bound": result.lower_bound}
    row.update(result.stats)
    return row


def done_keys(csv_path: Path) -> set:
    """The Job.key()s of the runs already in `csv_path` (complete rows only: a torn last line is not done)."""
    header = header_of(csv_path)
    if header is None:
        return set()
    missing = {"map", "scen", "k", "solver", "seed"} - set(header)
    if missing:
        raise InputError(f"{csv_path}: its columns are not those this version writes (missing {sorted(missing)}); "
                         "use a new file")
    return {(r["map"], r["scen"], r["k"], r["solver"], r["seed"]) for r in read_rows(csv_path)}


def run_in_pool(work, items: list, csv_path: Path, workers: int = 1) -> Iterator[dict]:
    """Runs work(item) for every item in worker processes, appending each returned row to `csv_path` as it
    finishes (append_row); yields the rows. On an error, runs not yet started are cancelled."""
    with ProcessPoolExecutor(max_workers=max(1, workers)) as pool:
        futures = [pool.submit(work, item) for item in items]
        try:
            for future in as_completed(futures):
                row = future.result()
                if append_row(csv_path, row):
                    print(f"{csv_path}: cut off a torn last line left by an interrupted write", flush=True)
                yield row
        except BaseException:
            for f in futures:
                f.cancel()
            raise


def run_jobs(jobs: Iterable[Job], csv_path: Path, workers: int = 1) -> Iterator[dict]:
    """Runs the jobs not yet in `csv_path`, appending each row as it finishes; yields the new rows."""
    done = done_keys(csv_path)
    yield from run_in_pool(run_job, [j for j in jobs if j.key() not in done], csv_path, workers)


def run_with_progress(jobs: Iterable[Job], csv_path: Path, workers: int = 1) -> None:
    """run_jobs, printing one line per finished run."""
    for n, row in enumerate(run_jobs(jobs, csv_path, workers), 1):
        print(f"[{n}] {row['solver']:<16} {row['scen']:<36} k={row['k']:<3} {row['status']:<8} "
              f"{row['runtime_s']:.2f}s nodes={row['hl_expanded']}", flush=True)


def default_workers() -> int:
    return max(1, (os.cpu_count() or 1))

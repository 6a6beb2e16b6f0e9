"""The run model shared by Hydra jobs, the benchmark scripts and collection: an InstanceSpec names an instance, a
Job is one solve of it (in this process, or by the executable: Job.executable_args), a row is its result, and a
results file is a CSV of rows appended whole, so that nothing is lost and a rerun resumes. Collection solves an
InstanceSpec with its recorder and its own settings (mlcbs.learning.collect).

    job = Job("maps/paper/random-20-20-25-v1.map", "random:3001", 18, "ML-S", {"time_limit": 60},
              model="random-20-20-25-v1-ml-s")
    job.key()                     # 'a3f...': the hash of job.identity(), its full resolved configuration
    row = run_job(job)            # solve, validate, one dict: the stats CSV columns, then the job's identity
    record(Path("runs.csv"), row) # append unless a row with this key is there already (False then)
    for row in run_jobs(jobs, Path("runs.csv"), workers=2): ...   # the jobs not yet done, in processes

A job's identity is everything that decides its result: the map and scenario files (names and SHA-256 of their
bytes), k, the solver's name, every option of mlcbs.solve (the defaults written out, so that leaving an option
out and giving its default are the same job), the model (the SHA-256 of the file's bytes, or of the weights
when they are given inline; its name or path is recorded, not keyed), the time limit and the package version.
The key is a hash of the identity; the `job_key` column holds it and the `job` column the identity itself (JSON), so the report can tell
apart two runs that differ only in one option. Two jobs with the same key are the same run: a rerun skips it.

Rows are appended by mlcbs.files.append_row (one write under flock, fsync, a torn last line cut off first), and
record() checks under a lock beside the file (`<file>.lock`) that the key is not there yet, so concurrent
processes or cluster jobs that share a results file neither interleave nor duplicate rows. A killed run leaves
at most a torn last line, which is not a row (read_rows, is_done) and is cut off by the next append.
"""

from __future__ import annotations

import contextlib
import fcntl
import functools
import hashlib
import json
import os
import sys
import traceback
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterable, Iterator, Optional

import mlcbs
from mlcbs.files import InputError, append_row, header_of, read_bytes, read_rows, read_text

__all__ = ["InstanceSpec", "Job", "RUN_COLUMNS", "SOLVE_DEFAULTS", "EXTRA_COLUMNS", "columns", "run_job", "record", "is_done",
           "done_keys", "check_results_file", "run_in_pool", "run_jobs", "run_with_progress", "default_workers", "usable_cores",
           "progress_bar", "append_row"]

RUN_COLUMNS = ["map", "scen", "k", "solver", "seed", "status", "cost", "lower_bound"]
# After the solver's statistics: what the report needs (the limit for PAR10, the model) and the job's identity.
EXTRA_COLUMNS = ["time_limit", "model", "model_sha256", "version", "job_key", "job"]

# Every keyword of mlcbs.solve that can change a run (the option table's names; `recorder` is not a job option), with
# the values a job that does not set them runs with and is keyed by: the paper's baseline, CBSH2-WDG, as every job
# was before the front doors' default became the strongest configuration. Fixed here, so that old keys stay valid
# (tests/test_experiment.py checks it against the option table and the baseline's configuration).
SOLVE_DEFAULTS = {"time_limit": 60.0, "node_limit": 0, "seed": 0, "selector": "o0", "heuristic": "wdg",
                  "bypass": True, "pair_node_budget": 16, "memory_limit_mb": 0.0, "linear_weights": (),
                  "o0_when_cardinals": False, "reuse_lookahead": True, "threads": 0, "target": False,
                  "clock": "wall", "corridor": False, "rectangle": False, "shortlist": 0, "clusters": False,
                  "safe_intervals": False, "area": False, "pseudo_corridor": False, "portfolio": False}
# Options added after results were first keyed, with the behaviour every run had before they existed: left out of
# a job's identity while at that value, so that the keys of earlier runs stay valid. The value is fixed here, not
# read from SOLVE_DEFAULTS, so that changing a default later cannot give a new behaviour an old run's key.
# A new option goes here.
LATER_OPTIONS = {"target": False, "clock": "wall", "corridor": False, "rectangle": False, "shortlist": 0,
                 "clusters": False, "safe_intervals": False, "area": False, "pseudo_corridor": False,
                 "portfolio": False}


def sha256_bytes(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


@functools.lru_cache(maxsize=256)
def _file_sha256(path: str, size: int, mtime_ns: int) -> str:
    return sha256_bytes(read_bytes(path))


def file_sha256(path: os.PathLike | str) -> str:
    """SHA-256 of a file's bytes (cached while the file is unchanged); InputError naming a missing file."""
    try:
        st = os.stat(path)
    except OSError as e:
        raise InputError(f"{os.fsdecode(path)}: cannot be read ({e.strerror})") from None
    return _file_sha256(os.fsdecode(path), st.st_size, st.st_mtime_ns)


def weights_sha256(weights) -> str:
    """SHA-256 of a weight vector given inline (its canonical JSON)."""
    return sha256_bytes(json.dumps([float(w) for w in weights]).encode())


def _canonical(value):
    if isinstance(value, (list, tuple)):
        return [_canonical(v) for v in value]
    if isinstance(value, dict):
        return {str(k): _canonical(v) for k, v in value.items()}
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return value
    if isinstance(value, int):
        return int(value)
    if isinstance(value, float):
        return float(value)
    if hasattr(value, "item"):  # numpy scalars
        return _canonical(value.item())
    raise InputError(f"job option value {value!r} is not a number, string, bool or list")


@dataclass(frozen=True)
class InstanceSpec:
    """An instance: the first k rows of `scen_path`, or, when `scen_path` is "random:S", k start/goal pairs drawn
    with seed S in the map's largest component (the paper's protocol; InstanceSpec.random)."""
    map_path: str
    scen_path: str
    k: int

    @classmethod
    def random(cls, map_path: os.PathLike | str, k: int, seed: int) -> "InstanceSpec":
        return cls(os.fspath(map_path), f"random:{int(seed)}", int(k))

    @property
    def seed(self) -> Optional[int]:
        """The seed of a random instance; None for a scenario file's."""
        return int(self.scen_path[len("random:"):]) if self.scen_path.startswith("random:") else None

    @property
    def name(self) -> str:
        """`<map>-k<k>-seed<S>` for a random instance, `<scenario>-k<k>` for a scenario file's."""
        if self.seed is not None:
            return f"{Path(self.map_path).stem}-k{self.k}-seed{self.seed}"
        return f"{Path(self.scen_path).stem}-k{self.k}"

    def scen_name(self) -> str:
        return self.scen_path if self.seed is not None else Path(self.scen_path).name

    def instance(self) -> mlcbs.Instance:
        if self.seed is not None:
            return mlcbs.Instance.random(mlcbs.Grid.load(self.map_path), self.k, self.seed)
        return mlcbs.Instance.load(self.map_path, self.scen_path, self.k)


@dataclass(frozen=True)
class Job(InstanceSpec):
    """One solve of an instance (InstanceSpec). `options` are mlcbs.solve keywords; `model` (a shipped model name or
    a model file) is loaded when the job runs and gives the linear selector's weights."""
    config: str                      # the solver's name, written in the `solver` column
    options: dict = field(default_factory=dict, hash=False, compare=False)
    model: Optional[str] = None

    def solve_options(self) -> dict:
        """The options with every default written out (the weights not included: see identity())."""
        unknown = sorted(set(self.options) - set(SOLVE_DEFAULTS))
        if unknown:
            raise InputError(f"job {self.config}: unknown solve options {unknown} (known: {sorted(SOLVE_DEFAULTS)})")
        return {**SOLVE_DEFAULTS, **self.options}

    def identity(self) -> dict:
        """The full resolved configuration of the run: what its key is made of."""
        options = {k: v for k, v in self.solve_options().items()
                   if not (k in LATER_OPTIONS and v == LATER_OPTIONS[k])}
        weights = options.pop("linear_weights")
        if self.model is not None and len(weights):
            raise InputError(f"job {self.config}: both a model and inline linear_weights")
        model_sha = None
        if self.model is not None:
            from mlcbs.model_files import model_path
            model_sha = file_sha256(model_path(self.model))
        elif len(weights):
            model_sha = weights_sha256(weights)
        instance = {"instance": self.scen_name()}
        if not self.scen_path.startswith("random:"):
            instance["scen_sha256"] = file_sha256(self.scen_path)
        return {"map": Path(self.map_path).name, "map_sha256": file_sha256(self.map_path), **instance,
                "k": int(self.k), "solver": self.config, "options": _canonical(options),
                "model": None if self.model is None else os.fspath(self.model), "model_sha256": model_sha,
                "time_limit": float(options["time_limit"]), "version": mlcbs.__version__}

    def key(self) -> str:
        return key_of(self.identity())

    def executable_args(self) -> list[str]:
        """The `mlcbs` executable's arguments for this job, every option written out as the option table's flag
        (what ran is what the identity says, whatever the executable's defaults); a scenario file's instance only."""
        if self.seed is not None:
            raise InputError(f"job {self.config}: the executable solves scenario files, not {self.scen_path}")
        options = self.solve_options()
        if len(options["linear_weights"]):
            raise InputError(f"job {self.config}: the executable takes a model, not inline linear_weights")
        args = ["-m", self.map_path, "-a", self.scen_path, "-k", str(self.k)]
        for spec in mlcbs.OPTIONS:
            name, value = spec["name"], options[spec["name"]]
            if name == "linear_weights" or (name == "selector" and self.model is not None):
                continue  # --model is the linear selector and its weights
            args.append(f"{spec['flag']}={int(value) if isinstance(value, bool) else value}")
        if self.model is not None:
            args.append(f"--model={self.model}")
        return args


def identity_json(identity: dict) -> str:
    return json.dumps(identity, sort_keys=True, separators=(",", ":"))


def key_of(identity: dict) -> str:
    """The hash of an identity; the model's reference (a name or a path) is left out: its content hash is in."""
    return sha256_bytes(identity_json({k: v for k, v in identity.items() if k != "model"}).encode())[:20]


def run_job(job: Job, log_dir: Optional[Path] = None) -> dict:
    """Solves one job; the solution is checked by the independent validator before it is reported. With
    `log_dir`, the job's identity, its result (or its error) are written to `<log_dir>/<key>.log`."""
    identity = job.identity()
    key = key_of(identity)
    log = None
    if log_dir is not None:
        Path(log_dir).mkdir(parents=True, exist_ok=True)
        log = open(Path(log_dir) / f"{key}.log", "w", encoding="utf-8")
        print(f"job {key}\n{json.dumps(identity, indent=1, sort_keys=True)}", file=log, flush=True)
    try:
        options = job.solve_options()  # every option written out: what ran is what the key says
        if job.model is not None:
            from mlcbs.model_files import load_model
            options["linear_weights"] = load_model(job.model)
        instance = job.instance()
        result = mlcbs.solve(instance, **options)
        if result.solved and mlcbs.validate(instance, result.paths) != result.cost:
            raise AssertionError(f"{job.scen_path} k={job.k} {job.config}: validated cost differs from the reported one")
    except BaseException:
        if log is not None:
            traceback.print_exc(file=log)
            log.close()
        raise
    row = {"map": Path(job.map_path).name, "scen": job.scen_name(), "k": job.k, "solver": job.config,
           "seed": job.solve_options()["seed"], "status": result.status,
           "cost": "" if result.cost is None else result.cost, "lower_bound": result.lower_bound}
    row.update(result.stats)
    row.update({"time_limit": identity["time_limit"], "model": identity["model"] or "",
                "model_sha256": identity["model_sha256"] or "", "version": identity["version"], "job_key": key,
                "job": identity_json(identity)})
    if log is not None:
        print(f"{row['status']} cost={row['cost']} lower_bound={row['lower_bound']} nodes={row['hl_expanded']} "
              f"runtime={row['runtime_s']:.3f}s", file=log)
        log.close()
    return row


@functools.lru_cache(maxsize=1)
def columns() -> tuple:
    """The columns of a row, in order (the solver's statistics are learned from a trivial solve)."""
    grid = mlcbs.Grid.from_rows([".."])
    result = mlcbs.solve(mlcbs.Instance.from_agents(grid, starts=[(0, 0)], goals=[(1, 0)]))
    return tuple(RUN_COLUMNS + list(result.stats) + EXTRA_COLUMNS)


def check_results_file(csv_path: Path) -> None:
    """Refuses (InputError) a results file whose columns are not the ones this version writes, before any work."""
    header = header_of(Path(csv_path))
    if header is not None and tuple(header) != columns():
        differing = sorted(set(header) ^ set(columns()))
        raise InputError(f"{csv_path}: its columns are not those this version writes (differing: {differing}); "
                         "use a new file")


def _complete_text(csv_path: Path) -> str:
    text = read_text(csv_path)
    return text[:text.rfind("\n") + 1]  # a torn last line (no final newline) is not a row


def is_done(csv_path: Path, key: str) -> bool:
    """Whether a complete row with this job key is in the file (a substring search: cheap on large files)."""
    csv_path = Path(csv_path)
    if header_of(csv_path) is None:
        return False
    return f",{key}," in _complete_text(csv_path)


def done_keys(csv_path: Path) -> set:
    """The job keys of the complete rows in `csv_path` (an empty set when it does not exist)."""
    csv_path = Path(csv_path)
    header = header_of(csv_path)
    if header is None:
        return set()
    if "job_key" not in header:
        raise InputError(f"{csv_path}: its columns are not those this version writes (no job_key); use a new file")
    return {r["job_key"] for r in read_rows(csv_path)}


@contextlib.contextmanager
def _locked(csv_path: Path):
    lock = Path(f"{csv_path}.lock")
    lock.parent.mkdir(parents=True, exist_ok=True)
    with open(lock, "a") as f:
        fcntl.flock(f.fileno(), fcntl.LOCK_EX)
        yield


def record(csv_path: Path, row: dict) -> bool:
    """Appends the row unless a row with its job key is already there; returns whether it was written. The check
    and the append hold a lock (`<csv>.lock`), so two processes that ran the same job write it once."""
    csv_path = Path(csv_path)
    with _locked(csv_path):
        if is_done(csv_path, row["job_key"]):
            return False
        if append_row(csv_path, row):
            print(f"{csv_path}: cut off a torn last line left by an interrupted write", file=sys.stderr, flush=True)
    return True


def usable_cores() -> int:
    """The cores this process may use: a SLURM job's allocation (SLURM_CPUS_PER_TASK), else its CPU affinity
    (taskset, a cgroup's cpuset), not the machine's count: a job on 2 of 64 cores runs 2 solves at a time."""
    allocated = os.environ.get("SLURM_CPUS_PER_TASK", "")
    if allocated.isdigit() and int(allocated) > 0:
        return int(allocated)
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):  # no affinity on this platform
        return max(1, os.cpu_count() or 1)


def default_workers() -> int:
    return usable_cores()


def progress_bar(total: int, desc: str):
    """A tqdm bar on stderr (redrawn at most every second on a terminal, every 30 s in a log file)."""
    from tqdm import tqdm
    return tqdm(total=total, desc=desc, unit="run", file=sys.stderr, dynamic_ncols=True,
                mininterval=1.0 if sys.stderr.isatty() else 30.0)


def _default_append(csv_path: Path, row: dict) -> None:
    if append_row(csv_path, row):
        print(f"{csv_path}: cut off a torn last line left by an interrupted write", file=sys.stderr, flush=True)


def run_in_pool(work: Callable, items: list, csv_path: Path, workers: int = 1, desc: str = "runs",
                append: Callable[[Path, dict], object] = _default_append) -> Iterator[dict]:
    """Runs work(item) for every item in worker processes, appending each returned row to `csv_path` as it
    finishes (append_row, or `append`); yields the rows; a progress bar counts them. On an error, the runs not
    yet started are cancelled."""
    items = list(items)
    with progress_bar(len(items), desc) as bar, ProcessPoolExecutor(max_workers=max(1, workers)) as pool:
        futures = [pool.submit(work, item) for item in items]
        try:
            for future in as_completed(futures):
                row = future.result()
                append(csv_path, row)
                bar.update()
                yield row
        except BaseException:
            for f in futures:
                f.cancel()
            raise


def run_jobs(jobs: Iterable[Job], csv_path: Path, workers: int = 1, log_dir: Optional[Path] = None,
             desc: str = "runs") -> Iterator[dict]:
    """Runs the jobs not yet in `csv_path`, appending each row as it finishes; yields the new rows. The file's
    columns are checked first; a job given twice runs once."""
    csv_path = Path(csv_path)
    check_results_file(csv_path)
    done = done_keys(csv_path)
    todo = {}
    for job in jobs:
        key = job.key()
        if key not in done:
            todo.setdefault(key, job)
    work = run_job if log_dir is None else functools.partial(run_job, log_dir=Path(log_dir))
    yield from run_in_pool(work, list(todo.values()), csv_path, workers, desc, append=record)


def run_with_progress(jobs: Iterable[Job], csv_path: Path, workers: int = 1) -> None:
    """run_jobs, printing one line per finished run."""
    from tqdm import tqdm
    for n, row in enumerate(run_jobs(jobs, csv_path, workers), 1):
        tqdm.write(f"[{n}] {row['solver']:<16} {row['scen']:<36} k={row['k']:<3} {row['status']:<8} "
                   f"{row['runtime_s']:.2f}s nodes={row['hl_expanded']}")

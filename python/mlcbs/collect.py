"""Training-data collection (the paper, Section 6): solve instances while following an oracle (O1 by
default) and record every informative CT node, one pair of files per instance, then merge them into one
dataset with qids unique across it.

    python -m mlcbs.collect MAP --k 18 --seeds 1-30 --out data/random-k18 [--time-limit 60] [--workers 2]
    python -m mlcbs.collect --merge data/random-k18 --into data/random-k18-train [--max-nodes 5000]

Instances are the paper's: k start/goal pairs drawn at random in the map's largest connected component,
one per seed. Each instance writes `<name>.svmrank` and `<name>.csv` in the output folder; they appear
only when the instance is finished (written under a `.partial` name first), and `manifest.csv` gets one
row per finished instance, so an interrupted collection resumes with the instances not yet done.
"""

from __future__ import annotations

import argparse
import csv
import io
import os
import random
import sys
from dataclasses import dataclass
from functools import partial
from pathlib import Path
from typing import Iterable, Iterator

import mlcbs

from .benchmarks.runner import run_in_pool
from .errors import reports_input_errors
from .files import InputError, publish, read_rows, read_text


@dataclass(frozen=True)
class CollectJob:
    map_path: str
    k: int
    seed: int

    @property
    def name(self) -> str:
        return f"{Path(self.map_path).stem}-k{self.k}-seed{self.seed}"


def collect_instance(job: CollectJob, out_dir: Path, time_limit: float = 60.0, selector: str = "o1",
                     label_fraction: float = 0.2) -> dict:
    """Solves one instance following `selector`, recording it; returns its manifest row."""
    instance = mlcbs.Instance.random(mlcbs.Grid.load(job.map_path), job.k, job.seed)
    final = {ext: out_dir / f"{job.name}.{ext}" for ext in ("svmrank", "csv")}
    unfinished = {ext: out_dir / f"{job.name}.{ext}.partial" for ext in final}
    for p in unfinished.values():  # left by an interrupted run of this same job
        p.unlink(missing_ok=True)
    with mlcbs.DatasetWriter(str(unfinished["svmrank"]), str(unfinished["csv"]), job.name,
                             label_fraction=label_fraction) as writer:
        result = mlcbs.solve(instance, time_limit=time_limit, selector=selector, recorder=writer, seed=job.seed)
        written, skipped = writer.nodes_written, writer.nodes_skipped
    if result.solved and mlcbs.validate(instance, result.paths) != result.cost:
        raise AssertionError(f"{job.name}: validated cost differs from the reported one")
    for ext in final:
        os.replace(unfinished[ext], final[ext])
    return {"name": job.name, "map": Path(job.map_path).name, "k": job.k, "seed": job.seed, "status": result.status,
            "cost": "" if result.cost is None else result.cost, "nodes_written": written, "nodes_skipped": skipped,
            "runtime_s": result.stats["runtime_s"], "time_oracle_s": result.stats["time_oracle_s"]}


def done_names(out_dir: Path) -> set[str]:
    manifest = out_dir / "manifest.csv"
    if not manifest.exists():
        return set()
    return {row["name"] for row in read_rows(manifest)}


def collect(jobs: Iterable[CollectJob], out_dir: Path, workers: int = 1, **options) -> Iterator[dict]:
    """Collects the jobs not yet in out_dir/manifest.csv, appending a row as each finishes; yields the rows."""
    out_dir.mkdir(parents=True, exist_ok=True)
    todo = [j for j in jobs if j.name not in done_names(out_dir)]
    yield from run_in_pool(partial(collect_instance, out_dir=out_dir, **options), todo, out_dir / "manifest.csv",
                           workers)


def merge(sources: list[Path], into: Path, max_nodes: int | None = None, seed: int = 0) -> int:
    """Concatenates the instance datasets of the `sources` folders into `into`.svmrank / .csv with qids
    1..N in order, optionally keeping a uniform random sample of `max_nodes` nodes. Returns N. The files are
    written under temporary names and appear under their final names only when both are complete."""
    targets = [Path(f"{into}.svmrank"), Path(f"{into}.csv")]
    for t in targets:
        if t.exists():
            raise InputError(f"{t}: already exists; refusing to overwrite it")
    nodes = []  # (svmrank lines, sidecar rows) per node, in instance then qid order
    header = None
    for folder in sources:
        names = sorted(done_names(folder))
        if not names:
            raise InputError(f"{folder}: no finished instances (no manifest.csv rows)")
        for name in names:
            by_qid: dict[str, tuple[list[str], list[list[str]]]] = {}
            svmrank = folder / f"{name}.svmrank"
            for number, line in enumerate(read_text(svmrank).splitlines(keepends=True), 1):
                fields = line.split()
                if len(fields) < 2 or not fields[1].startswith("qid:"):
                    raise InputError(f"{svmrank}:{number}: not an SVMrank line ('label qid:Q ...')")
                by_qid.setdefault(fields[1], ([], []))[0].append(line)
            sidecar_path = folder / f"{name}.csv"
            reader = csv.reader(io.StringIO(read_text(sidecar_path)))
            header = next(reader)
            for row in reader:
                if f"qid:{row[0]}" not in by_qid:
                    raise InputError(f"{sidecar_path}: qid {row[0]} is not in {svmrank.name}")
                by_qid[f"qid:{row[0]}"][1].append(row)
            nodes.extend(by_qid.values())
    if max_nodes is not None and len(nodes) > max_nodes:
        keep = sorted(random.Random(seed).sample(range(len(nodes)), max_nodes))
        nodes = [nodes[i] for i in keep]
    into.parent.mkdir(parents=True, exist_ok=True)
    partial = [Path(f"{t}.partial-{os.getpid()}") for t in targets]
    try:
        with open(partial[0], "x") as svm, open(partial[1], "x", newline="") as side:
            sidecar = csv.writer(side)
            sidecar.writerow(header)
            for qid, (lines, rows) in enumerate(nodes, 1):
                for line in lines:
                    label, _, rest = line.split(" ", 2)
                    svm.write(f"{label} qid:{qid} {rest}")
                for row in rows:
                    sidecar.writerow([qid, *row[1:]])
            for f in (svm, side):
                f.flush()
                os.fsync(f.fileno())
        for p, t in zip(partial, targets):
            publish(p, t)
    finally:
        for p in partial:
            p.unlink(missing_ok=True)
    return len(nodes)


def parse_seeds(text: str) -> list[int]:
    """'1-30' or '1,4,9' or a mix: '1-5,9'."""
    seeds = []
    for part in text.split(","):
        lo, _, hi = part.partition("-")
        seeds.extend(range(int(lo), int(hi or lo) + 1))
    return seeds


@reports_input_errors
def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("map", nargs="?", type=Path)
    p.add_argument("--k", type=int)
    p.add_argument("--seeds", type=parse_seeds, default=parse_seeds("1-30"))
    p.add_argument("--out", type=Path)
    p.add_argument("--time-limit", type=float, default=60.0)
    p.add_argument("--selector", default="o1")
    p.add_argument("--label-fraction", type=float, default=0.2)
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    p.add_argument("--merge", type=Path, nargs="+", help="folders to merge instead of collecting")
    p.add_argument("--into", type=Path, help="with --merge: the dataset path, without extension")
    p.add_argument("--max-nodes", type=int)
    a = p.parse_args(argv)
    if a.merge:
        if a.into is None:
            p.error("--merge needs --into")
        n = merge(a.merge, a.into, a.max_nodes)
        print(f"{a.into}.svmrank, {a.into}.csv: {n} nodes")
        return 0
    if a.map is None or a.k is None or a.out is None:
        p.error("collecting needs MAP, --k and --out")
    jobs = [CollectJob(str(a.map), a.k, s) for s in a.seeds]
    for row in collect(jobs, a.out, a.workers, time_limit=a.time_limit, selector=a.selector,
                       label_fraction=a.label_fraction):
        print(f"{row['name']:<40} {row['status']:<8} nodes={row['nodes_written']} {float(row['runtime_s']):.2f}s",
              flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Training-data collection (the paper, Section 6): solve instances while following an oracle (O1 by
default) and record every informative CT node, one pair of files per instance, then merge them into one
dataset with qids unique across it.

    python -m mlcbs.learning.collect MAP --k 18 --seeds 1-30 --out data/random-k18 [--time-limit 60] [--workers 2]
                            [--max-nodes-per-instance N] [--label-rule paper|authors]
    python -m mlcbs.learning.collect --merge data/random-k18 --into data/random-k18-train [--max-nodes 5000]
                            [--max-per-instance N] [--quota N] [--sample-seed S]

The paper's protocol (mlcbs.protocol: maps, k, seeds, caps and quotas in one place):

    python -m mlcbs.learning.collect --protocol random --set train [--out data/random-train]
    python -m mlcbs.learning.collect --protocol random --set test
    python -m mlcbs.learning.collect --protocol random --training-set ml-s [--data data]   # data/<stem>-ml-s
    python -m mlcbs.learning.collect --protocol random --training-set ml-o                 # the five other maps
    python -m mlcbs.learning.collect --protocol random --training-set test                 # data/<stem>-test
    python -m mlcbs.learning.collect --protocol random --set train --config CBSH2-WDG+T+C+R   # data/random-train-tcr
    python -m mlcbs.learning.collect --protocol random --set train --follow random-20-20-25-v1-ml-s
                                                                       # data/random-train-follow (DAgger)

`--follow MODEL` solves following a learned model instead of the oracle; every conflict is still scored and
labelled by O1, so the data show what O1 would pick in the states the model reaches (mlcbs.learning.protocol_models
--followed trains on both). The manifest names the model and its content's hash.

Instances are the paper's: k start/goal pairs drawn at random in the map's largest connected component,
one per seed. Each instance writes `<name>.svmrank` and `<name>.csv` in the output folder; they appear
only when the instance is finished (mlcbs.DatasetWriter publishes them complete), and `manifest.csv` gets one
row per finished instance, so an interrupted collection resumes with the instances not yet done. The row
records the caps and the label rule used; resuming a folder with other settings is refused.

Caps per instance: `time_limit` (wall clock, the whole solve; `--clock cpu`: CPU seconds) and
`max_nodes_per_instance`, counted in written nodes (informative CT nodes, the queries of the .svmrank file): the
writer writes exactly that many at most and then stops the solve at once, whose status is then `node_limit`. Written nodes are not CT
expansions: every expansion is observed once, plus once more per bypass, and observations whose node has
fewer than two conflicts or equal scores are skipped, so expansions = written + skipped - bypasses (up to
one), and the solver's node_limit would not bound the written count.

Merging with caps and quotas: every source folder (one map's collection) gives at most `quota` nodes and no
instance more than `max_per_instance`. Within a folder the nodes are taken in a seeded random order, each
one unless its instance has given its cap already, until the quota is met: a uniform sample subject to the
caps. An optional `max_nodes` then samples the whole set. The merge reports each instance's share.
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
from typing import Iterable, Iterator, TextIO

import mlcbs

from mlcbs.model_files import model_path
from mlcbs.runs import InstanceSpec, run_in_pool, sha256_bytes, usable_cores
from mlcbs.errors import reports_input_errors
from mlcbs import protocol
from mlcbs.files import InputError, publish, read_bytes, read_rows, read_text


# The settings a manifest row records; a folder is resumed only with the same ones.
SETTINGS = ("selector", "label_rule", "label_fraction", "time_limit", "max_nodes_per_instance", "config", "clock",
            "follow")
# Their values when not given, and in rows written before the setting existed.
DEFAULTS = {"selector": "o1", "label_rule": "paper", "label_fraction": 0.2, "time_limit": 60.0,
            "max_nodes_per_instance": 0, "config": protocol.CONFIGURATION, "clock": "wall", "follow": ""}
LATER_SETTINGS = ("config", "clock", "follow")  # rows written before these existed had their defaults


def row_setting(row: dict, key: str) -> str:
    """A manifest row's setting (LATER_SETTINGS: its default in rows written before it existed; `config` in rows
    written before it, from their `reasoning` column: symmetry reasoning on or off)."""
    if key in row:
        return row[key]
    if key == "config" and "reasoning" in row:
        return protocol.REASONING_CONFIGURATION if row["reasoning"] == "True" else protocol.CONFIGURATION
    return str(DEFAULTS[key])


def followed_name(model: str) -> str:
    """How a manifest names a followed model: its reference and its content's hash (a retrained model of the same
    name is another trajectory)."""
    return f"{model}@{sha256_bytes(read_bytes(model_path(model)))[:12]}"


def collect_instance(job: InstanceSpec, out_dir: Path, time_limit: float = 60.0, selector: str = "o1",
                     label_fraction: float = 0.2, label_rule: str = "paper", max_nodes_per_instance: int = 0,
                     threads: int = 0, config: str = protocol.CONFIGURATION, clock: str = "wall",
                     follow: str = "") -> dict:
    """Solves one random instance (InstanceSpec.random) following `selector`, recording it, and returns its manifest row. `follow` (a model's
    name or file) follows that linear ranker instead (selector 'linear'): the data of the states the learned
    selector reaches, still labelled by O1's scores (DAgger's data; mlcbs.learning.protocol_models --followed). With
    max_nodes_per_instance > 0, at most that many nodes are written and the solve stops once they are
    (status node_limit). `threads` score each node's children (0: all cores); the data do not depend on it.
    `config` is the configuration of the search and of the lookahead that scores the conflicts, one the protocol
    trains under (protocol.CONFIGURATIONS). `clock` is the time limit's ("cpu": the process's CPU seconds, all threads, so
    that what an instance records does not depend on the machine's load; best with threads=1)."""
    if job.seed is None:
        raise InputError(f"{job.scen_path}: collection draws random instances (InstanceSpec.random), one per seed")
    instance = job.instance()
    if (selector == "linear") != bool(follow):
        raise InputError("selector 'linear' is followed with a model (follow=...), and only it")
    # A followed model runs under the collection's configuration: the same model or the map's model trained for it
    # (a model trained for another warns: mlcbs.solve's binding).
    choice = {"model": follow} if follow else {"selector": selector}
    protocol.check_configuration(config)
    final = {ext: out_dir / f"{job.name}.{ext}" for ext in ("svmrank", "csv")}
    for p in final.values():  # a job not in the manifest: its files are left by a run killed before its row
        p.unlink(missing_ok=True)
        for left in out_dir.glob(f"{p.name}.partial-*"):  # the writer's temporaries, left by a killed run
            left.unlink(missing_ok=True)
    # The writer publishes both files at the end of the block, complete, or nothing if the solve fails.
    with mlcbs.DatasetWriter(str(final["svmrank"]), str(final["csv"]), job.name,
                             label_fraction=label_fraction, label_rule=label_rule,
                             max_nodes=max_nodes_per_instance) as writer:
        result = mlcbs.solve(instance, config=config, time_limit=time_limit, **choice, recorder=writer, seed=job.seed,
                             threads=threads, clock=clock)
        written, skipped = writer.nodes_written, writer.nodes_skipped
        if result.solved and mlcbs.validate(instance, result.paths) != result.cost:
            raise AssertionError(f"{job.name}: validated cost differs from the reported one")
    return {"name": job.name, "map": Path(job.map_path).name, "k": job.k, "seed": job.seed, "status": result.status,
            "cost": "" if result.cost is None else result.cost, "nodes_written": written, "nodes_skipped": skipped,
            "hl_expanded": result.stats["hl_expanded"], "runtime_s": result.stats["runtime_s"],
            "time_oracle_s": result.stats["time_oracle_s"], "selector": selector, "label_rule": label_rule,
            "label_fraction": label_fraction, "time_limit": time_limit,
            "max_nodes_per_instance": max_nodes_per_instance, "config": config, "clock": clock,
            "follow": followed_name(follow) if follow else ""}


def done_names(out_dir: Path) -> set[str]:
    manifest = out_dir / "manifest.csv"
    if not manifest.exists():
        return set()
    return {row["name"] for row in read_rows(manifest)}


def check_settings(out_dir: Path, options: dict) -> None:
    """Refuses (InputError) to add instances to a folder collected with other settings (caps, label rule,
    selector): its instances would not form one data set."""
    manifest = out_dir / "manifest.csv"
    if not manifest.exists():
        return
    wanted = {key: str(options.get(key, DEFAULTS[key])) for key in SETTINGS}
    if options.get("follow"):
        wanted["follow"] = followed_name(options["follow"])
    for row in read_rows(manifest):
        for key, value in wanted.items():
            if key in LATER_SETTINGS:
                row[key] = row_setting(row, key)
            if key in row and not _same_setting(row[key], value):
                raise InputError(f"{manifest}: {row['name']} was collected with {key}={row[key]}, not {value}; "
                                 "collect into a new folder")


def check_same_instances(out_dir: Path, jobs: list[InstanceSpec]) -> None:
    """Refuses (InputError) to add instances of another map or k to a folder: one folder is one data set."""
    manifest = out_dir / "manifest.csv"
    if not manifest.exists() or not jobs:
        return
    wanted = {(Path(j.map_path).name, str(j.k)) for j in jobs}
    for row in read_rows(manifest):
        if (row["map"], row["k"]) not in wanted:
            raise InputError(f"{manifest}: {row['name']} is of map {row['map']} with k={row['k']}, not "
                             f"{' or '.join(f'{m} with k={k}' for m, k in sorted(wanted))}; collect into a new folder")


def _same_setting(a: str, b: str) -> bool:
    try:
        return float(a) == float(b)
    except ValueError:
        return a == b


def collect(jobs: Iterable[InstanceSpec], out_dir: Path, workers: int = 1, **options) -> Iterator[dict]:
    """Collects the jobs not yet in out_dir/manifest.csv, appending a row as each finishes; yields the rows.
    `options` go to collect_instance; a folder collected with other settings is refused (check_settings)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    check_settings(out_dir, options)
    jobs = list(jobs)
    check_same_instances(out_dir, jobs)
    todo = [j for j in jobs if j.name not in done_names(out_dir)]
    yield from run_in_pool(partial(collect_instance, out_dir=out_dir, **options), todo, out_dir / "manifest.csv",
                           workers)


@dataclass
class Share:
    """What one instance gives to a merged set."""
    folder: str
    instance: str
    available: int   # nodes in its dataset
    taken: int       # nodes in the merged set


def _read_folder(folder: Path) -> tuple[list[tuple[str, list]], list[str] | None, list[dict]]:
    """The finished instances of a collection folder, by name, each with its nodes ((svmrank lines, sidecar
    rows) in qid order), the sidecar header, and the manifest rows."""
    manifest = folder / "manifest.csv"
    rows = list(read_rows(manifest)) if manifest.exists() else []
    names = sorted({row["name"] for row in rows})
    if not names:
        raise InputError(f"{folder}: no finished instances (no manifest.csv rows)")
    instances, header = [], None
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
        instance_header = next(reader, None)
        if instance_header is None:
            raise InputError(f"{sidecar_path}: empty (no header)")
        if header is not None and instance_header != header:  # e.g. instances recorded before and after a new column
            raise InputError(f"{sidecar_path}: its columns differ from those of {folder / names[0]}.csv "
                             f"({','.join(instance_header)} against {','.join(header)})")
        header = instance_header
        for row in reader:
            if not row or f"qid:{row[0]}" not in by_qid:
                raise InputError(f"{sidecar_path}: qid {row[0] if row else '(empty row)'} is not in {svmrank.name}")
            by_qid[f"qid:{row[0]}"][1].append(row)
        instances.append((name, list(by_qid.values())))
    return instances, header, rows


REASONING_COLUMN = "reasoning"  # the sidecar's last column since it was added: how each conflict is split


UNKNOWN_REASONING = "unknown"  # the column's value for a folder collected with reasoning before it existed


def _with_reasoning_column(instances: list, header: list[str], rows: list[dict]) -> tuple:
    """A folder recorded before the sidecar had its `reasoning` column, merged with newer ones: collected without
    symmetry reasoning, every conflict was split plainly, so the column is 'none' on every row. Collected with
    reasoning, the split is not in the sidecar (the reasoning features, normalised per node, do not always tell
    it), so the column says 'unknown' (mlcbs.learning.accuracy then reads O0's order from the features, which is exact
    within a node). Training does not read the column."""
    if REASONING_COLUMN in header:
        return instances, header, rows
    reasoned = any(row_setting(row, "config") != protocol.CONFIGURATION for row in rows)
    split = UNKNOWN_REASONING if reasoned else "none"
    upgraded = [(name, [(lines, [[*r, split] for r in sidecar]) for lines, sidecar in nodes])
                for name, nodes in instances]
    return upgraded, [*header, REASONING_COLUMN], rows


def _check_one_label_rule(rows_by_folder: list[tuple[Path, list[dict]]]) -> None:
    """A merged set must have one labelling: refuses folders whose manifests name different label rules or
    fractions (rows of older versions, without these columns, used the paper's rule)."""
    seen: dict[tuple[str, str], str] = {}
    for folder, rows in rows_by_folder:
        for row in rows:
            fraction = row.get("label_fraction", "")
            key = (row.get("label_rule") or "paper", str(float(fraction)) if fraction else "?")
            seen.setdefault(key, f"{folder}/{row['name']}")
    if len({rule for rule, _ in seen}) > 1 or len({f for _, f in seen if f != "?"}) > 1:
        raise InputError("the sources mix label rules or fractions: " +
                         "; ".join(f"{where}: rule {rule}, fraction {f}" for (rule, f), where in sorted(seen.items())))


def select(instances: list[tuple[str, int]], quota: int | None, max_per_instance: int | None,
           rng: random.Random) -> list[list[int]]:
    """For one folder's instances (name, number of nodes): the indices of the nodes taken from each, sorted.
    Nodes are visited in a random order and each is taken unless its instance has given max_per_instance,
    until `quota` are taken (everything the caps allow when they allow less)."""
    if quota is None and max_per_instance is None:
        return [list(range(n)) for _, n in instances]
    order = [(i, j) for i, (_, n) in enumerate(instances) for j in range(n)]
    rng.shuffle(order)
    taken: list[list[int]] = [[] for _ in instances]
    total = 0
    for i, j in order:
        if quota is not None and total >= quota:
            break
        if max_per_instance is not None and len(taken[i]) >= max_per_instance:
            continue
        taken[i].append(j)
        total += 1
    return [sorted(t) for t in taken]


def merge(sources: list[Path], into: Path, max_nodes: int | None = None, seed: int = 0,
          max_per_instance: int | None = None, quota: int | None = None, log: TextIO | None = None,
          shares: list[Share] | None = None) -> int:
    """Concatenates the instance datasets of the `sources` folders into `into`.svmrank / .csv with qids
    1..N in order (folder, instance name, qid) and returns N. Sampling, all seeded by `seed` and
    deterministic: each folder gives at most `quota` nodes, no instance more than `max_per_instance`
    (select()); then, optionally, a uniform random sample of `max_nodes` of the whole. Each instance's share
    (nodes available, taken, % of the merged set) is printed to `log` and appended to `shares` if given.
    The files are written under temporary names and appear under their final names only when both are
    complete; an existing file is never overwritten (InputError), nor are folders that mix label rules merged."""
    for name, value in (("max_nodes", max_nodes), ("max_per_instance", max_per_instance), ("quota", quota)):
        if value is not None and (isinstance(value, bool) or not isinstance(value, int) or value < 1):
            raise InputError(f"{name} must be a positive integer, got {value!r}")
    if not sources:
        raise InputError("nothing to merge: no source folders")
    if len({Path(f).resolve() for f in sources}) < len(sources):
        raise InputError("a source folder is given twice: its nodes would be counted twice")
    targets = [Path(f"{into}.svmrank"), Path(f"{into}.csv")]
    for t in targets:
        if t.exists():
            raise InputError(f"{t}: already exists; refusing to overwrite it")
    nodes = []       # (svmrank lines, sidecar rows) per node, in folder, instance, then qid order
    owners = []      # the index in `found` of each node's instance
    found: list[Share] = []
    header = None
    manifests = []
    read = [_read_folder(Path(folder)) for folder in sources]
    if len({tuple(h) for _, h, _ in read}) > 1:
        read = [_with_reasoning_column(*r) for r in read]
    for index, (folder, (instances, folder_header, rows)) in enumerate(zip(sources, read)):
        manifests.append((Path(folder), rows))
        if header is not None and folder_header != header:
            raise InputError(f"{folder}: its sidecar columns differ from those of {sources[0]}")
        header = folder_header
        picks = select([(name, len(n)) for name, n in instances], quota, max_per_instance,
                       random.Random(seed * 1_000_003 + index))
        for (name, instance_nodes), pick in zip(instances, picks):
            found.append(Share(str(folder), name, len(instance_nodes), 0))
            nodes.extend(instance_nodes[j] for j in pick)
            owners.extend([len(found) - 1] * len(pick))
    _check_one_label_rule(manifests)
    if max_nodes is not None and len(nodes) > max_nodes:
        keep = sorted(random.Random(seed).sample(range(len(nodes)), max_nodes))
        nodes = [nodes[i] for i in keep]
        owners = [owners[i] for i in keep]
    for o in owners:
        found[o].taken += 1
    if shares is not None:
        shares.extend(found)
    if log is not None:
        print_shares(found, log, quota)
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


def print_shares(shares: list[Share], out: TextIO, quota: int | None = None) -> None:
    """One line per instance (nodes available, taken, % of the merged set), a total per folder, and a warning
    for a folder whose caps left it short of its quota."""
    total = sum(s.taken for s in shares) or 1
    width = max([len(s.instance) for s in shares] + [8])
    print(f"{'instance':<{width}} {'available':>9} {'taken':>6} {'share':>7}", file=out)
    for folder in dict.fromkeys(s.folder for s in shares):
        mine = [s for s in shares if s.folder == folder]
        for s in mine:
            print(f"{s.instance:<{width}} {s.available:>9} {s.taken:>6} {100 * s.taken / total:>6.2f}%", file=out)
        taken = sum(s.taken for s in mine)
        print(f"{'= ' + folder:<{width}} {sum(s.available for s in mine):>9} {taken:>6} {100 * taken / total:>6.2f}%",
              file=out)
        if quota is not None and taken < quota:
            print(f"warning: {folder}: {taken} nodes, short of the quota of {quota} (too few nodes under the "
                  "per-instance cap)", file=out)


DAGGER_SUFFIX = "-dagger"  # the merged ML-S set with the followed model's states


def set_name(name: str, kind: str, config: str = protocol.CONFIGURATION, followed: bool = False) -> str:
    """A merged protocol set's name under the data folder: the model's (`<stem>-ml-s[-tcr]`, ...), `-dagger` added
    for ML-S with the followed model's states."""
    if followed and kind != "ml-s":
        raise InputError(f"{kind}: only ML-S is trained on the states its own model reaches (followed)")
    return protocol.get(name).model(kind, config) + (DAGGER_SUFFIX if followed else "")


def protocol_jobs(name: str, which: str, root: os.PathLike | str | None = None,
                  config: str = protocol.CONFIGURATION) -> list[InstanceSpec]:
    """The collection jobs of a protocol map's training or test set (mlcbs.protocol), at the k of the collections
    under `config` (with or without symmetry reasoning)."""
    if which not in protocol.COLLECTED_SETS:
        raise InputError(f"set '{which}' is not collected: one of {', '.join(protocol.COLLECTED_SETS)} "
                         "(validation and evaluation instances are for solving runs)")
    m = protocol.get(name)
    map_file = str(m.map_file(root))
    return [InstanceSpec.random(map_file, m.collected_k(config), s) for s in m.seeds(which)]


def protocol_options() -> dict:
    """The collection caps of the protocol, as collect() options."""
    return {"time_limit": protocol.COLLECT_TIME_LIMIT,
            "max_nodes_per_instance": protocol.COLLECT_MAX_NODES_PER_INSTANCE}


def build_training_set(name: str, kind: str, data: os.PathLike | str = "data", into: Path | None = None,
                       seed: int = protocol.MERGE_SEED, max_per_instance: int | None = None,
                       log: TextIO | None = None, shares: list[Share] | None = None,
                       config: str = protocol.CONFIGURATION, followed: bool = False) -> tuple[Path, int]:
    """Merges a protocol data set from the collected folders under `data` (`<data>/<short>-train`, ...):
    kind 'ml-s': ML_S_NODES nodes from the map's own training set; 'ml-o': ML_O_NODES_PER_MAP from each of the
    five other maps' training sets; 'test': the map's whole test set. Each with the protocol's per-instance
    cap unless `max_per_instance` is given. Written to `into` (default `<data>/<model name>` or
    `<data>/<stem>-test`); returns (into, nodes). The folders and the set are those of the collections under
    `config` (named with its suffix, mlcbs.protocol). `followed` (ML-S only): also ML_S_NODES nodes of the training
    instances collected following the learned model (`<short>-train-follow`, DAgger's aggregated set), into
    `<data>/<model name>-dagger`."""
    m = protocol.get(name)
    default = set_name(name, kind, config, followed)
    if kind == "ml-s":
        sources, quota = [m.folder("train", data, config)], protocol.ML_S_NODES
        if followed:
            sources.append(m.folder("train", data, config, follow=True))
        cap = max_per_instance or protocol.ML_S_MAX_PER_INSTANCE
    elif kind == "ml-o":
        sources = [o.folder("train", data, config) for o in protocol.others(name)]
        quota, cap = protocol.ML_O_NODES_PER_MAP, max_per_instance or protocol.ML_O_MAX_PER_INSTANCE
    else:
        sources, quota, cap = [m.folder("test", data, config)], None, max_per_instance
    into = Path(into) if into is not None else Path(data) / default
    n = merge(sources, into, seed=seed, max_per_instance=cap, quota=quota, log=log, shares=shares)
    return into, n


def training_set(name: str, kind: str, data: os.PathLike | str = "data", config: str = protocol.CONFIGURATION,
                 followed: bool = False) -> Path:
    """The merged protocol set's .svmrank (build_training_set's default place), merged first if it is not there. A
    merge is deterministic, so one published meanwhile by another process (two model searches started at once)
    is the same set and is taken."""
    path = Path(data) / f"{set_name(name, kind, config, followed)}.svmrank"
    if not path.is_file():
        try:
            build_training_set(name, kind, data, config=config, followed=followed)
        except InputError:
            if not path.is_file():
                raise
    return path


def parse_seeds(text: str) -> list[int]:
    """'1-30' or '1,4,9' or a mix: '1-5,9'."""
    seeds = []
    for part in text.split(","):
        lo, _, hi = part.partition("-")
        seeds.extend(range(int(lo), int(hi or lo) + 1))
    return seeds


def _positive(text: str) -> int:
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be a positive integer, got {text}")
    return value


def add_config_argument(parser: argparse.ArgumentParser, what: str) -> None:
    """--config: one of the protocol's configurations (with --protocol, the folders, sets and models named with
    its suffix)."""
    names = ", ".join(f"{c} ({s or 'no suffix'})" for c, s in protocol.CONFIGURATIONS.items())
    parser.add_argument("--config", choices=list(protocol.CONFIGURATIONS), default=protocol.CONFIGURATION,
                        metavar="NAME", help=f"{what}: {names}; default {protocol.CONFIGURATION}")


def _count(text: str) -> int:
    value = int(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be 0 (no cap) or more, got {text}")
    return value


@reports_input_errors
def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("map", nargs="?", type=Path)
    p.add_argument("--k", type=int)
    p.add_argument("--seeds", type=parse_seeds)
    p.add_argument("--out", type=Path)
    p.add_argument("--time-limit", type=float, help="seconds per instance (default 60, the protocol's with --protocol)")
    p.add_argument("--max-nodes-per-instance", type=_count,
                   help="stop recording and solving an instance once it has written this many nodes (0: no cap; "
                        f"default 0, {protocol.COLLECT_MAX_NODES_PER_INSTANCE} with --protocol)")
    p.add_argument("--selector", help="the selector followed (default o1)")
    p.add_argument("--follow", metavar="MODEL", default="",
                   help="follow this model (a shipped name or a .json file) instead of --selector: the states the "
                        "learned selector reaches, labelled by O1 (DAgger); with --protocol, into <folder>-follow")
    p.add_argument("--label-fraction", type=float, default=0.2)
    p.add_argument("--label-rule", choices=["paper", "authors"], default="paper",
                   help="paper: top label-fraction with ties (default); authors: top 10%% with ties, capped at "
                        "label-fraction")
    p.add_argument("--workers", type=int, default=usable_cores(), help="instances collected at once (default: the "
                   "cores this process may use)")
    p.add_argument("--threads", type=_count, help="threads per instance scoring each node's children (default: the "
                                                  "cores left per worker); the data do not depend on it")
    p.add_argument("--protocol", metavar="MAP", help=f"a protocol map: {', '.join(protocol.SHORT_NAMES)}")
    p.add_argument("--set", choices=list(protocol.COLLECTED_SETS), help="with --protocol: the instances to collect")
    p.add_argument("--instances", type=_positive, help="with --protocol: only the set's first N seeds (a folder "
                                                       "collected in parts resumes with the rest)")
    p.add_argument("--training-set", choices=["ml-s", "ml-o", "test"],
                   help="with --protocol: merge that set from the collected folders under --data")
    p.add_argument("--data", type=Path, default=Path("data"), help="with --protocol: the folder of collections")
    p.add_argument("--merge", type=Path, nargs="+", help="folders to merge instead of collecting")
    p.add_argument("--into", type=Path, help="the merged dataset's path, without extension")
    p.add_argument("--max-nodes", type=_positive, help="merge: a uniform sample of this many nodes of the whole")
    p.add_argument("--max-per-instance", type=_positive, help="merge: at most this many nodes from any one instance")
    p.add_argument("--quota", type=_positive, help="merge: at most this many nodes from each source folder")
    p.add_argument("--sample-seed", type=int, default=protocol.MERGE_SEED, help="merge: the sampling seed")
    p.add_argument("--clock", choices=["wall", "cpu"], default="wall",
                   help="the time limit's clock (cpu: the process's CPU seconds, independent of the machine's load)")
    add_config_argument(p, "collect under this configuration")
    a = p.parse_args(argv)
    if a.protocol is not None and a.training_set is not None:
        into, n = build_training_set(a.protocol, a.training_set, a.data, a.into, a.sample_seed, a.max_per_instance,
                                     log=sys.stdout, config=a.config)
        print(f"{into}.svmrank, {into}.csv: {n} nodes")
        return 0
    if a.merge:
        if a.into is None:
            p.error("--merge needs --into")
        n = merge(a.merge, a.into, a.max_nodes, a.sample_seed, a.max_per_instance, a.quota, log=sys.stdout)
        print(f"{a.into}.svmrank, {a.into}.csv: {n} nodes")
        return 0
    if a.follow and a.selector not in (None, "linear"):
        p.error("--follow follows a model: it needs no --selector")
    selector = "linear" if a.follow else a.selector or "o1"
    options = {"selector": selector, "label_fraction": a.label_fraction, "label_rule": a.label_rule,
               "config": a.config, "clock": a.clock, "follow": a.follow}
    if a.protocol is not None:
        if a.set is None:
            p.error("--protocol needs --set (to collect) or --training-set (to merge)")
        if a.map is not None or a.k is not None or a.seeds is not None:
            p.error("--protocol sets the map, --k and --seeds itself")
        jobs = protocol_jobs(a.protocol, a.set, config=a.config)[:a.instances]
        out = a.out or protocol.get(a.protocol).folder(a.set, a.data, a.config, follow=bool(a.follow))
        options.update(protocol_options())
    else:
        if a.map is None or a.k is None or a.out is None:
            p.error("collecting needs MAP, --k and --out (or --protocol and --set)")
        if a.instances is not None:
            p.error("--instances counts a protocol set's seeds: without --protocol, give --seeds")
        jobs = [InstanceSpec.random(str(a.map), a.k, s) for s in (a.seeds or parse_seeds("1-30"))]
        out = a.out
        options.update(time_limit=60.0, max_nodes_per_instance=0)
    if a.time_limit is not None:
        options["time_limit"] = a.time_limit
    if a.max_nodes_per_instance is not None:
        options["max_nodes_per_instance"] = a.max_nodes_per_instance
    threads = a.threads if a.threads is not None else max(1, usable_cores() // max(1, a.workers))
    for row in collect(jobs, out, a.workers, threads=threads, **options):
        print(f"{row['name']:<40} {row['status']:<10} nodes={row['nodes_written']} {float(row['runtime_s']):.2f}s",
              flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""How fast is training-data collection? Recorded CT nodes per minute per map, baseline against fast, on
fixed instances, with a check that both wrote byte-identical datasets.

    python -m mlcbs.benchmarks.collection [--maps city game ...] [--nodes 40] [--time-limit 600]

Each map's instance is the paper's (random start/goal pairs in the largest component, the map's collection
k, seed 1). The run follows O1 and records every node, as collection does, until `--nodes` CT nodes are
expanded (a node limit, so both configurations record the same nodes). The baseline is the search with
one thread and no reuse of low-level searches across nodes; the fast one uses the reuse and `--threads`.
Prints, per map: nodes observed and written, minutes, written nodes per minute, the speedup, and whether
the two datasets are identical.
"""

from __future__ import annotations

import argparse
import filecmp
import sys
import tempfile
import time
from pathlib import Path

import mlcbs

from .. import protocol

def record(instance: mlcbs.Instance, files: Path, name: str, nodes: int, time_limit: float, **options) -> dict:
    with mlcbs.DatasetWriter(f"{files}.svmrank", f"{files}.csv", name) as writer:
        start = time.monotonic()
        result = mlcbs.solve(instance, time_limit=time_limit, node_limit=nodes, selector="o1", recorder=writer,
                             **options)
        seconds = time.monotonic() - start
        return {"status": result.status, "seconds": seconds, "written": writer.nodes_written,
                "observed": writer.nodes_written + writer.nodes_skipped}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--maps", nargs="+", default=list(protocol.SHORT_NAMES), choices=list(protocol.SHORT_NAMES))
    p.add_argument("--nodes", type=int, default=40, help="CT nodes expanded per run")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--time-limit", type=float, default=600)
    p.add_argument("--threads", type=int, default=0, help="0: all cores")
    a = p.parse_args(argv)
    print(f"{'map':<10} {'k':>4} {'config':<9} {'status':<10} {'observed':>8} {'written':>7} {'minutes':>8} "
          f"{'written/min':>11} {'speedup':>7}  identical")
    with tempfile.TemporaryDirectory() as tmp:
        for short in a.maps:
            k = protocol.get(short).k
            instance = mlcbs.Instance.random(mlcbs.Grid.load(protocol.get(short).map_file()), k, a.seed)
            runs = {}
            for config, options in (("baseline", {"reuse_lookahead": False, "threads": 1}),
                                    ("fast", {"threads": a.threads})):
                runs[config] = record(instance, Path(tmp) / f"{short}-{config}", short, a.nodes, a.time_limit,
                                      **options)
            same = all(filecmp.cmp(Path(tmp) / f"{short}-baseline.{ext}", Path(tmp) / f"{short}-fast.{ext}",
                                   shallow=False) for ext in ("svmrank", "csv"))
            for config, r in runs.items():
                rate = 60 * r["written"] / r["seconds"]
                speedup = runs["baseline"]["seconds"] / r["seconds"]
                print(f"{short:<10} {k:>4} {config:<9} {r['status']:<10} {r['observed']:>8} {r['written']:>7} "
                      f"{r['seconds'] / 60:>8.2f} {rate:>11.1f} {speedup:>6.2f}x  {'yes' if same else 'NO'}",
                      flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())

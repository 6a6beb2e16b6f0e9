"""Model selection by search, not by imitation: train one ranker per C on a map's training set, then pick the
C and label fraction whose model searches best (fewest CT nodes) on the map's validation instances, and report
both criteria. Other label fractions relabel the collected data from the O1 scores of its sidecar CSV
(mlcbs.learning.ranker.relabel), with the collection's own labelling function; the test set is relabelled alike.

    python -m mlcbs.experiments.select_model --protocol random [--C 0.001 0.01 0.1 1 10] [--label-fractions 0.1 0.2 0.5]
                                 [--label-ties equal|o0] [--time-limit 20] [--k K] [--instances N] [--o0-when-cardinals] [--followed]
                                 [--config CBSH2-WDG+T+C+R+CH] [--out DIR]

The training set is `<data>/<map>-ml-s`, or with --followed DAgger's `<data>/<map>-ml-s-dagger`
(mlcbs.learning.protocol_models), merged from the collected folders when not there yet, and the imitation metrics come
from `<data>/<map>-test`. The validation instances are the protocol's validation seeds (disjoint from
training, test and evaluation) at the map's collection k (or --k), each solve limited to
--time-limit CPU seconds. With --o0-when-cardinals, every model is also tried with that option (O0 picks at the
nodes with two or more cardinal conflicts), a second policy to choose from. For each C it prints the test set's
swapped pairs and top-pick accuracy (imitation), and the solved count and mean CT nodes expanded on the
validation instances solved by every model and by O0 (under CBSH2-WDG unless --config), with the geometric
mean of each model's ratio to O0's CT nodes there (search). The chosen model is the one with the lowest geometric-mean ratio among the
models that solve the most: the measure the evaluation reports (`mlcbs.experiments.report`'s ratios), under which every
instance counts once, where the mean CT nodes (the choice before) follow the few hardest instances. `--instances N`
uses the first N validation seeds. `--label-ties o0` ranks conflicts of equal O1 score by O0's order for the labels,
as the O1 oracle picks among them (mlcbs.learning.ranker.relabel); with a small fraction (0.01) only O1's own pick is
labelled 1. Models are written to --out as `<map>-ml-s-C<C>-f<fraction>[-ties-o0].json`. With --config (one of
mlcbs.protocol.CONFIGURATIONS), the sets collected under it (`<data>/<map>-ml-s-tcrch`, ...) train models that
search under it, against its own O0 run as the baseline.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from mlcbs import protocol
from mlcbs._core import configurations
from mlcbs.learning.collect import add_config_argument, training_set
from mlcbs.runs import Job, run_job
from mlcbs.errors import reports_input_errors
from mlcbs.files import InputError
from mlcbs.model_files import Provenance, save_model
from mlcbs.learning.ranker import LABEL_TIES, instance_of_qid, load_svmrank, metrics, relabel, train
from mlcbs.experiments.report import log_ratios


def search_figures(map_path: Path, k: int, weights: list | None, time_limit: float, seeds,
                   o0_when_cardinals: bool = False, config: str = protocol.CONFIGURATION) -> list[dict]:
    """One validated solve per validation seed (the runner's run_job) under `config`, with its O0 or the linear
    model, on the CPU clock (the choice does not depend on what else the machine runs)."""
    options = {**configurations()[config], "time_limit": time_limit, "clock": "cpu"}
    if weights is not None:
        options.update(selector="linear", linear_weights=weights, o0_when_cardinals=o0_when_cardinals)
    rows = [run_job(Job(str(map_path), f"random:{s}", k, "validation", options)) for s in seeds]
    return [{"solved": r["status"] == "optimal", "nodes": r["hl_expanded"], "runtime_s": r["runtime_s"]} for r in rows]


def ratio_to_baseline(runs: list[dict], baseline: list[dict], common: list[int]) -> float:
    """The geometric mean of a model's CT nodes over the baseline's on the common instances (nan without any)."""
    if not common:
        return float("nan")
    return float(np.exp(log_ratios([runs[i]["nodes"] for i in common], [baseline[i]["nodes"] for i in common], 1.0).mean()))


def label_change(data, relabelled) -> float:
    """The share of conflicts whose label differs from the collected one."""
    return float(np.mean(data.y != relabelled.y))


@reports_input_errors
def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--protocol", required=True, choices=list(protocol.SHORT_NAMES))
    p.add_argument("--C", type=float, nargs="+", default=[0.001, 0.01, 0.1, 1.0, 10.0])
    p.add_argument("--label-fractions", type=float, nargs="+", default=[0.2],
                   help="label fractions to try (the data are relabelled from their O1 scores; collected with 0.2)")
    p.add_argument("--label-ties", choices=LABEL_TIES, default="equal",
                   help="equal O1 scores: equal labels (the paper's) or ranked by O0's order (o0), as O1 picks")
    p.add_argument("--data", type=Path, default=Path("data"))
    p.add_argument("--time-limit", type=float, default=20.0, help="CPU seconds per validation solve")
    p.add_argument("--k", type=int, help="agents in the validation instances (default: the map's collection k)")
    p.add_argument("--instances", type=int, help="solve the first N validation seeds (default: all of them)")
    p.add_argument("--o0-when-cardinals", action="store_true",
                   help="also try every model with o0_when_cardinals (O0's pick at nodes with >= 2 cardinal conflicts)")
    p.add_argument("--followed", action="store_true",
                   help="train on the set with the followed model's states (<map>-ml-s-dagger, mlcbs.learning.protocol_models)")
    p.add_argument("--out", type=Path, default=Path("data/models"))
    add_config_argument(p, "train on the sets collected under this configuration and search under it")
    a = p.parse_args(argv)
    m = protocol.get(a.protocol)
    seeds = list(protocol.seeds("validation"))
    if a.instances is not None:
        if not 1 <= a.instances <= len(seeds):
            raise InputError(f"--instances must be between 1 and {len(seeds)}, the validation seeds, not {a.instances}")
        seeds = seeds[:a.instances]
    train_path = training_set(a.protocol, "ml-s", a.data, a.config, followed=a.followed)
    test_path = training_set(a.protocol, "test", a.data, a.config)
    collected_train, collected_test = load_svmrank(train_path), load_svmrank(test_path)
    k = a.k or m.collected_k(a.config)
    policies = [False, True] if a.o0_when_cardinals else [False]
    results = {a.config: search_figures(m.map_file(), k, None, a.time_limit, seeds, config=a.config)}
    imitation = {}
    for fraction in a.label_fractions:
        train_data = relabel(collected_train, train_path, fraction, ties=a.label_ties)
        test_data = relabel(collected_test, test_path, fraction, ties=a.label_ties)
        print(f"label fraction {fraction:g}: {100 * label_change(collected_train, train_data):.2f}% of the training "
              f"labels and {100 * label_change(collected_test, test_data):.2f}% of the test labels differ from the collected ones; "
              f"{100 * float(np.mean(train_data.y)):.1f}% of the training conflicts are labelled 1", flush=True)
        for c in a.C:
            weights, settings = train(train_data, c=c)
            imitation[(fraction, c)] = metrics(test_data, weights, instance_of_qid(test_path))
            for hybrid in policies:
                results[(fraction, c, hybrid)] = search_figures(m.map_file(), k, [float(w) for w in weights],
                                                                a.time_limit, seeds, hybrid, a.config)
            ties = "" if a.label_ties == "equal" else f"-ties-{a.label_ties}"
            out = a.out / f"{train_path.stem}-C{c:g}-f{fraction:g}{ties}.json"
            if not out.exists():
                save_model(out, weights, settings, {"train": metrics(train_data, weights), "test": imitation[(fraction, c)]},
                           provenance=Provenance(maps=[m.stem], k=m.collected_k(a.config), seeds=protocol.seeds("train"),
                                                 C=c, label_fraction=fraction, label_ties=a.label_ties),
                           configuration=a.config)
    n = len(seeds)
    common = [i for i in range(n) if all(runs[i]["solved"] for runs in results.values())]
    print(f"{m.short} k={k}: {n} validation instances, {len(common)} solved by every model")
    print(f"{'model':<26} {'test swapped %':>14} {'test top pick %':>15} {'solved':>7} {'mean CT nodes':>14} "
          f"{'CT nodes / O0':>16} {'mean runtime s':>14}")
    best = None
    for name, runs in results.items():
        solved = sum(r["solved"] for r in runs)
        nodes = float(np.mean([runs[i]["nodes"] for i in common])) if common else float("nan")
        ratio = ratio_to_baseline(runs, results[a.config], common)
        secs = float(np.mean([runs[i]["runtime_s"] for i in common])) if common else float("nan")
        im = imitation.get(name[:2]) if not isinstance(name, str) else None
        sw = f"{100 * im['swapped_pairs']:.2f}" if im else "-"
        tp = f"{100 * im['top_pick_accuracy']:.2f}" if im else "-"
        label = name if isinstance(name, str) else f"f={name[0]:g} C={name[1]:g}" + (" o0cardinals" if name[2] else "")
        print(f"{label:<26} {sw:>14} {tp:>15} {solved:>3}/{len(runs):<3} {nodes:>14.1f} {ratio:>15.3f}x {secs:>14.3f}")
        key = (solved, -ratio if common else 0.0)
        if not isinstance(name, str) and (best is None or key > best[0]):
            best = (key, name)
    if best is not None:
        by_imitation = min(imitation, key=lambda key: imitation[key]["swapped_pairs"])
        print(f"chosen by search: label fraction {best[1][0]:g}, C={best[1][1]:g}"
              f"{', o0_when_cardinals' if best[1][2] else ''}; by imitation (fewest swapped pairs): label fraction "
              f"{by_imitation[0]:g}, C={by_imitation[1]:g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

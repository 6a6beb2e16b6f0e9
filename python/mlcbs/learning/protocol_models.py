"""The protocol's models (mlcbs.protocol) from the collected data, in one command per map:

    python -m mlcbs.learning.protocol_models --protocol random [--kinds ml-s ml-o] [--data data]
                                    [--out python/mlcbs/shipped_models] [--C 0.01] [--label-fraction 0.2]
                                    [--label-ties equal|o0]
                                    [--config CBSH2-WDG+T+C+R+CH] [--followed]

For each kind it merges the training set (`<data>/<map>-ml-s` from the map's own `<data>/<map>-train`, or
`-ml-o` from the five other maps' training folders, with the protocol's quotas and caps) and the map's test
set (`<data>/<map>-test`), unless they are there already; trains the ranker (mlcbs.learning.ranker.train) at C, on
labels recomputed for `--label-fraction` when it is not the collected one, or with `--label-ties o0` (conflicts
of equal O1 score ranked by O0's order, as the O1 oracle picks; mlcbs.learning.ranker.relabel); and writes
`<out>/<model name>.json`. The provenance is read, not typed: maps, k and seeds from the protocol, and the
collection's oracle, time limit, node cap and label fraction from the manifests of the folders the set was
merged from (which must agree). An existing model file is never overwritten. With --config, from the collections
under that configuration (`<data>/<map>-train-tcr` for CBSH2-WDG+T+C+R, ...: mlcbs.protocol.CONFIGURATIONS), into
`<model name><suffix>.json`, a model that runs under that configuration.

DAgger (--followed, ML-S): a model imitates O1 on the states O1 visits, but searches through the states it
reaches itself, where its mistakes compound. Collecting the training instances again following the model
(`python -m mlcbs.learning.collect --protocol MAP --set train --follow <stem>-ml-s`, into `<data>/<map>-train-follow`;
every conflict still labelled by O1's scores) and training on both folders (ML_S_NODES nodes from each) teaches it
what O1 would do where it goes. The model file keeps its name; its provenance lists the followed model.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from mlcbs._core import configurations
from mlcbs import protocol
from mlcbs.learning.collect import SETTINGS, add_config_argument, row_setting, training_set
from mlcbs.errors import reports_input_errors
from mlcbs.files import InputError, read_rows
from mlcbs.model_files import Provenance, save_model
from mlcbs.learning.ranker import LABEL_TIES, data_set, instance_of_qid, load_svmrank, metrics, relabel, train

SHIPPED = Path(__file__).resolve().parents[1] / "shipped_models"


TRAJECTORY = ("selector", "follow")  # what a followed-model (DAgger) folder differs in from the oracle's


def collection_settings(folders: list[Path], followed: list[Path] = ()) -> dict:
    """The settings every instance of these collected folders was recorded with (their manifests). The `followed`
    folders (collected following a learned model) must agree in all but the trajectory; their models are listed
    under 'followed'."""
    one = _one_setting_each(folders)
    if followed:
        theirs = _one_setting_each(list(followed))
        differ = {key: (one.get(key), theirs.get(key)) for key in SETTINGS
                  if key not in TRAJECTORY and one.get(key) != theirs.get(key)}
        if differ:
            raise InputError(f"{', '.join(map(str, followed))}: collected with other settings than "
                             f"{', '.join(map(str, folders))}: {differ}")
        one["followed"] = [theirs["follow"]]
    return one


def _one_setting_each(folders: list[Path]) -> dict:
    seen: dict[str, set] = {key: set() for key in SETTINGS}
    for folder in folders:
        manifest = folder / "manifest.csv"
        if not manifest.is_file():
            raise InputError(f"{manifest}: not found; collect it first (python -m mlcbs.learning.collect --protocol ...)")
        for row in read_rows(manifest):
            for key, values in seen.items():
                # A row written before a later setting existed was collected at its default.
                values.add(row_setting(row, key))
    mixed = {key: sorted(values) for key, values in seen.items() if len(values) > 1}
    if mixed:
        raise InputError(f"{', '.join(map(str, folders))}: collected with different settings {mixed}")
    one = {key: next(iter(values)) for key, values in seen.items() if values}
    if one.get("label_rule", "paper") != "paper":
        raise InputError(f"{folders[0]}: collected with label rule {one['label_rule']}; these models use the paper's")
    return one


def reasoning_of(config: str) -> dict | None:
    """The symmetry reasoning a configuration searches with, as the provenance records it (None: none)."""
    options = configurations()[config]
    on = {name: options[name] for name in ("target", "corridor", "pseudo_corridor", "rectangle", "area")}
    return on if any(on.values()) else None


def train_model(name: str, kind: str, data: Path, out: Path, c: float, label_fraction: float | None,
                config: str = protocol.CONFIGURATION, followed: bool = False, label_ties: str = "equal") -> Path:
    m = protocol.get(name)
    model_name = m.model(kind, config)
    target = out / f"{model_name}.json"
    if target.exists():
        raise InputError(f"{target}: already exists; refusing to overwrite it")
    sources = [m] if kind == "ml-s" else protocol.others(name)
    settings = collection_settings([s.folder("train", data, config) for s in sources],
                                   [m.folder("train", data, config, follow=True)] if followed else [])
    if settings["config"] != config:
        raise InputError(f"{m.folder('train', data, config)}: collected under {settings['config']}, not {config}")
    collected_fraction = float(settings["label_fraction"])
    paths = {which: training_set(name, which, data, config, followed=followed and which == kind)
             for which in (kind, "test")}
    fraction = collected_fraction if label_fraction is None else label_fraction
    train_data, test_data = load_svmrank(paths[kind]), load_svmrank(paths["test"])
    if fraction != collected_fraction or label_ties != "equal":
        train_data = relabel(train_data, paths[kind], fraction, ties=label_ties)
        test_data = relabel(test_data, paths["test"], fraction, ties=label_ties)
    weights, training = train(train_data, c=c)
    training["train"] = str(paths[kind])
    found = {"train": metrics(train_data, weights), "test": metrics(test_data, weights, instance_of_qid(paths["test"]))}
    provenance = Provenance(
        maps=[s.stem for s in sources],
        k=m.collected_k(config) if kind == "ml-s" else {s.stem: s.collected_k(config) for s in sources},
        seeds=protocol.seeds("train") if kind == "ml-s" else {s.stem: protocol.seeds("train") for s in sources},
        oracle=settings["selector"], followed=settings.get("followed"), time_limit_s=float(settings["time_limit"]),
        clock=settings["clock"],
        node_limit=int(settings["max_nodes_per_instance"]) or None, label_fraction=fraction, label_ties=label_ties, C=c,
        sampling={"max_nodes": (2 if followed else 1) * protocol.ML_S_NODES if kind == "ml-s" else None,
                  "per_map": protocol.ML_O_NODES_PER_MAP if kind == "ml-o" else None,
                  "max_per_instance": protocol.ML_S_MAX_PER_INSTANCE if kind == "ml-s" else protocol.ML_O_MAX_PER_INSTANCE,
                  "pairs_per_query": training["pairs_per_query"], "seed": protocol.MERGE_SEED},
        train=data_set(paths[kind], train_data, found["train"]), test=data_set(paths["test"], test_data, found["test"]),
        reasoning=reasoning_of(config))
    save_model(target, weights, training, found, provenance=provenance, configuration=config)
    print(f"{target}: trained on {found['train']['queries']} nodes ({100 * float(np.mean(train_data.y)):.1f}% of the "
          f"conflicts labelled 1); test ({found['test']['queries']} nodes): swapped pairs "
          f"{100 * found['test']['swapped_pairs']:.2f}%, top pick {100 * found['test']['top_pick_accuracy']:.2f}%")
    return target


@reports_input_errors
def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--protocol", required=True, choices=list(protocol.SHORT_NAMES))
    p.add_argument("--kinds", nargs="+", default=["ml-s", "ml-o"], choices=["ml-s", "ml-o"])
    p.add_argument("--data", type=Path, default=Path("data"))
    p.add_argument("--out", type=Path, default=SHIPPED)
    p.add_argument("--C", type=float, default=0.01)
    p.add_argument("--label-fraction", type=float, help="default: the collected one")
    p.add_argument("--label-ties", choices=LABEL_TIES, default="equal",
                   help="equal O1 scores: equal labels (the paper's) or ranked by O0's order (o0), as O1 picks")
    add_config_argument(p, "from the collections under this configuration, a model for it")
    p.add_argument("--followed", action="store_true",
                   help="ML-S: also from the training instances collected following the current model "
                        "(<map>-train-follow: mlcbs.learning.collect --follow), DAgger's aggregated set (<stem>-ml-s-dagger)")
    a = p.parse_args(argv)
    if a.followed and a.kinds != ["ml-s"]:
        p.error("--followed trains ML-S only: give --kinds ml-s")
    for kind in a.kinds:
        train_model(a.protocol, kind, a.data, a.out, a.C, a.label_fraction, a.config, a.followed, a.label_ties)
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""The paper's Table 2: how well ML-S and ML-O rank the conflicts of each map's test set, beside the paper.

    python -m mlcbs.learning.accuracy [--data data] [--maps random room ...] [--models DIR] [--out results/table2/table2.md]
                             [--config CBSH2-WDG+T+C+R]

For every protocol map (mlcbs.protocol) whose test set has been collected and merged
(`python -m mlcbs.learning.collect --protocol MAP --set test`, then `--training-set test`: the CT nodes that O1
visits on the map's 20 test instances, as in the paper) and for each of its models (`<map>-ml-s`,
`<map>-ml-o`, shipped or in --models), prints the fraction of swapped pairs (a tie counts as swapped, as in
the paper and SVMrank) and the top-pick accuracy, each as the mean over test nodes (the paper's) and the mean
over instances (each instance's node mean counted once), with the paper's values beside them. Two references
come from the test set alone: the mean share of a node's conflicts labelled 1 (what a random pick's top-pick
accuracy would be) and the top-pick accuracy of O0's order (cardinal first, then semi-cardinal, then the
earliest). A map without a test set or a model is listed as such. With --config, the models and test sets
of the collections under that configuration (`<map>-ml-s-tcr`, `<map>-test-tcr` for CBSH2-WDG+T+C+R; mlcbs.protocol).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from mlcbs import protocol
from mlcbs.errors import reports_input_errors
from mlcbs.files import InputError, read_csv_table, write_new
from mlcbs.model_files import load_model, model_path
from mlcbs.learning.o0_order import SIDECAR_COLUMNS, o0_keys
from mlcbs.learning.collect import add_config_argument
from mlcbs.learning.ranker import instance_of_qid, load_svmrank, metrics

# Table 2 of the paper (percent), per model (trained on the same map, ML-S; on the other maps, ML-O) and map.
PAPER_SWAPPED = {
    "ML-S": {"game": 4.40, "random": 10.89, "maze": 4.50, "room": 12.58, "warehouse": 5.78, "city": 2.89},
    "ML-O": {"game": 7.45, "random": 19.64, "maze": 21.98, "room": 15.24, "warehouse": 6.08, "city": 7.66},
}
PAPER_TOP_PICK = {
    "ML-S": {"game": 60.16, "random": 69.03, "maze": 87.69, "room": 67.56, "warehouse": 84.93, "city": 83.05},
    "ML-O": {"game": 53.13, "random": 50.44, "maze": 49.90, "room": 66.80, "warehouse": 86.85, "city": 78.57},
}


def references(test: Path, data=None) -> dict:
    """What a ranking gets without learning, on a test set (its sidecar CSV): the mean share of a node's conflicts
    labelled 1 (a random pick's top-pick accuracy) and the top-pick accuracy of O0's order (cardinal, then
    semi-cardinal; within a class target conflicts, then corridor ones, then the rest; then the earliest, then the
    first listed). `data`: the test set already loaded (load_svmrank), if it is."""
    import pandas as pd

    sidecar = test.with_suffix(".csv")
    if not sidecar.is_file():
        return {}
    df = o0_keys(read_csv_table(sidecar, usecols=lambda c: c in SIDECAR_COLUMNS | {"label"}), test, data)
    o0_pick = df.sort_values(["qid", "order", "reasoning_order", "t", "conflict"]).groupby("qid").head(1)
    return {"labelled_share": float(df.groupby("qid")["label"].mean().mean()),
            "o0_top_pick": float(o0_pick["label"].mean())}


def table(data: Path, maps: list[str], models_dir: Path | None, config: str = protocol.CONFIGURATION) -> list[dict]:
    rows = []
    for short in maps:
        m = protocol.get(short)
        test = data / f"{m.model('test', config)}.svmrank"
        test_data = load_svmrank(test) if test.is_file() else None  # once, for the references and both models
        refs = references(test, test_data) if test_data is not None else {}
        for kind, name in (("ML-S", m.model("ml-s", config)), ("ML-O", m.model("ml-o", config))):
            row = {"map": short, "model": kind, "paper_swapped": PAPER_SWAPPED[kind][short],
                   "paper_top_pick": PAPER_TOP_PICK[kind][short], **refs}
            ref = models_dir / f"{name}.json" if models_dir is not None else name
            try:
                if not Path(model_path(ref)).is_file():  # a path is returned as it is, found or not
                    raise InputError(f"{ref}: no such model file")
            except ValueError:
                rows.append({**row, "missing": f"no model {name}"})
                continue
            if test_data is None:
                rows.append({**row, "missing": f"no test set {test}"})
                continue
            found = metrics(test_data, load_model(ref), instance_of_qid(test))
            rows.append({**row, **found})
    return rows


def markdown(rows: list[dict]) -> str:
    lines = ["| map | model | test nodes | instances | swapped % (nodes) | swapped % (instances) | paper swapped % "
             "| top pick % (nodes) | top pick % (instances) | paper top pick % | labelled % | O0 top pick % |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    pct = lambda r, key: f"{100 * r[key]:.2f}" if key in r else ""  # noqa: E731
    for r in rows:
        if "missing" in r:
            lines.append(f"| {r['map']} | {r['model']} | {r['missing']} | | | | {r['paper_swapped']:.2f} | | | "
                         f"{r['paper_top_pick']:.2f} | {pct(r, 'labelled_share')} | {pct(r, 'o0_top_pick')} |")
            continue
        lines.append(f"| {r['map']} | {r['model']} | {r['queries']} | {r.get('instances', '')} | "
                     f"{100 * r['swapped_pairs']:.2f} | {100 * r.get('swapped_pairs_per_instance', float('nan')):.2f} | "
                     f"{r['paper_swapped']:.2f} | {100 * r['top_pick_accuracy']:.2f} | "
                     f"{100 * r.get('top_pick_accuracy_per_instance', float('nan')):.2f} | {r['paper_top_pick']:.2f} | "
                     f"{pct(r, 'labelled_share')} | {pct(r, 'o0_top_pick')} |")
    return "\n".join(lines)


@reports_input_errors
def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--data", type=Path, default=Path("data"), help="the folder of merged test sets")
    p.add_argument("--maps", nargs="+", default=list(protocol.SHORT_NAMES), choices=list(protocol.SHORT_NAMES))
    p.add_argument("--models", type=Path, help="a folder of <map>-ml-s.json / -ml-o.json (default: the shipped)")
    p.add_argument("--out", type=Path, help="also write the table (Markdown) here; refuses an existing file")
    add_config_argument(p, "the models and test sets of the collections under this configuration")
    a = p.parse_args(argv)
    if a.out is not None and a.out.exists():   # before the work, not after it
        raise InputError(f"{a.out}: already exists; refusing to overwrite it (move it or give another --out)")
    text = markdown(table(a.data, a.maps, a.models, a.config))
    print(text)
    if a.out is not None:
        write_new(a.out, text + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""A linear conflict ranker (RankSVM) trained on SVMrank data, its metrics, and its model file.

    python -m mlcbs.ranker TRAIN.svmrank --out model.json [--test TEST.svmrank] [--C 0.01] [--pairs-per-query 50]

Training follows SVMrank's pairwise formulation: within each query (CT node), every pair of a conflict
labelled 1 and one labelled 0 gives a difference vector that should score positive. A LinearSVC without
intercept is fitted on the differences (and their mirror images), each query's pairs weighted by
1 / (its pair count) and C scaled by 1 / (number of queries), which is SVMrank's objective. Queries with
many pairs are subsampled to `pairs_per_query` (seeded).

The model file (JSON) records the feature schema version and names, the weights, the training settings
and metrics; `load_model` refuses a file made for another feature schema.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from sklearn.datasets import load_svmlight_file
from sklearn.svm import LinearSVC

import mlcbs
from mlcbs.errors import reports_input_errors
from mlcbs.files import InputError, read_text


@dataclass
class RankData:
    x: np.ndarray      # (conflicts, features)
    y: np.ndarray      # labels, 1 = among the oracle's best
    qid: np.ndarray    # query (CT node) of each row; rows of a query are contiguous

    def queries(self):
        starts = np.flatnonzero(np.r_[True, self.qid[1:] != self.qid[:-1]])
        ends = np.r_[starts[1:], len(self.qid)]
        return zip(starts, ends)


def load_svmrank(path: Path) -> RankData:
    try:
        x, y, qid = load_svmlight_file(str(path), n_features=len(mlcbs.feature_names()), query_id=True)
    except (ValueError, OSError) as e:
        raise InputError(f"{path}: not SVMrank data with {len(mlcbs.feature_names())} features ({e})") from None
    return RankData(np.asarray(x.todense()), y.astype(int), qid)


def pairwise(data: RankData, pairs_per_query: int, seed: int) -> tuple[np.ndarray, np.ndarray, int]:
    """Difference vectors (better - worse), their sample weights, and the number of queries with pairs."""
    rng = np.random.default_rng(seed)
    diffs, weights, queries = [], [], 0
    for lo, hi in data.queries():
        good = np.flatnonzero(data.y[lo:hi] == 1) + lo
        bad = np.flatnonzero(data.y[lo:hi] == 0) + lo
        if len(good) == 0 or len(bad) == 0:
            continue
        pairs = np.array(np.meshgrid(good, bad)).T.reshape(-1, 2)
        if len(pairs) > pairs_per_query:
            pairs = pairs[rng.choice(len(pairs), pairs_per_query, replace=False)]
        diffs.append(data.x[pairs[:, 0]] - data.x[pairs[:, 1]])
        weights.append(np.full(len(pairs), 1.0 / len(pairs)))
        queries += 1
    if queries == 0:
        raise ValueError("no query has both a conflict labelled 1 and one labelled 0")
    return np.vstack(diffs), np.concatenate(weights), queries


def train(data: RankData, c: float = 0.01, pairs_per_query: int = 50, seed: int = 0) -> tuple[np.ndarray, dict]:
    d, w, queries = pairwise(data, pairs_per_query, seed)
    x = np.vstack([d, -d])
    y = np.r_[np.ones(len(d)), -np.ones(len(d))]
    svm = LinearSVC(C=c / queries, fit_intercept=False, loss="hinge", dual=True, max_iter=20000, random_state=seed)
    svm.fit(x, y, sample_weight=np.r_[w, w] / 2)
    settings = {"C": c, "pairs_per_query": pairs_per_query, "seed": seed, "queries": queries, "pairs": len(d)}
    return svm.coef_.ravel(), settings


def metrics(data: RankData, weights: np.ndarray) -> dict:
    """The paper's Table 2: mean fraction of swapped (better, worse) pairs per node, and top-pick accuracy
    (the highest-scored conflict, first on ties, is labelled 1)."""
    scores = data.x @ weights
    swapped, top, n = [], [], 0
    for lo, hi in data.queries():
        s, y = scores[lo:hi], data.y[lo:hi]
        good, bad = s[y == 1], s[y == 0]
        if len(good) == 0 or len(bad) == 0:
            continue
        diff = good[:, None] - bad[None, :]
        swapped.append(((diff < 0).sum() + 0.5 * (diff == 0).sum()) / diff.size)
        top.append(y[np.argmax(s)] == 1)
        n += 1
    return {"queries": n, "swapped_pairs": float(np.mean(swapped)) if n else float("nan"),
            "top_pick_accuracy": float(np.mean(top)) if n else float("nan")}


def save_model(path: Path, weights: np.ndarray, settings: dict, metrics_by_set: dict) -> None:
    if path.exists():
        raise ValueError(f"{path}: already exists; refusing to overwrite it")
    model = {"schema_version": mlcbs.FEATURE_SCHEMA_VERSION, "feature_names": mlcbs.feature_names(),
             "weights": [float(v) for v in weights], "training": settings, "metrics": metrics_by_set}
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "x") as f:
        json.dump(model, f, indent=1)


def load_model(path: Path) -> list[float]:
    """The weights of a model file, for solve(..., selector='linear', linear_weights=...). A file that is not
    a model of this feature schema, or has weights of the wrong number or not finite, is an InputError."""
    try:
        model = json.loads(read_text(path))
        version, names, weights = model["schema_version"], model["feature_names"], model["weights"]
    except (json.JSONDecodeError, KeyError, TypeError) as e:
        raise InputError(f"{path}: not a model file ({e})") from None
    if version != mlcbs.FEATURE_SCHEMA_VERSION or names != mlcbs.feature_names():
        raise InputError(f"{path}: made for feature schema {version}, this build uses "
                         f"{mlcbs.FEATURE_SCHEMA_VERSION} (features differ)")
    if not isinstance(weights, list) or len(weights) != len(names):
        raise InputError(f"{path}: {len(weights) if isinstance(weights, list) else 'no list of'} weights for "
                         f"{len(names)} features")
    bad = [i + 1 for i, v in enumerate(weights)
           if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v)]
    if bad:
        raise InputError(f"{path}: weights {bad[:5]} are not finite numbers")
    return [float(v) for v in weights]


@reports_input_errors
def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("train", type=Path)
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--test", type=Path)
    p.add_argument("--C", type=float, default=0.01)
    p.add_argument("--pairs-per-query", type=int, default=50)
    p.add_argument("--seed", type=int, default=0)
    a = p.parse_args(argv)
    if a.out.exists():
        p.error(f"{a.out}: already exists; refusing to overwrite it")
    data = load_svmrank(a.train)
    weights, settings = train(data, a.C, a.pairs_per_query, a.seed)
    settings["train"] = str(a.train)
    found = {"train": metrics(data, weights)}
    if a.test:
        found["test"] = metrics(load_svmrank(a.test), weights)
    save_model(a.out, weights, settings, found)
    for name, m in found.items():
        print(f"{name}: {m['queries']} nodes, swapped pairs {m['swapped_pairs']:.3f}, "
              f"top-pick accuracy {m['top_pick_accuracy']:.3f}")
    top = np.argsort(-np.abs(weights))[:8]
    print("largest weights: " + ", ".join(f"{i + 1}:{mlcbs.feature_names()[i]}={weights[i]:+.3f}" for i in top))
    return 0


if __name__ == "__main__":
    sys.exit(main())

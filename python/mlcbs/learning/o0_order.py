"""O0's order of a data set's conflicts, read from its sidecar CSV: cardinal, then semi-cardinal, then
non-cardinal; within a class target conflicts, then corridor ones, then the rest; then the earliest (o0_key in
conflict_selector.hpp). Table 2's O0 reference (mlcbs.learning.accuracy) and the labels that break O1's ties as the O1
oracle does (mlcbs.learning.ranker.relabel with ties="o0") both rank by it."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from mlcbs.learning.collect import UNKNOWN_REASONING
from mlcbs.files import InputError

SIDECAR_COLUMNS = {"qid", "conflict", "cardinality", "t", "reasoning"}  # what o0_keys reads
CARDINALITY_ORDER = {"cardinal": 0, "semi": 1, "non": 2}
REASONING_ORDER = {"target": 0, "corridor": 1, "pseudo_corridor": 2, "rectangle": 2, "area": 2, "none": 2}
_TARGET_FEATURE, _CORRIDOR_FEATURE = 68, 69  # is_target_reasoning, is_corridor (feature schema 2, 1-based)


def reasoning_rank(df, svmrank: Path, data=None):
    """Each conflict's place in O0's order within its class: from the sidecar's `reasoning` column, or, for a
    sidecar written before it, from the data set's reasoning features. Those are normalised per node, so a
    feature equal on all of a node's conflicts reads 0 there; the rank is then equal within the node too, and
    O0's order over the node is the same. Rows whose column says 'unknown' (merged from such a sidecar,
    mlcbs.learning.collect) are ranked from the features too. `data`: the data set already loaded, if it is."""
    column = df["reasoning"] if "reasoning" in df else None
    if column is not None and not (column == UNKNOWN_REASONING).any():
        return column.map(REASONING_ORDER).to_numpy()
    if data is None:
        from mlcbs.learning.svmrank_data import load_svmrank
        data = load_svmrank(svmrank)
    if len(data.qid) != len(df):
        raise InputError(f"{svmrank.with_suffix('.csv')}: {len(df)} rows, but {svmrank} has {len(data.qid)} conflicts")
    target, corridor = data.x[:, _TARGET_FEATURE - 1] > 0, data.x[:, _CORRIDOR_FEATURE - 1] > 0
    from_features = np.where(target, 0, np.where(corridor, 1, 2))
    if column is None:
        return from_features
    known = (column != UNKNOWN_REASONING).to_numpy()
    return np.where(known, column.map(REASONING_ORDER).fillna(2).to_numpy(), from_features)


def o0_keys(df, svmrank: Path, data=None):
    """df (the sidecar's rows, with SIDECAR_COLUMNS) with O0's sort keys added as columns `order` (the class) and
    `reasoning_order`; with `t`, sorting a node's rows by these three gives O0's order."""
    df["order"] = df["cardinality"].map(CARDINALITY_ORDER)
    df["reasoning_order"] = reasoning_rank(df, svmrank, data)
    return df

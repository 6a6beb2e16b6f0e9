"""Training data: a solve following O1 records every informative node as an SVMrank query with a sidecar."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

import mlcbs
from conftest import REPO, solve_optimal

PAPER_MAPS = REPO / "maps" / "paper"


def paper_instance(v=1, i=1, k=18):
    return mlcbs.Instance.load(str(PAPER_MAPS / f"random-20-20-25-v{v}.map"),
                               str(PAPER_MAPS / f"random-20-20-25-v{v}-test{i}.scen"), k)


def read_svmrank(path):
    labels, qids, rows = [], [], []
    for line in path.read_text().splitlines():
        head, qid, *pairs = line.split()
        labels.append(int(head))
        qids.append(int(qid.removeprefix("qid:")))
        indices = [int(p.split(":")[0]) for p in pairs]
        assert indices == list(range(1, len(mlcbs.feature_names()) + 1))
        rows.append([float(p.split(":")[1]) for p in pairs])
    return np.array(labels), np.array(qids), np.array(rows)


def test_recording_an_o1_search(tmp_path):
    svm, side = tmp_path / "train.svmrank", tmp_path / "train.csv"
    with mlcbs.DatasetWriter(str(svm), str(side), "v1-test1", first_qid=11) as writer:
        r = solve_optimal(paper_instance(), 2_000, selector="o1", recorder=writer)  # finishes in 22 CT nodes
        assert writer.nodes_written > 0
        written, next_qid = writer.nodes_written, writer.next_qid
    labels, qids, x = read_svmrank(svm)
    meta = pd.read_csv(side)
    assert len(meta) == len(labels) and (meta["label"].to_numpy() == labels).all()
    assert (meta["qid"].to_numpy() == qids).all() and set(qids) == set(range(11, next_qid)) and len(set(qids)) == written
    assert ((x >= 0) & (x <= 1)).all()  # normalised per node
    for qid, q in meta.groupby("qid"):
        scores = q["o1_score"].replace("inf", np.inf).astype(float)
        assert len(q) >= 2 and scores.nunique() > 1        # informative nodes only
        assert q["label"].sum() >= 1
        assert (q.loc[scores == scores.max(), "label"] == 1).all()          # the best are always labelled 1
        assert q["label"].sum() <= max(0.2 * len(q), (scores == scores.max()).sum())
        # The search followed O1, so the conflict it chose has the best score and label 1.
        assert q["chosen"].sum() == 1 and q.loc[q["chosen"] == 1, "label"].item() == 1
    assert r.stats["time_oracle_s"] > 0


def test_recording_does_not_change_the_optimum_and_follows_any_selector(tmp_path):
    inst = paper_instance(2, 3)
    plain = solve_optimal(inst, 2_000)  # finishes in 65 CT nodes
    with mlcbs.DatasetWriter(str(tmp_path / "a.svm"), str(tmp_path / "a.csv"), "v2-test3") as writer:
        r = solve_optimal(inst, 2_000, recorder=writer)  # O0 search, O1 scores recorded
    assert r.cost == plain.cost and writer.nodes_written + writer.nodes_skipped >= r.stats["hl_expanded"]


def test_existing_files_are_never_overwritten(tmp_path):
    existing = tmp_path / "old.svmrank"
    existing.write_text("keep me\n")
    with pytest.raises(ValueError, match="refusing to overwrite"):
        mlcbs.DatasetWriter(str(existing), str(tmp_path / "new.csv"), "x")
    assert existing.read_text() == "keep me\n" and not (tmp_path / "new.csv").exists()
    with pytest.raises(ValueError, match="commas"):
        mlcbs.DatasetWriter(str(tmp_path / "a"), str(tmp_path / "b"), "a,b")

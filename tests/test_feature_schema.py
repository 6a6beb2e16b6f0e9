"""Feature schema 2: the paper's 67 features, then 5 of symmetry reasoning (target, corridor, rectangle, corridor
length, rectangle area). Schema-1 models and data keep working and give what they gave before schema 2."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from sklearn.datasets import dump_svmlight_file, load_svmlight_file

import mlcbs
from mlcbs.learning import ranker
from mlcbs.model_files import SCHEMA_FEATURES

REPO = Path(__file__).resolve().parents[1]
MAPS = REPO / "maps" / "movingai"
ALL_REASONING = dict(target=True, corridor=True, rectangle=True)


def instance(name: str, k: int, scen: int) -> mlcbs.Instance:
    return mlcbs.Instance.load(str(MAPS / f"{name}.map"), str(MAPS / f"{name}-random-{scen}.scen"), k)


def test_schema_2_extends_schema_1():
    names = mlcbs.feature_names()
    assert mlcbs.FEATURE_SCHEMA_VERSION == 2 and SCHEMA_FEATURES == {1: 67, 2: 72} == {1: 67, 2: len(names)}
    shipped = json.loads(Path(mlcbs.read_model("room-32-32-4-ml-s").path).read_text())
    assert shipped["schema_version"] == 1 and shipped["feature_names"] == names[:67]


# CT nodes and low-level expansions of the room ML-S model (a schema-1 file) with the build before schema 2
# (measured with it: the model's 67 weights, the search with and without target reasoning). With target reasoning,
# the low level's bound for cells closed by VertexFrom constraints (closing_cells.hpp, later) saves expansions and
# changes ties between equally good paths: (604, 16, 2801) and (919, 43, 11818) before it. Root paths that avoid the
# ones planned before them (Search::make_root, later) changed all four: (604, 27, 4346), (604, 16, 2607),
# (919, 52, 13319) and (919, 37, 8082) before them.
BEFORE_SCHEMA_2 = [
    (("room-32-32-4", 22, 1), {}, (604, 26, 4271)),
    (("room-32-32-4", 22, 1), {"target": True}, (604, 15, 2532)),
    (("random-32-32-20", 40, 2), {}, (919, 64, 13488)),
    (("random-32-32-20", 40, 2), {"target": True}, (919, 39, 6609)),
]


@pytest.mark.parametrize("case,options,expected", BEFORE_SCHEMA_2, ids=str)
def test_a_schema_1_model_searches_exactly_as_before_schema_2(case, options, expected):
    model = mlcbs.read_model("room-32-32-4-ml-s")
    assert model.schema_version == 1 and len(model.weights) == 72 and model.weights[67:] == [0.0] * 5
    r = mlcbs.solve(instance(*case), config=mlcbs.PAPER_BASELINE, selector="linear", linear_weights=model.weights, node_limit=3000, **options)
    assert (r.cost, r.stats["hl_expanded"], r.stats["ll_expanded"]) == expected


def record(tmp_path: Path, name: str, **options) -> np.ndarray:
    prefix = tmp_path / name
    with mlcbs.DatasetWriter(str(prefix) + ".svmrank", str(prefix) + ".csv", name) as writer:
        mlcbs.solve(instance("room-32-32-4", 22, 1), config=mlcbs.PAPER_BASELINE, node_limit=30, recorder=writer, **options)
    x, _, _ = load_svmlight_file(str(prefix) + ".svmrank", n_features=72, query_id=True)
    return x.toarray()


def test_the_reasoning_features_are_recorded_with_reasoning_on_and_zero_without(tmp_path):
    plain = record(tmp_path, "plain")
    assert plain.shape[0] > 0 and not plain[:, 67:].any()
    reasoned = record(tmp_path, "reasoned", **ALL_REASONING)
    on = (reasoned[:, 67:] != 0).sum(axis=0)
    assert all(on > 0), on  # target, corridor and rectangle conflicts, with their lengths and areas
    # A corridor's length and a rectangle's area are there exactly where the conflict is of that kind (normalised
    # per node, the smallest length of a node can be 0 when every conflict of the node is a corridor one).
    assert not (reasoned[:, 70] > 0)[reasoned[:, 68] == 0].any() and not (reasoned[:, 71] > 0)[reasoned[:, 69] == 0].any()
    # The sidecar names each conflict's reasoning where its feature says so (the kind features are 0 or 1).
    split = pd.read_csv(tmp_path / "reasoned.csv")["reasoning"].to_numpy()
    assert set(split) == {"none", "target", "corridor", "rectangle"}
    for column, name in ((67, "target"), (68, "corridor"), (69, "rectangle")):
        assert (split[reasoned[:, column] > 0] == name).all()
    assert set(pd.read_csv(tmp_path / "plain.csv")["reasoning"]) == {"none"}


def test_schema_1_data_trains_a_schema_2_model_with_zero_reasoning_weights(tmp_path):
    rng = np.random.default_rng(3)
    x = rng.random((60, 67))
    qid = np.repeat(np.arange(1, 13), 5)
    y = (x[:, 2] > 0.7).astype(float)
    dump_svmlight_file(x, y, str(tmp_path / "v1.svmrank"), query_id=qid, zero_based=False)
    data = ranker.load_svmrank(tmp_path / "v1.svmrank")
    assert data.x.shape[1] == 72
    weights, _ = ranker.train(data, c=1.0)
    assert len(weights) == 72 and np.all(np.asarray(weights)[67:] == 0) and np.any(np.asarray(weights)[:67] != 0)

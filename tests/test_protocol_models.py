"""mlcbs.learning.protocol_models: a protocol model trained from collected folders, its provenance read from them."""

from __future__ import annotations

import numpy as np
import pytest

import mlcbs
from conftest import REPO, SAFETY_TIME_LIMIT
from mlcbs.runs import InstanceSpec
from mlcbs import protocol
from mlcbs.learning.collect import collect
from mlcbs.learning.protocol_models import main
from mlcbs.model_files import model_path

MAP = str(REPO / "maps" / "paper" / "random-20-20-25-v1.map")


def collect_into(folder, seeds, **options):
    rows = list(collect([InstanceSpec.random(MAP, 18, s) for s in seeds], folder,
                        **{"time_limit": SAFETY_TIME_LIMIT, "max_nodes_per_instance": 30, **options}))
    assert all(r["status"] in ("optimal", "node_limit") for r in rows)


def test_ml_s_from_collected_folders(tmp_path, capsys):
    data, out = tmp_path / "data", tmp_path / "models"
    out.mkdir()
    collect_into(data / "random-train", [1, 5])   # 41 and 23 CT nodes following O1; at most 30 written each
    collect_into(data / "random-test", [29])
    assert main(["--protocol", "random", "--kinds", "ml-s", "--data", str(data), "--out", str(out)]) == 0
    assert "swapped pairs" in capsys.readouterr().out
    model = mlcbs.read_model(out / "random-20-20-25-v1-ml-s.json")
    p = model.provenance
    assert (p.maps, p.k, p.oracle, p.label_fraction, p.C) == (["random-20-20-25-v1"], 18, "o1", 0.2, 0.01)
    assert (p.time_limit_s, p.node_limit) == (SAFETY_TIME_LIMIT, 30)   # what the manifests say, not the protocol's
    assert p.sampling["max_nodes"] == protocol.ML_S_NODES
    assert p.train.instances == 2 and p.test.instances == 1 and p.train.nodes <= 60
    assert (data / "random-20-20-25-v1-ml-s.svmrank").is_file() and (data / "random-20-20-25-v1-test.svmrank").is_file()
    # Never overwritten.
    assert main(["--protocol", "random", "--kinds", "ml-s", "--data", str(data), "--out", str(out)]) == 2
    assert "already exists" in capsys.readouterr().err
    # O1's own pick as the label (--label-ties o0): recorded, and a different model from the same data.
    o1_pick = tmp_path / "o1-pick"
    o1_pick.mkdir()
    assert main(["--protocol", "random", "--kinds", "ml-s", "--data", str(data), "--out", str(o1_pick),
                 "--label-ties", "o0", "--label-fraction", "0.01"]) == 0
    picked = mlcbs.read_model(o1_pick / "random-20-20-25-v1-ml-s.json")
    assert (picked.provenance.label_ties, picked.provenance.label_fraction) == ("o0", 0.01)
    assert p.label_ties == "equal" and not np.array_equal(picked.weights, model.weights)


def test_folders_collected_with_other_settings_are_refused(tmp_path, capsys):
    data = tmp_path / "data"
    collect_into(data / "random-train", [1])
    collect_into(data / "warehouse-train", [5], max_nodes_per_instance=20)  # a stand-in collected with another cap
    for other in protocol.others("room"):   # ML-O of room reads the five others' manifests: all but
        if other.short not in ("random", "warehouse"):   # warehouse's agree with random's
            (data / f"{other.short}-train").mkdir(parents=True)
            (data / f"{other.short}-train" / "manifest.csv").write_bytes((data / "random-train" / "manifest.csv").read_bytes())
    assert main(["--protocol", "room", "--kinds", "ml-o", "--data", str(data), "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "different settings" in err and "max_nodes_per_instance" in err


def train_ml_s_under(config, tmp_path):
    """ML-S of random from training seeds 1, 5 and test seed 29 collected under `config`: (data, models, model path)."""
    data, out = tmp_path / "data", tmp_path / "models"
    out.mkdir()
    suffix = protocol.suffix(config)
    collect_into(data / f"random-train{suffix}", [1, 5], config=config)
    collect_into(data / f"random-test{suffix}", [29], config=config)
    assert main(["--protocol", "random", "--kinds", "ml-s", "--data", str(data), "--out", str(out),
                 "--config", config]) == 0
    return data, out, out / f"random-20-20-25-v1-ml-s{suffix}.json"


def test_ml_s_with_reasoning_from_the_tcr_folders(tmp_path, capsys):
    data, out, path = train_ml_s_under(protocol.REASONING_CONFIGURATION, tmp_path)
    assert path.name == "random-20-20-25-v1-ml-s-tcr.json"
    model = mlcbs.read_model(path)
    assert model.schema_version == mlcbs.FEATURE_SCHEMA_VERSION == 2
    assert model.configuration == "CBSH2-WDG+T+C+R"
    assert model.provenance.reasoning == {"target": True, "corridor": True, "pseudo_corridor": False, "rectangle": True,
                                          "area": False}
    assert model.provenance.train.instances == 2
    assert (data / "random-20-20-25-v1-ml-s-tcr.svmrank").is_file() and (data / "random-20-20-25-v1-test-tcr.svmrank").is_file()
    # Folders collected without reasoning do not make a -tcr model.
    collect_into(data / "random-train", [1])
    (data / "random-train-tcr" / "manifest.csv").write_bytes((data / "random-train" / "manifest.csv").read_bytes())
    assert main(["--protocol", "random", "--kinds", "ml-s", "--data", str(data), "--out", str(tmp_path),
                 "--config", "CBSH2-WDG+T+C+R"]) == 2
    assert "collected under CBSH2-WDG, not CBSH2-WDG+T+C+R" in capsys.readouterr().err


def test_ml_s_under_the_default_configuration_runs_under_it(tmp_path, monkeypatch):
    """The default's collections (`-tcrch`) make a model whose file names its configuration, the cluster heuristic
    included (the provenance's reasoning alone would say CBSH2-WDG+T+C+R), and every door runs it under it."""
    _, out, path = train_ml_s_under(protocol.DEFAULT_CONFIGURATION, tmp_path)
    assert path.name == "random-20-20-25-v1-ml-s-tcrch.json"
    assert mlcbs.read_model(path).configuration == "CBSH2-WDG+T+C+R+CH"
    instance = mlcbs.Instance.random(mlcbs.Grid.load(str(MAP)), 18, 3)
    assert mlcbs.solve(instance, model=str(path), time_limit=SAFETY_TIME_LIMIT).solver == \
        f"CBSH2-WDG+T+C+R+CH+ML:{path.stem}"
    # Asked for the default, the paper's ML-S finds its sibling trained for it in the models folder.
    for name in ("random-20-20-25-v1-ml-s", "random-20-20-25-v1-ml-s-tcr"):
        (out / f"{name}.json").write_bytes(model_path(name).read_bytes())
    monkeypatch.setenv("MLCBS_MODELS_DIR", str(out))
    with pytest.warns(UserWarning, match="trained for CBSH2-WDG; using random-20-20-25-v1-ml-s-tcrch"):
        result = mlcbs.solve(instance, model="random-20-20-25-v1-ml-s", config="CBSH2-WDG+T+C+R+CH",
                             time_limit=SAFETY_TIME_LIMIT)
    assert result.solver == "CBSH2-WDG+T+C+R+CH+ML:random-20-20-25-v1-ml-s-tcrch"


def test_ml_s_with_the_states_its_model_reaches(tmp_path, capsys):
    """DAgger: the training instances collected again following the model (selector 'linear'), still labelled by
    O1, and ML-S trained on both folders; the followed model, by name and content hash, is in the provenance."""
    data, out = tmp_path / "data", tmp_path / "models"
    out.mkdir()
    collect_into(data / "random-train", [1, 5])
    collect_into(data / "random-test", [29])
    assert main(["--protocol", "random", "--kinds", "ml-s", "--data", str(data), "--out", str(out)]) == 0
    first = out / "random-20-20-25-v1-ml-s.json"
    rows = list(collect([InstanceSpec.random(MAP, 18, s) for s in [1, 5]], data / "random-train-follow",
                        time_limit=SAFETY_TIME_LIMIT, max_nodes_per_instance=30, selector="linear", follow=str(first)))
    weights = mlcbs.load_model(first)
    assert [row["status"] for row in rows] == ["optimal", "optimal"]
    for row in rows:   # the trajectory is the model's: the same search as solving with it
        alone = mlcbs.solve(mlcbs.Instance.random(mlcbs.Grid.load(MAP), 18, row["seed"]), config=mlcbs.PAPER_BASELINE,
                            selector="linear",
                            linear_weights=weights, seed=row["seed"], time_limit=SAFETY_TIME_LIMIT)
        assert (row["status"], row["hl_expanded"], row["cost"]) == (alone.status, alone.stats["hl_expanded"], alone.cost)
        assert row["selector"] == "linear" and row["follow"].startswith(f"{first}@")
    second = tmp_path / "second"
    second.mkdir()
    assert main(["--protocol", "random", "--kinds", "ml-s", "--data", str(data), "--out", str(second),
                 "--followed"]) == 0
    p = mlcbs.read_model(second / first.name).provenance
    assert p.oracle == "o1" and p.followed == [rows[0]["follow"]]
    assert p.train.path.endswith("random-20-20-25-v1-ml-s-dagger.svmrank")
    assert p.train.nodes > mlcbs.read_model(first).provenance.train.nodes
    # A folder that follows a model is not resumed without it, nor with a retrained model of the same name.
    with pytest.raises(mlcbs.InputError, match="selector=linear"):
        list(collect([InstanceSpec.random(MAP, 18, 9)], data / "random-train-follow", time_limit=SAFETY_TIME_LIMIT,
                     max_nodes_per_instance=30))
    first.write_bytes((second / first.name).read_bytes())   # retrained in place (a test's file)
    with pytest.raises(mlcbs.InputError, match="follow="):
        list(collect([InstanceSpec.random(MAP, 18, 9)], data / "random-train-follow", time_limit=SAFETY_TIME_LIMIT,
                     max_nodes_per_instance=30, selector="linear", follow=str(first)))
    with pytest.raises(mlcbs.InputError, match="only it"):
        list(collect([InstanceSpec.random(MAP, 18, 9)], tmp_path / "x", time_limit=SAFETY_TIME_LIMIT, selector="linear"))
    # Only ML-S is trained on its own states.
    with pytest.raises(SystemExit):
        main(["--protocol", "random", "--kinds", "ml-o", "--data", str(data), "--out", str(second), "--followed"])
    assert "--followed trains ML-S only" in capsys.readouterr().err

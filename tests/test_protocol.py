"""The paper's protocol (mlcbs.protocol), the caps of collection and merging, and the label rules."""

from __future__ import annotations

import csv
import io
import math

import pandas as pd
import pytest

import mlcbs
from conftest import REPO
from mlcbs.runs import InstanceSpec
from mlcbs import protocol
from mlcbs.learning.collect import (Share, build_training_set, collect, collect_instance, main, merge,
                           protocol_jobs, select)

RANDOM_MAP = str(REPO / "maps" / "paper" / "random-20-20-25-v1.map")
ROOM_MAP = str(REPO / "maps" / "movingai" / "room-32-32-4.map")
SIDECAR = "qid,instance,node_id,depth,conflict,a1,a2,kind,loc1,loc2,t,cardinality,o1_score,label,chosen,reasoning"


# --- the protocol --------------------------------------------------------------------------------------------

def test_the_seed_sets_are_disjoint_and_fixed():
    sets = {name: set(protocol.seeds(name)) for name in protocol.SEEDS}
    names = list(sets)
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            assert not sets[a] & sets[b], (a, b)
    assert len(sets["train"]) == 30 and len(sets["test"]) == 20
    assert protocol.seeds("train") == list(range(1, 31)) and protocol.seeds("test") == list(range(1001, 1021))
    with pytest.raises(mlcbs.InputError, match="unknown instance set"):
        protocol.seeds("training")


def test_the_six_maps_with_their_k_and_model_names():
    expected = {"game": ("lak503d", 55), "random": ("random-20-20-25-v1", 18), "maze": ("maze-128-128-2", 20),
                "room": ("room-32-32-4", 22), "warehouse": ("31x79-w5", 30), "city": ("Paris_1_256", 180)}
    assert {m.short: (m.stem, m.k) for m in protocol.MAPS} == expected
    # Scaled down from the paper's k where no solver gets through it here (maze 30, lak503d 100), and said so.
    assert {m.short: m.paper_k for m in protocol.MAPS if m.paper_k} == {"maze": 30, "game": 100}
    assert all(m.k < m.larger_k and (m.paper_k is None or m.k < m.paper_k) for m in protocol.MAPS)
    for m in protocol.MAPS:
        assert m.map_file(REPO).is_file()
        assert protocol.get(m.stem) is m and protocol.get(m.short) is m
        assert (m.ml_s, m.ml_o) == (f"{m.stem}-ml-s", f"{m.stem}-ml-o")
        assert len(protocol.others(m.short)) == 5 and m not in protocol.others(m.short)
    grid = mlcbs.Grid.load(protocol.get("random").map_file(REPO))
    assert mlcbs.Instance.random(grid, 18, 1).num_agents == 18
    with pytest.raises(mlcbs.InputError, match="unknown protocol map"):
        protocol.get("paris")
    assert [j.seed for j in protocol_jobs("room", "test", REPO)] == list(range(1001, 1021))
    # With symmetry reasoning, the top of the paper's range (its Table 3), above the collection k (maze: its paper k; game: its evaluation k).
    assert {m.short: m.reasoning_k for m in protocol.MAPS} == {"game": 65, "random": 29, "maze": 30, "room": 34,
                                                               "warehouse": 54, "city": 290}
    assert {j.k for j in protocol_jobs("room", "train", REPO, config=protocol.REASONING_CONFIGURATION)} == {34}
    with pytest.raises(mlcbs.InputError, match="not collected"):
        protocol_jobs("room", "evaluation", REPO)


# --- merging with caps and quotas, on hand-made instance datasets ---------------------------------------------

def fake_folder(folder, sizes: dict[str, int], label_rule: str = "paper", label_fraction: float = 0.2):
    """A collection folder: instance `name` has sizes[name] nodes of two conflicts each; feature 1 of a node's
    lines encodes (instance, node) so that the merged set can be traced back."""
    folder.mkdir(parents=True)
    manifest = ["name,map,k,seed,status,nodes_written,label_rule,label_fraction"]
    for i, (name, n) in enumerate(sizes.items()):
        svm, side = [], [SIDECAR]
        for q in range(1, n + 1):
            for c in range(2):
                svm.append(f"{1 - c} qid:{q} 1:{i}.{q:04d} 2:{c}\n")
                side.append(f"{q},{name},{q},0,{c},0,1,vertex,3,3,1,non,{10 - c},{1 - c},{1 - c},none")
        (folder / f"{name}.svmrank").write_text("".join(svm))
        (folder / f"{name}.csv").write_text("\n".join(side) + "\n")
        manifest.append(f"{name},fake.map,2,{i},optimal,{n},{label_rule},{label_fraction}")
    (folder / "manifest.csv").write_text("\n".join(manifest) + "\n")
    return folder


def merged_origins(into):
    """(instance, node) of every query of a merged set, from the sidecar, in qid order."""
    side = pd.read_csv(f"{into}.csv")
    first = side.groupby("qid").first()
    return list(zip(first["instance"], first["node_id"]))


DOMINATED = {"big1": 400, "big2": 300, "big3": 200, "big4": 100, **{f"small{i:02d}": 5 for i in range(10)}}


def test_the_per_instance_cap_and_the_quota_hold(tmp_path, capsys):
    src = fake_folder(tmp_path / "a", DOMINATED)
    shares: list[Share] = []
    n = merge([src], tmp_path / "m", seed=3, max_per_instance=40, quota=150, shares=shares)
    assert n == 150
    origins = merged_origins(tmp_path / "m")
    assert len(origins) == 150 and len(set(origins)) == 150        # no node twice
    per = pd.Series([name for name, _ in origins]).value_counts()
    assert per.max() <= 40
    assert {s.instance: s.taken for s in shares} == per.reindex([s.instance for s in shares], fill_value=0).to_dict()
    assert all(s.taken <= min(s.available, 40) for s in shares)
    # Without caps, the four big instances give 1000 of 1050 nodes (95%); with them at most 4 * 40 of 150.
    assert sum(s.taken for s in shares if s.instance.startswith("big")) <= 160
    # qids are 1..N in order and the svmrank lines match the sidecar's nodes
    lines = (tmp_path / "m.svmrank").read_text().splitlines()
    assert sorted({int(l.split()[1][4:]) for l in lines}) == list(range(1, 151))
    for line, (name, node) in zip(lines[::2], origins):
        i = list(DOMINATED).index(name)
        assert line.split()[2] == f"1:{i}.{node:04d}"


def test_caps_that_leave_a_folder_short_of_its_quota_take_everything_they_allow(tmp_path, capsys):
    src = fake_folder(tmp_path / "a", {"x": 50, "y": 3, "z": 0})
    shares: list[Share] = []
    assert merge([src], tmp_path / "m", max_per_instance=10, quota=100, shares=shares, log=io.StringIO()) == 13
    assert [(s.instance, s.available, s.taken) for s in shares] == [("x", 50, 10), ("y", 3, 3), ("z", 0, 0)]


def test_the_share_printout(tmp_path):
    a = fake_folder(tmp_path / "a", {"a1": 30, "a2": 10})
    b = fake_folder(tmp_path / "b", {"b1": 4})
    out = io.StringIO()
    assert merge([a, b], tmp_path / "m", max_per_instance=8, quota=10, log=out) == 14
    text = out.getvalue()
    rows = {line.split()[0]: line.split()[1:] for line in text.splitlines() if line.split()[0] in {"a1", "a2", "b1"}}
    assert rows["a1"][0] == "30" and rows["a2"][0] == "10" and rows["b1"] == ["4", "4", f"{100 * 4 / 14:.2f}%"]
    assert int(rows["a1"][1]) + int(rows["a2"][1]) == 10 and int(rows["a1"][1]) <= 8
    assert f"= {a}" in text and f"= {b}" in text
    assert f"warning: {b}: 4 nodes, short of the quota of 10" in text
    pct = [float(r[2].rstrip("%")) for r in rows.values()]
    assert math.isclose(sum(pct), 100, abs_tol=0.02)


def test_merging_is_deterministic_with_a_seed(tmp_path):
    src = fake_folder(tmp_path / "a", DOMINATED)
    for name in ("m1", "m2"):
        merge([src], tmp_path / name, seed=7, max_per_instance=30, quota=100)
    merge([src], tmp_path / "other", seed=8, max_per_instance=30, quota=100)
    for ext in ("svmrank", "csv"):
        assert (tmp_path / f"m1.{ext}").read_bytes() == (tmp_path / f"m2.{ext}").read_bytes()
    assert merged_origins(tmp_path / "m1") != merged_origins(tmp_path / "other")
    # select() itself: same seed, same picks; every pick is a valid, distinct node
    import random
    picks = select([("a", 20), ("b", 5)], 12, 8, random.Random(1))
    assert picks == select([("a", 20), ("b", 5)], 12, 8, random.Random(1))
    assert sum(map(len, picks)) == 12 and len(picks[0]) <= 8 and len(picks[1]) <= 5
    assert all(len(p) <= 8 and len(set(p)) == len(p) for p in picks)


def test_merge_refuses_bad_input_and_never_overwrites(tmp_path):
    a = fake_folder(tmp_path / "a", {"x": 5})
    authors = fake_folder(tmp_path / "b", {"y": 5}, label_rule="authors")
    with pytest.raises(mlcbs.InputError, match="mix label rules"):
        merge([a, authors], tmp_path / "mixed")
    assert not (tmp_path / "mixed.svmrank").exists()
    for bad in ({"quota": 0}, {"max_per_instance": -1}, {"max_nodes": 2.5}, {"quota": True}):
        with pytest.raises(mlcbs.InputError, match="positive integer"):
            merge([a], tmp_path / "bad", **bad)
    with pytest.raises(mlcbs.InputError, match="twice"):
        merge([a, a], tmp_path / "twice")
    merge([a], tmp_path / "m")
    before = (tmp_path / "m.svmrank").read_bytes()
    with pytest.raises(mlcbs.InputError, match="refusing to overwrite"):
        merge([a], tmp_path / "m", quota=2)
    assert (tmp_path / "m.svmrank").read_bytes() == before
    assert not list(tmp_path.glob("*.partial*"))
    # Instances of one folder recorded with different sidecar columns (before and after a new column) are refused.
    older = fake_folder(tmp_path / "older", {"p": 2, "q": 2})
    sidecar = older / "q.csv"
    sidecar.write_text("\n".join(line.rsplit(",", 1)[0] for line in sidecar.read_text().splitlines()) + "\n")
    with pytest.raises(mlcbs.InputError, match="q.csv: its columns differ"):
        merge([older], tmp_path / "older-merged")


def without_reasoning_column(folder):
    for sidecar in folder.glob("*.csv"):
        if sidecar.name != "manifest.csv":
            sidecar.write_text("".join(line.rsplit(",", 1)[0] + "\n" for line in sidecar.read_text().splitlines()))
    return folder


def test_a_folder_from_before_the_reasoning_column_merges_with_newer_ones(tmp_path):
    # Collected without reasoning, every conflict was split plainly: the merge fills the column with 'none',
    # and the merged set is the one of two folders that both had it.
    new, old = fake_folder(tmp_path / "new", {"a": 3}), without_reasoning_column(fake_folder(tmp_path / "old", {"b": 2}))
    assert merge([new, old], tmp_path / "mixed") == 5
    both = [new, fake_folder(tmp_path / "old-with-column", {"b": 2})]
    merge(both, tmp_path / "reference")
    mixed, reference = pd.read_csv(tmp_path / "mixed.csv"), pd.read_csv(tmp_path / "reference.csv")
    assert list(mixed.columns) == SIDECAR.split(",") and (mixed["reasoning"] == "none").all()
    pd.testing.assert_frame_equal(mixed, reference)
    # Alone, an old folder keeps its columns; collected with reasoning, its splits are not recorded: 'unknown'.
    merge([old], tmp_path / "old-alone")
    assert "reasoning" not in pd.read_csv(tmp_path / "old-alone.csv").columns
    tcr = without_reasoning_column(fake_folder(tmp_path / "tcr", {"c": 2}))
    (tcr / "manifest.csv").write_text("".join(line + (",reasoning\n" if i == 0 else ",True\n")
                                              for i, line in enumerate((tcr / "manifest.csv").read_text().splitlines())))
    assert merge([new, tcr], tmp_path / "with-tcr") == 5
    splits = pd.read_csv(tmp_path / "with-tcr.csv").groupby("instance")["reasoning"].unique()
    assert splits.map(list).to_dict() == {"a": ["none"], "c": ["unknown"]}


def test_ml_s_and_ml_o_are_built_from_the_protocol(tmp_path, monkeypatch):
    monkeypatch.setattr(protocol, "ML_S_NODES", 20)
    monkeypatch.setattr(protocol, "ML_S_MAX_PER_INSTANCE", 6)
    monkeypatch.setattr(protocol, "ML_O_NODES_PER_MAP", 5)
    monkeypatch.setattr(protocol, "ML_O_MAX_PER_INSTANCE", 2)
    data = tmp_path / "data"
    for i, m in enumerate(protocol.MAPS):
        fake_folder(data / f"{m.short}-train", {f"{m.short}-{j}": 10 + i for j in range(4)})
    fake_folder(data / "random-test", {"t1": 3, "t2": 4})
    shares: list[Share] = []
    into, n = build_training_set("random", "ml-s", data, shares=shares)
    assert into == data / "random-20-20-25-v1-ml-s" and n == 20 and max(s.taken for s in shares) <= 6
    assert {s.folder for s in shares} == {str(data / "random-train")}
    shares.clear()
    into, n = build_training_set("random", "ml-o", data, shares=shares)
    assert into == data / "random-20-20-25-v1-ml-o" and n == 25
    taken = pd.DataFrame([vars(s) for s in shares]).groupby("folder")["taken"].sum()
    assert set(taken.index) == {str(data / f"{m.short}-train") for m in protocol.others("random")}
    assert (taken == 5).all() and max(s.taken for s in shares) <= 2
    into, n = build_training_set("random", "test", data, log=io.StringIO())
    assert into == data / "random-20-20-25-v1-test" and n == 7
    assert main(["--protocol", "random", "--training-set", "ml-s", "--data", str(data),
                 "--into", str(tmp_path / "cli")]) == 0
    assert (tmp_path / "cli.svmrank").read_bytes() == (data / "random-20-20-25-v1-ml-s.svmrank").read_bytes()


def test_the_sets_with_reasoning_are_their_own_folders_and_names(tmp_path):
    m = protocol.get("random")
    assert m.folder("train", tmp_path, protocol.REASONING_CONFIGURATION) == tmp_path / "random-train-tcr"
    assert m.folder("test", tmp_path, "CBSH2-WDG+T+C+R+CH", follow=True) == tmp_path / "random-test-tcrch-follow"
    assert [m.model(k, protocol.REASONING_CONFIGURATION) for k in ("ml-s", "ml-o", "test")] == [
        "random-20-20-25-v1-ml-s-tcr", "random-20-20-25-v1-ml-o-tcr", "random-20-20-25-v1-test-tcr"]
    assert m.model("ml-s", protocol.DEFAULT_CONFIGURATION) == "random-20-20-25-v1-ml-s-tcrch"
    assert m.model("ml-s") == m.ml_s and m.collected_k(protocol.DEFAULT_CONFIGURATION) == m.reasoning_k
    with pytest.raises(mlcbs.InputError, match="'CBSH2-WDG\\+T': the protocol collects and trains under CBSH2-WDG"):
        m.model("ml-s", "CBSH2-WDG+T")
    fake_folder(tmp_path / "random-train-tcr", {"r1": 4, "r2": 5})
    into, n = build_training_set("random", "ml-s", tmp_path, config=protocol.REASONING_CONFIGURATION, log=io.StringIO())
    assert into == tmp_path / "random-20-20-25-v1-ml-s-tcr" and n == 9
    with pytest.raises(mlcbs.InputError, match="random-train"):  # the plain folder is not there
        build_training_set("random", "ml-s", tmp_path, log=io.StringIO())


def test_collection_with_reasoning_records_it_and_is_not_mixed_with_plain(tmp_path):
    job = InstanceSpec.random(ROOM_MAP, 22, 1)
    rows = list(collect([job], tmp_path, workers=1, time_limit=30, max_nodes_per_instance=20,
                        config=protocol.REASONING_CONFIGURATION))
    assert rows[0]["config"] == pd.read_csv(tmp_path / "manifest.csv").loc[0, "config"] == "CBSH2-WDG+T+C+R"
    lines = (tmp_path / f"{job.name}.svmrank").read_text().splitlines()
    reasoned = [l for l in lines if any(t.startswith(("68:", "69:", "70:")) and float(t.split(":")[1]) != 0
                                        for t in l.split())]
    assert len(lines) > 0 and reasoned, "no target, corridor or rectangle conflict recorded"
    with pytest.raises(mlcbs.InputError, match="config=CBSH2-WDG\\+T\\+C\\+R, not CBSH2-WDG;"):
        list(collect([InstanceSpec.random(ROOM_MAP, 22, 2)], tmp_path, workers=1, time_limit=30, max_nodes_per_instance=20))
    # A manifest written before the setting existed was collected under CBSH2-WDG, or under CBSH2-WDG+T+C+R where
    # its `reasoning` column says True.
    old = tmp_path / "old"
    list(collect([job], old, workers=1, time_limit=30, max_nodes_per_instance=3))
    manifest = pd.read_csv(old / "manifest.csv").drop(columns=["config"])
    manifest.to_csv(old / "manifest.csv", index=False)
    with pytest.raises(mlcbs.InputError, match="config=CBSH2-WDG, not CBSH2-WDG\\+T\\+C\\+R"):
        list(collect([InstanceSpec.random(ROOM_MAP, 22, 2)], old, workers=1, time_limit=30,
                     config=protocol.REASONING_CONFIGURATION, max_nodes_per_instance=3))
    manifest.assign(reasoning=True).to_csv(old / "manifest.csv", index=False)
    with pytest.raises(mlcbs.InputError, match="config=CBSH2-WDG\\+T\\+C\\+R, not CBSH2-WDG\\+T\\+C\\+R\\+CH"):
        list(collect([InstanceSpec.random(ROOM_MAP, 22, 2)], old, workers=1, time_limit=30,
                     config=protocol.DEFAULT_CONFIGURATION, max_nodes_per_instance=3))
    # The time limit's clock is a setting too: a CPU-clock folder is not resumed on the wall clock.
    cpu = tmp_path / "cpu"
    row = next(collect([job], cpu, workers=1, time_limit=30, max_nodes_per_instance=3, clock="cpu"))
    assert row["clock"] == "cpu" and pd.read_csv(cpu / "manifest.csv").loc[0, "clock"] == "cpu"
    with pytest.raises(mlcbs.InputError, match="clock=cpu"):
        list(collect([InstanceSpec.random(ROOM_MAP, 22, 2)], cpu, workers=1, time_limit=30, max_nodes_per_instance=3))
    # Nor are instances of another k (or map) added to a folder.
    with pytest.raises(mlcbs.InputError, match="with k=22, not room-32-32-4.map with k=23"):
        list(collect([InstanceSpec.random(ROOM_MAP, 23, 2)], cpu, workers=1, time_limit=30, max_nodes_per_instance=3,
                     clock="cpu"))


# --- the node cap per instance in collection (a real, tiny collection; node counts, not wall clock) -----------

def test_the_node_cap_stops_recording_and_solving(tmp_path):
    out = tmp_path / "c"
    out.mkdir()
    # Seed 7 runs for many seconds uncapped (thousands of written nodes); capped at 5 it stops at once.
    row = collect_instance(InstanceSpec.random(RANDOM_MAP, 18, 7), out, time_limit=60, max_nodes_per_instance=5)
    assert row["status"] == "node_limit" and row["nodes_written"] == 5 and row["max_nodes_per_instance"] == 5
    assert row["hl_expanded"] <= row["nodes_written"] + row["nodes_skipped"]
    assert float(row["runtime_s"]) < 30
    qids = {l.split()[1] for l in (out / f"{InstanceSpec.random(RANDOM_MAP, 18, 7).name}.svmrank").read_text().splitlines()}
    assert len(qids) == 5
    # An instance that finishes under its cap is solved as usual.
    uncapped = collect_instance(InstanceSpec.random(RANDOM_MAP, 18, 1), out, time_limit=60)
    capped = collect_instance(InstanceSpec.random(RANDOM_MAP, 18, 1), tmp_path, time_limit=60,
                              max_nodes_per_instance=uncapped["nodes_written"] + 1)
    assert capped["status"] == uncapped["status"] == "optimal" and capped["nodes_written"] == uncapped["nodes_written"]


def test_a_writer_cap_directly_and_its_strict_arguments(tmp_path):
    inst = mlcbs.Instance.random(mlcbs.Grid.load(RANDOM_MAP), 18, 7)
    with mlcbs.DatasetWriter(tmp_path / "a.svmrank", tmp_path / "a.csv", "x", max_nodes=3) as w:
        r = mlcbs.solve(inst, selector="o1", recorder=w, time_limit=60, seed=7)
        assert (r.status, w.nodes_written, w.full, w.max_nodes) == ("node_limit", 3, True, 3)
        # A later solve sharing the full writer stops at its first observation, writing nothing more.
        assert mlcbs.solve(inst, selector="o1", recorder=w, time_limit=60).status == "node_limit"
        assert w.nodes_written == 3
    for bad in ({"label_rule": "Paper"}, {"label_rule": 1}, {"max_nodes": -1}, {"max_nodes": 1.5},
                {"label_rule": "authors", "label_fraction": 0.05}):
        with pytest.raises(mlcbs.InputError):
            mlcbs.DatasetWriter(tmp_path / "b.svmrank", tmp_path / "b.csv", "x", **bad)
        assert not (tmp_path / "b.svmrank").exists()


def test_resuming_with_other_settings_is_refused(tmp_path):
    jobs = [InstanceSpec.random(RANDOM_MAP, 18, s) for s in (1, 2)]
    assert len(list(collect(jobs[:1], tmp_path, workers=1, time_limit=20, max_nodes_per_instance=50))) == 1
    manifest = pd.read_csv(tmp_path / "manifest.csv")
    assert manifest.loc[0, "max_nodes_per_instance"] == 50 and manifest.loc[0, "label_rule"] == "paper"
    assert manifest.loc[0, "time_limit"] == 20
    with pytest.raises(mlcbs.InputError, match="max_nodes_per_instance=50"):
        list(collect(jobs, tmp_path, workers=1, time_limit=20, max_nodes_per_instance=10))
    with pytest.raises(mlcbs.InputError, match="label_rule=paper"):
        list(collect(jobs, tmp_path, workers=1, time_limit=20, max_nodes_per_instance=50, label_rule="authors"))
    assert len(list(collect(jobs, tmp_path, workers=1, time_limit=20, max_nodes_per_instance=50))) == 1


def test_protocol_collection_command(tmp_path, monkeypatch, capsys):
    monkeypatch.setitem(protocol.SEEDS, "train", range(6, 8))
    args = ["--protocol", "random", "--set", "train", "--data", str(tmp_path), "--workers", "1",
            "--max-nodes-per-instance", "8"]
    assert main(args) == 0
    manifest = pd.read_csv(tmp_path / "random-train" / "manifest.csv")
    assert sorted(manifest["seed"]) == [6, 7] and (manifest["k"] == 18).all()
    assert (manifest["max_nodes_per_instance"] == 8).all() and (manifest["time_limit"] == 60).all()
    assert (manifest["nodes_written"] <= 8).all() and set(manifest["status"]) == {"node_limit"}
    assert main(args) == 0  # resumes: nothing left
    assert len(pd.read_csv(tmp_path / "random-train" / "manifest.csv")) == 2
    with pytest.raises(SystemExit):  # the protocol fixes the map, k and seeds
        main(["--protocol", "random", "--set", "train", "--k", "5"])
    capsys.readouterr()


# --- the label rules --------------------------------------------------------------------------------------------

def paper_rule(scores, fraction=0.2):
    n, best = len(scores), max(scores)
    return [int(s == best or sum(t >= s for t in scores) <= fraction * n) for s in scores]


def authors_rule(scores, fraction=0.1, cap=0.2):
    n = len(scores)
    ranked = sorted(scores, reverse=True)
    m = max(1, math.ceil(fraction * n - 1e-9))
    threshold = ranked[m - 1]
    if sum(s >= threshold for s in scores) <= cap * n + 1e-9:
        return [int(s >= threshold) for s in scores]
    if threshold == ranked[0]:
        return [int(s == threshold) for s in scores]
    return [int(s > threshold) for s in scores]


def labels_by_node(sidecar):
    groups: dict[int, tuple[list[float], list[int]]] = {}
    for row in csv.DictReader(open(sidecar)):
        scores, labels = groups.setdefault(int(row["qid"]), ([], []))
        scores.append(float(row["o1_score"]))
        labels.append(int(row["label"]))
    return groups


def test_the_label_rules_in_a_recorded_search(tmp_path):
    inst = mlcbs.Instance.random(mlcbs.Grid.load(RANDOM_MAP), 18, 6)
    counts = {}
    for rule in ("paper", "authors"):
        with mlcbs.DatasetWriter(tmp_path / f"{rule}.svmrank", tmp_path / f"{rule}.csv", "x",
                                 label_rule=rule) as w:
            assert w.label_rule == rule
            assert mlcbs.solve(inst, selector="o1", recorder=w, time_limit=60, seed=6).status == "optimal"
        groups = labels_by_node(tmp_path / f"{rule}.csv")
        reference = paper_rule if rule == "paper" else authors_rule
        for scores, labels in groups.values():
            assert labels == reference(scores)
        counts[rule] = [sum(labels) for _, labels in groups.values()]
    assert len(counts["paper"]) == len(counts["authors"]) > 0
    assert all(a <= p for a, p in zip(counts["authors"], counts["paper"]))  # with fraction 10% <= cap 20%
    # On hand-made scores the two differ as labels.hpp says: 20 conflicts 10, 9, 8, 8, 1...
    scores = [10, 9, 8, 8] + [1] * 16
    assert sum(paper_rule(scores)) == 4 and sum(authors_rule(scores)) == 2


def test_the_label_rule_is_recorded_in_the_manifest(tmp_path):
    row = collect_instance(InstanceSpec.random(RANDOM_MAP, 18, 1), tmp_path, time_limit=20, label_rule="authors")
    assert row["label_rule"] == "authors" and row["label_fraction"] == 0.2
    with pytest.raises(SystemExit):
        main([RANDOM_MAP, "--k", "18", "--out", str(tmp_path / "x"), "--label-rule", "Authors"])

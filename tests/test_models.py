"""Model files (provenance, shipped models, checks), the executable's --model and --collect, the Hydra ml-s /
ml-o solvers and the feature-importance plot. Node limits, not wall-clock limits, keep every run deterministic."""

from __future__ import annotations

import csv
import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from sklearn.datasets import dump_svmlight_file, load_svmlight_file

import mlcbs
from conftest import REPO
from mlcbs.learning import importance
from mlcbs.learning import ranker
from mlcbs.model_files import DataSet, Provenance

EXE = shutil.which("mlcbs")
if EXE is None:
    pytest.fail("the mlcbs executable is not on PATH (pip install .)", pytrace=False)

NF = len(mlcbs.feature_names())
SHIPPED = "random-20-20-25-v1-ml-s"
RMAP = REPO / "maps" / "paper" / "random-20-20-25-v1.map"


def rscen(i: int) -> Path:
    return REPO / "maps" / "paper" / f"random-20-20-25-v1-test{i}.scen"


def run(*args, env=None):
    return subprocess.run([EXE, *map(str, args)], capture_output=True, text=True, env=env)


def summary(stdout: str) -> dict:
    return dict(re.findall(r"(\w+)=(\S+)", stdout.splitlines()[0]))


def provenance() -> Provenance:
    return Provenance(maps=["random-20-20-25-v1"], k=18, seeds=list(range(1, 31)), oracle="o1", time_limit_s=60.0,
                      node_limit=None, label_fraction=0.2, C=0.01,
                      sampling={"max_nodes": 5000, "per_map": None, "pairs_per_query": 50, "seed": 0},
                      train=DataSet("data/train.svmrank", nodes=5000, instances=30,
                                    metrics={"queries": 5000, "swapped_pairs": 0.1, "top_pick_accuracy": 0.7}),
                      test=DataSet("data/test.svmrank", nodes=6787, instances=20,
                                   metrics={"queries": 6787, "swapped_pairs": 0.4, "top_pick_accuracy": 0.3}))


# ---- model files in Python --------------------------------------------------------------------------------

def test_the_version_is_the_declared_one_installed_or_not(tmp_path):
    # A run from a source tree (no installed distribution) records its pyproject's version, not "unknown",
    # so that its job keys match those of the same code installed.
    from mlcbs.model_files import declared_version
    declared = declared_version(REPO / "pyproject.toml")
    assert re.fullmatch(r"\d+\.\d+\.\d+.*", declared) and mlcbs.__version__ == declared
    other = tmp_path / "pyproject.toml"
    other.write_text('[tool.x]\nversion = "9.9"\n[project]\nname = "mlcbs"\nversion = "1.2.3"\n[tool.y]\nversion = "7"\n')
    assert declared_version(other) == "1.2.3"
    other.write_text('[tool.x]\nversion = "9.9"\n[project]\nname = "mlcbs"\n')
    assert declared_version(other) == "unknown"
    assert declared_version(tmp_path / "missing.toml") == "unknown"


def test_provenance_survives_a_round_trip(tmp_path):
    p = provenance()
    assert p.package_version == mlcbs.__version__ != ""
    mlcbs.save_model(tmp_path / "m.json", np.arange(NF, dtype=float), {"C": 0.01}, {"train": p.train.metrics},
                     provenance=p)
    m = mlcbs.read_model(tmp_path / "m.json")
    assert m.provenance == p and m.name == "m" and m.weights == [float(i) for i in range(NF)]
    assert m.training == {"C": 0.01} and m.metrics == {"train": p.train.metrics}
    # a dict of the same fields is accepted too, and unknown keys of a newer writer are kept
    mlcbs.save_model(tmp_path / "d.json", np.zeros(NF), provenance={**p.to_dict(), "future_field": [1, 2]})
    d = mlcbs.read_model(str(tmp_path / "d.json")).provenance
    assert d.extra == {"future_field": [1, 2]} and d.train == p.train and d.seeds == p.seeds
    assert json.loads((tmp_path / "d.json").read_text())["provenance"]["future_field"] == [1, 2]


def test_the_ranker_command_records_provenance(tmp_path):
    rng = np.random.default_rng(1)
    for name, queries, instances in (("train", 40, ["random-20-20-25-v1-k18-seed1", "random-20-20-25-v1-k18-seed2"]),
                                     ("test", 20, ["random-20-20-25-v1-k18-seed9"])):
        x = rng.random((queries * 5, NF))
        qid = np.repeat(np.arange(1, queries + 1), 5)
        y = np.zeros(len(qid), dtype=int)
        y[np.arange(queries) * 5 + np.argmax(x[:, 2].reshape(queries, 5), axis=1)] = 1
        dump_svmlight_file(x, y, str(tmp_path / f"{name}.svmrank"), query_id=qid, zero_based=False)
        with open(tmp_path / f"{name}.csv", "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["qid", "instance"])
            w.writerows([q, instances[q % len(instances)]] for q in qid)
    assert ranker.main([str(tmp_path / "train.svmrank"), "--out", str(tmp_path / "m.json"), "--test",
                        str(tmp_path / "test.svmrank"), "--oracle", "o1", "--collect-time-limit", "60",
                        "--label-fraction", "0.2", "--max-nodes", "40"]) == 0
    p = mlcbs.read_model(tmp_path / "m.json").provenance
    assert p.maps == ["random-20-20-25-v1"] and p.k == 18 and p.seeds == [1, 2] and p.oracle == "o1"
    assert p.time_limit_s == 60 and p.label_fraction == 0.2 and p.C == 0.01 and p.sampling["max_nodes"] == 40
    assert (p.train.nodes, p.train.instances, p.test.nodes, p.test.instances) == (40, 2, 20, 1)
    assert p.test.path == str(tmp_path / "test.svmrank") and p.test.metrics["queries"] == 20
    assert p.package_version == mlcbs.__version__


def test_shipped_models_by_name_and_by_path():
    assert SHIPPED in mlcbs.models() and all(re.fullmatch(r".+-ml-[so](-tcr|-tcrch)?", n) for n in mlcbs.models())
    m = mlcbs.read_model(SHIPPED)
    assert m.provenance.maps == ["random-20-20-25-v1"] and m.name == SHIPPED
    old = mlcbs.read_model(REPO / "tests" / "fixtures" / "model_without_provenance.json")
    assert old.provenance is None and len(old.weights) == NF  # a file written before provenance existed loads
    assert len(m.weights) == NF and m.metrics["test"]["queries"] > 0
    assert mlcbs.load_model(m.path) == mlcbs.load_model(Path(m.path)) == mlcbs.load_model(SHIPPED) == m.weights
    from mlcbs.learning.ranker import load_model  # the old import keeps working
    assert load_model(SHIPPED) == m.weights
    with pytest.raises(mlcbs.InputError, match=rf"no-such-map-ml-s: no shipped model .*shipped: .*{SHIPPED}"):
        mlcbs.load_model("no-such-map-ml-s")


def test_the_models_folder_can_be_overridden(tmp_path, monkeypatch):
    shutil.copy(mlcbs.read_model(SHIPPED).path, tmp_path / "mine-ml-o.json")
    monkeypatch.setenv("MLCBS_MODELS_DIR", str(tmp_path))
    assert mlcbs.models() == ["mine-ml-o"] and len(mlcbs.load_model("mine-ml-o")) == NF
    done = run("-m", RMAP, "-a", rscen(2), "-k", 10, "--model", "mine-ml-o", env={**os.environ})
    assert done.returncode == 0 and "solver=CBSH2-WDG+ML:mine-ml-o" in done.stdout, done.stderr  # the model's configuration
    done = run("-m", RMAP, "-a", rscen(2), "-k", 10, "--model", SHIPPED, env={**os.environ})
    assert done.returncode == 2 and str(tmp_path) in done.stderr and "mine-ml-o" in done.stderr


def bad_model_files(tmp_path: Path) -> dict[str, tuple[Path, str]]:
    """name -> (file, a pattern of the message, the same in Python and in the executable)."""
    good = json.loads(Path(mlcbs.read_model(SHIPPED).path).read_text())
    nf = len(good["weights"])  # the file's schema's count (the shipped models are of schema 1: 67)
    cases = {
        "other_schema": ({**good, "schema_version": 99}, "feature schema 99"),
        "other_names": ({**good, "feature_names": good["feature_names"][::-1]}, "features differ"),
        "short": ({**good, "weights": good["weights"][:-1]}, f"{nf - 1} weights for {nf} features"),
        "not_a_list": ({**good, "weights": 3}, f"no list of weights for {nf} features"),
        "nan": ({**good, "weights": [float("nan")] + good["weights"][1:]}, r"weights \[1\] are not finite"),
        "infinite": ({**good, "weights": good["weights"][:4] + [float("inf")] + good["weights"][5:]},
                     r"weights \[5\] are not finite"),
        "string_weight": ({**good, "weights": ["1"] + good["weights"][1:]}, r"weights \[1\] are not finite"),
        "no_weights": ({k: v for k, v in good.items() if k != "weights"}, "not a model file"),
        "array": ([1, 2], "not a model file"),
    }
    files = {}
    for name, (content, pattern) in cases.items():
        path = tmp_path / f"{name}.json"
        path.write_text(json.dumps(content))  # json writes NaN / Infinity literals for non-finite floats
        files[name] = (path, pattern)
    for name, data, pattern in [("bad_json", b'{"schema_version": 1,', "not a model file"),
                                ("trailing_comma", b'{"weights": [1,],}', "not a model file"),
                                ("not_utf8", b'{"weights": "\xff"}', "not UTF-8")]:
        (tmp_path / f"{name}.json").write_bytes(data)
        files[name] = (tmp_path / f"{name}.json", pattern)
    return files


def test_bad_model_files_are_input_errors_naming_the_file(tmp_path):
    for name, (path, pattern) in bad_model_files(tmp_path).items():
        with pytest.raises(mlcbs.InputError, match=pattern) as e:
            mlcbs.load_model(path)
        assert str(path) in str(e.value), name
        done = run("-m", RMAP, "-a", rscen(2), "-k", 10, "--model", path)
        assert done.returncode == 2 and done.stdout == "", (name, done.stderr)
        assert str(path) in done.stderr and re.search(pattern, done.stderr), (name, done.stderr)


# ---- the executable ---------------------------------------------------------------------------------------

def padded(paths: list) -> list:
    makespan = max(len(p) for p in paths)
    return [list(p) + [p[-1]] * (makespan - len(p)) for p in paths]


def read_paths_file(path: Path) -> list:
    steps = [[tuple(map(int, xy)) for xy in re.findall(r"\((\d+),(\d+)\)", line.partition(":")[2])]
             for line in path.read_text().splitlines()]
    return [[step[a] for step in steps] for a in range(len(steps[0]))]


@pytest.mark.parametrize("o0_when_cardinals,shortlist", [(False, 0), (True, 0), (False, 3)])
@pytest.mark.parametrize("scen,k", [(1, 16), (3, 16), (7, 16), (2, 18)])
def test_model_in_the_executable_matches_the_python_linear_selector(tmp_path, scen, k, o0_when_cardinals, shortlist):
    weights = mlcbs.load_model(SHIPPED)
    inst = mlcbs.Instance.load(RMAP, rscen(scen), k)
    res = mlcbs.solve(inst, config=mlcbs.PAPER_BASELINE, selector="linear", linear_weights=weights, node_limit=20000,
                      o0_when_cardinals=o0_when_cardinals, shortlist=shortlist)
    paths = tmp_path / "paths.txt"
    # The paper's baseline with the model, as Python's solve() (whose default has no reasoning).
    hybrid = (["--o0WhenCardinals", "1"] if o0_when_cardinals else []) + (["--shortlist", shortlist] if shortlist else [])
    done = run("-m", RMAP, "-a", rscen(scen), "-k", k, "--model", SHIPPED, "--nodeLimit", 20000, "--outputPaths", paths,
               "--config", "CBSH2-WDG", *hybrid)
    assert done.returncode == 0, done.stderr
    s = summary(done.stdout)
    name = "CBSH2-WDG+ML" + ("+o0cardinals" if o0_when_cardinals else "") + (f"+shortlist{shortlist}" if shortlist else "")
    assert done.stdout.startswith(res.status) and s["solver"] == f"{name}:{SHIPPED}"
    assert (int(s["hl_expanded"]), int(s["hl_generated"]), int(s["ll_expanded"])) == \
           (res.stats["hl_expanded"], res.stats["hl_generated"], res.stats["ll_expanded"])
    assert int(s["cost"]) == res.cost and read_paths_file(paths) == padded(res.paths)
    # a model file gives the same run, named after the file
    done = run("-m", RMAP, "-a", rscen(scen), "-k", k, "--model", mlcbs.read_model(SHIPPED).path, "--nodeLimit", 20000,
               "--config", "CBSH2-WDG", *hybrid)
    assert summary(done.stdout)["hl_expanded"] == s["hl_expanded"]
    assert summary(done.stdout)["solver"] == f"{name}:{SHIPPED}"


@pytest.mark.parametrize("option,values,scen,k", [("o0_when_cardinals", (False, True), 2, 18), ("shortlist", (0, 3), 1, 16)])
def test_the_learned_selectors_options_change_the_search(option, values, scen, k):
    # so that the executable's match above with the option is a check that it passes it on
    weights = mlcbs.load_model(SHIPPED)
    inst = mlcbs.Instance.load(RMAP, rscen(scen), k)
    runs = [mlcbs.solve(inst, config=mlcbs.PAPER_BASELINE, selector="linear", linear_weights=weights, node_limit=20000, **{option: v})
            for v in values]
    assert runs[0].stats["hl_expanded"] != runs[1].stats["hl_expanded"]


@pytest.mark.parametrize("scen,k", [(1, 16), (2, 18)])
def test_a_shortlist_of_every_conflict_stays_optimal(scen, k):
    # O1 among all conflicts, its ties in the model's order: finishes where O1 and O0 do, with O0's optimal cost
    weights = mlcbs.load_model(SHIPPED)
    inst = mlcbs.Instance.load(RMAP, rscen(scen), k)
    short = mlcbs.solve(inst, config=mlcbs.PAPER_BASELINE, selector="linear", linear_weights=weights, node_limit=20000, shortlist=1_000_000)
    o1 = mlcbs.solve(inst, config=mlcbs.PAPER_BASELINE, selector="o1", node_limit=20000)
    o0 = mlcbs.solve(inst, config=mlcbs.PAPER_BASELINE, node_limit=20000)
    assert short.status == o1.status == o0.status == "optimal"
    assert short.cost == o0.cost == mlcbs.validate(inst, short.paths)
    assert short.solver == "CBSH2-WDG+ML+shortlist1000000"


def test_model_options_are_checked(tmp_path):
    base = ["-m", RMAP, "-a", rscen(2), "-k", 10]
    for extra, message in [(["--model", SHIPPED, "--selector", "o1"], "cannot be combined with --selector o1"),
                           (["--selector", "linear"], "needs weights"),
                           (["--o0WhenCardinals", "1"], "it needs --model"),
                           (["--model", SHIPPED, "--o0WhenCardinals", "2"], "--o0WhenCardinals"),
                           (["--selector", "o2", "--shortlist", "3"], "--shortlist is an option of O0 and of the learned selector, not of o2"),
                           (["--model", SHIPPED, "--shortlist", "-1"], "--shortlist"),
                           (["--model", SHIPPED, "--shortlist", "x"], "--shortlist"),
                           (["--model", "nowhere-ml-s"], "nowhere-ml-s: no shipped model"),
                           (["--model", str(tmp_path / "absent.json")], "absent.json: cannot open"),
                           (["--model", str(tmp_path)], "not a model file|is a directory"),
                           (["--labelFraction", "0.3"], "needs --collect"),
                           (["--collect", str(tmp_path / "c"), "--labelFraction", "0"], r"must be in \(0, 1\]"),
                           (["--collect", str(tmp_path / "c"), "--labelFraction", "nan"], r"must be in \(0, 1\]")]:
        done = run(*base, *extra)
        assert done.returncode == 2 and re.search(message, done.stderr), (extra, done.stderr)
    assert list(tmp_path.iterdir()) == []


def test_collect_writes_the_same_data_as_python(tmp_path):
    prefix = tmp_path / "run"
    done = run("-m", RMAP, "-a", rscen(1), "-k", 16, "--selector", "o1", "--collect", prefix, "--nodeLimit", 20000,
               "-o", tmp_path / "stats.csv")
    assert done.returncode == 0, done.stderr
    x, y, qid = load_svmlight_file(str(prefix) + ".svmrank", query_id=True)
    assert x.shape[1] == NF and x.shape[0] > 0 and set(y) == {0.0, 1.0} and qid.min() == 1
    with open(str(prefix) + ".csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == x.shape[0] and [int(r["qid"]) for r in rows] == list(qid)
    assert {r["instance"] for r in rows} == {"random-20-20-25-v1-test1-k16"}
    # the same collection from Python, in the executable's default configuration, gives the same file and search
    inst = mlcbs.Instance.load(RMAP, rscen(1), 16)
    default = {**mlcbs.configurations()[mlcbs.DEFAULT_CONFIGURATION], "selector": "o1"}
    with mlcbs.DatasetWriter(str(tmp_path / "py.svmrank"), str(tmp_path / "py.csv"), "x", first_qid=1,
                             label_fraction=0.2) as rec:
        res = mlcbs.solve(inst, config=mlcbs.PAPER_BASELINE, recorder=rec, node_limit=20000, **default)
    assert (tmp_path / "py.svmrank").read_bytes() == Path(str(prefix) + ".svmrank").read_bytes()
    assert int(summary(done.stdout)["hl_expanded"]) == res.stats["hl_expanded"]


def test_collect_follows_the_model_and_the_label_fraction(tmp_path):
    weights = mlcbs.load_model(SHIPPED)
    inst = mlcbs.Instance.load(RMAP, rscen(7), 16)
    with mlcbs.DatasetWriter(str(tmp_path / "py.svmrank"), str(tmp_path / "py.csv"), "x", first_qid=1,
                             label_fraction=0.5) as rec:
        res = mlcbs.solve(inst, config=mlcbs.PAPER_BASELINE, selector="linear", linear_weights=weights, recorder=rec, node_limit=20000)
    done = run("-m", RMAP, "-a", rscen(7), "-k", 16, "--model", SHIPPED, "--collect", tmp_path / "cli",
               "--labelFraction", 0.5, "--nodeLimit", 20000, "--config", "CBSH2-WDG")
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "cli.svmrank").read_bytes() == (tmp_path / "py.svmrank").read_bytes()
    assert int(summary(done.stdout)["hl_expanded"]) == res.stats["hl_expanded"]
    with open(tmp_path / "cli.csv") as f:
        chosen = [r for r in csv.DictReader(f) if r["chosen"] == "1"]
    assert len(chosen) == len(set(r["qid"] for r in chosen)) > 0  # one chosen conflict per recorded node


def test_collect_refuses_existing_files_before_solving(tmp_path):
    for existing in ("run.svmrank", "run.csv"):
        (tmp_path / existing).write_text("keep me\n")
        done = run("-m", RMAP, "-a", rscen(1), "-k", 16, "--collect", tmp_path / "run")
        assert done.returncode == 2 and "already exists" in done.stderr and done.stdout == ""
        assert (tmp_path / existing).read_text() == "keep me\n"
        assert sorted(p.name for p in tmp_path.iterdir()) == [existing]
        (tmp_path / existing).unlink()
    done = run("-m", RMAP, "-a", rscen(1), "-k", 16, "--collect", tmp_path / "nowhere" / "run")
    assert done.returncode == 4 and "nowhere" in done.stderr  # an unwritable output, found before the solve
    done = run("-m", RMAP, "-a", rscen(1), "-k", 16, "--collect", tmp_path / "x", "-o", tmp_path / "x.csv")
    assert done.returncode == 2 and "name the same file" in done.stderr


def test_a_collect_write_error_exits_4(tmp_path):
    # A file-size limit of 2 KB (with SIGXFSZ ignored, writes past it fail with EFBIG) makes the writes fail.
    prefix = tmp_path / "run"
    cmd = f"trap '' XFSZ; ulimit -f 4; exec {EXE} -m {RMAP} -a {rscen(1)} -k 16 --selector o1 --nodeLimit 20000 " \
          f"--collect {prefix}"
    done = subprocess.run(["sh", "-c", cmd], capture_output=True, text=True)
    assert done.returncode == 4 and ("run.svmrank" in done.stderr or "run.csv" in done.stderr), done.stderr


# ---- Hydra and the importance plot ------------------------------------------------------------------------

def experiment(*overrides, tmp_path):
    return subprocess.run([sys.executable, "-m", "mlcbs.experiments.experiment", *overrides, f"hydra.run.dir={tmp_path / 'run'}",
                           f"hydra.sweep.dir={tmp_path / 'multirun'}"], cwd=REPO, capture_output=True, text=True)


def test_hydra_ml_s_uses_the_maps_shipped_model(tmp_path):
    results = tmp_path / "runs.csv"
    done = experiment("map=random-20-20-25-v1", "solver=ml-s", "k=10", "scen=2", f"results={results}", tmp_path=tmp_path)
    assert done.returncode == 0, done.stderr[-3000:]
    with open(results) as f:
        row = next(csv.DictReader(f))
    inst = mlcbs.Instance.load(RMAP, rscen(2), 10)
    res = mlcbs.solve(inst, config=mlcbs.PAPER_BASELINE, selector="linear", linear_weights=mlcbs.load_model(SHIPPED))
    assert row["solver"] == "ML-S" and int(row["hl_expanded"]) == res.stats["hl_expanded"]
    missing = experiment("map=random-32-32-20", "solver=ml-o", "k=10", f"results={results}", tmp_path=tmp_path)
    assert missing.returncode != 0 and "no shipped model random-32-32-20-ml-o" in missing.stderr


def test_importance_groups_merges_and_plots(tmp_path):
    bars = importance.bars(np.arange(1, NF + 1, dtype=float))
    assert len(bars) == NF - 3 and sorted(i for b in bars for i in b.indices) == list(range(1, NF + 1))
    merged = {tuple(b.indices): b.weight for b in bars if len(b.indices) > 1}
    assert merged == {(15, 16): 31.0, (17, 26): 43.0, (18, 27): 45.0}
    assert [b.category for b in bars if 67 in b.indices] == ["mdd_wdg"]
    assert [b.category for b in bars if 3 in b.indices] == ["conflict"]
    out = tmp_path / "fig.png"
    done = subprocess.run([sys.executable, "-m", "mlcbs.learning.importance", SHIPPED, "--out", str(out)], capture_output=True,
                          text=True)
    assert done.returncode == 0, done.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    mlcbs.save_model(tmp_path / "two.json", np.ones(NF))
    importance.plot_importance([SHIPPED, tmp_path / "two.json"], tmp_path / "mean.png", top=10)
    assert (tmp_path / "mean.png").stat().st_size > 0
    bad = subprocess.run([sys.executable, "-m", "mlcbs.learning.importance", str(tmp_path / "absent.json"), "--out",
                          str(tmp_path / "x.png")], capture_output=True, text=True)
    assert bad.returncode == 2 and "absent.json" in bad.stderr and not (tmp_path / "x.png").exists()

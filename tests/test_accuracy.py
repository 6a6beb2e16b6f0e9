"""The Table 2 command on a real (small) test set: both averages, the paper beside them, missing parts named."""

from __future__ import annotations

import shutil

from conftest import REPO
from mlcbs.runs import InstanceSpec
from mlcbs import protocol
from mlcbs.learning import accuracy
from mlcbs.learning.collect import collect, merge
from mlcbs.model_files import model_path


def test_table2_reports_node_and_instance_means_and_names_what_is_missing(tmp_path):
    m = str(REPO / "maps" / "paper" / "random-20-20-25-v1.map")
    jobs = [InstanceSpec.random(m, 18, s) for s in (1, 5)]  # 2 instances with informative nodes
    list(collect(jobs, tmp_path / "random-test", time_limit=120, max_nodes_per_instance=30))
    merge([tmp_path / "random-test"], tmp_path / "random-20-20-25-v1-test")
    rows = accuracy.table(tmp_path, ["random", "room"], None)
    ml_s = next(r for r in rows if r["map"] == "random" and r["model"] == "ML-S")
    assert ml_s["queries"] > 0 and ml_s["instances"] == 2
    assert 0 <= ml_s["swapped_pairs"] <= 1 and 0 <= ml_s["top_pick_accuracy_per_instance"] <= 1
    assert ml_s["paper_swapped"] == 10.89 and ml_s["paper_top_pick"] == 69.03
    ml_o = next(r for r in rows if r["map"] == "random" and r["model"] == "ML-O")  # the paper's own ML-O column
    assert ml_o["paper_swapped"] == 19.64 and ml_o["paper_top_pick"] == 50.44
    assert next(r for r in rows if r["map"] == "room" and r["model"] == "ML-S")["missing"].startswith("no ")
    text = accuracy.markdown(rows)
    assert "| random | ML-S |" in text and "10.89" in text
    # With reasoning, the -tcr models and test sets: no test set here, and in a models folder holding only the
    # ML-S one, no ML-O model; each named as missing.
    tcr = accuracy.table(tmp_path, ["random"], None, protocol.REASONING_CONFIGURATION)
    assert [r["missing"].split(" /")[0] for r in tcr] == ["no test set", "no test set"]
    assert tcr[0]["missing"].endswith("random-20-20-25-v1-test-tcr.svmrank")
    models = tmp_path / "models"
    models.mkdir()
    shutil.copy(model_path("random-20-20-25-v1-ml-s-tcr"), models)
    for suffix in (".svmrank", ".csv"):  # the plain test set standing in for one collected with reasoning
        shutil.copy(tmp_path / f"random-20-20-25-v1-test{suffix}", tmp_path / f"random-20-20-25-v1-test-tcr{suffix}")
    tcr = accuracy.table(tmp_path, ["random"], models, protocol.REASONING_CONFIGURATION)
    assert tcr[0]["queries"] == ml_s["queries"] and tcr[1]["missing"] == "no model random-20-20-25-v1-ml-o-tcr"


def test_references_by_hand(tmp_path):
    # Node 1: O0's order picks the cardinal conflict 1 (labelled 0); 1 of 3 labelled. Node 2: two semis, the
    # earliest (t = 2, conflict 1) is picked and labelled 1; 1 of 2 labelled. Node 3: two non-cardinal conflicts,
    # the later one a corridor conflict, which O0 takes before the plain one (labelled 1); 1 of 2 labelled.
    (tmp_path / "t.csv").write_text(
        "qid,instance,node_id,depth,conflict,a1,a2,kind,loc1,loc2,t,cardinality,o1_score,label,chosen,reasoning\n"
        "1,x,0,0,0,0,1,vertex,5,-1,3,semi,10,1,0,none\n"
        "1,x,0,0,1,0,2,vertex,6,-1,4,cardinal,9,0,1,none\n"
        "1,x,0,0,2,1,2,edge,7,8,1,non,9,0,0,none\n"
        "2,x,1,1,0,0,1,vertex,5,-1,5,semi,11,0,0,none\n"
        "2,x,1,1,1,0,2,vertex,6,-1,2,semi,12,1,1,none\n"
        "3,x,2,1,0,0,1,vertex,5,-1,1,non,12,0,0,none\n"
        "3,x,2,1,1,0,2,vertex,6,-1,2,non,11,1,1,corridor\n")
    refs = accuracy.references(tmp_path / "t.svmrank")
    assert refs["labelled_share"] == (1 / 3 + 1 / 2 + 1 / 2) / 3
    assert refs["o0_top_pick"] == 2 / 3


def test_references_read_the_reasoning_from_the_features_of_an_older_sidecar(tmp_path):
    # A sidecar without the reasoning column (written before it): the rank within a class comes from features 68
    # (target) and 69 (corridor). Node 1: the target conflict goes first (labelled 1). Node 2: no reasoning
    # features, so the earliest (labelled 0).
    (tmp_path / "t.csv").write_text(
        "qid,instance,node_id,depth,conflict,a1,a2,kind,loc1,loc2,t,cardinality,o1_score,label,chosen\n"
        "1,x,0,0,0,0,1,vertex,5,-1,1,non,10,0,0\n"
        "1,x,0,0,1,0,2,target,6,-1,4,non,9,1,1\n"
        "2,x,1,1,0,0,1,vertex,5,-1,2,semi,11,0,0\n"
        "2,x,1,1,1,0,2,vertex,6,-1,3,semi,10,1,1\n")
    (tmp_path / "t.svmrank").write_text("0 qid:1 1:0.5\n1 qid:1 68:1\n0 qid:2 1:1\n1 qid:2 1:0\n")
    assert accuracy.references(tmp_path / "t.svmrank")["o0_top_pick"] == 0.5
    # Merged with newer folders, such a sidecar's rows say 'unknown' (mlcbs.learning.collect): read from the features too.
    # Node 2 then says 'corridor' for its later conflict, which O0 takes first (labelled 1).
    lines = (tmp_path / "t.csv").read_text().splitlines()
    splits = ["reasoning", "unknown", "unknown", "none", "corridor"]
    (tmp_path / "t.csv").write_text("".join(f"{line},{split}\n" for line, split in zip(lines, splits)))
    assert accuracy.references(tmp_path / "t.svmrank")["o0_top_pick"] == 1.0


def test_an_existing_output_is_refused_before_any_work(tmp_path, capsys):
    out = tmp_path / "table2.md"
    out.write_text("kept\n")
    assert accuracy.main(["--data", str(tmp_path / "nothing"), "--out", str(out)]) == 2
    assert "already exists" in capsys.readouterr().err and out.read_text() == "kept\n"

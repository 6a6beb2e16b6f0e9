"""mlcbs-report on a small hand-made results file: success rates, PAR10, means over the commonly solved
instances, the improvement row, geometric-mean ratios, and the plots."""

from __future__ import annotations

import math
import subprocess
import sys

import pandas as pd
import pytest

from mlcbs.experiments import report

# Two solvers on map m (two scenario files of one map, k = 10 and 20), a 60 s limit. By hand:
# k=10: CBSH2 solves s1 (1 s, 100 nodes), s2 (3 s, 300); ML-S solves s1 (0.5 s, 50, oracle 0.1 s) and s3 (10 s);
#       ML-S stops on s2 at the memory limit (unsolved: 10 x the limit in PAR10). Commonly solved: s1.
# k=20: CBSH2 solves s1 (2 s, 200); ML-S s1 (1 s, 100) and s2 (4 s, 400). Commonly solved: s1.
ROWS = """map,scen,k,solver,seed,status,cost,lower_bound,runtime_s,hl_expanded,time_oracle_s,time_limit
m.map,s1.scen,10,CBSH2-WDG,0,optimal,50,50,1.0,100,0.0,60
m.map,s2.scen,10,CBSH2-WDG,0,optimal,51,51,3.0,300,0.0,60
m.map,s3.scen,10,CBSH2-WDG,0,timeout,,40,60.0,9000,0.0,60
m.map,s1.scen,10,ML-S,0,optimal,50,50,0.5,50,0.1,60
m.map,s2.scen,10,ML-S,0,memory_limit,,45,5.0,800,0.5,60
m.map,s3.scen,10,ML-S,0,optimal,52,52,10.0,1000,1.0,60
m.map,s1.scen,20,CBSH2-WDG,0,optimal,90,90,2.0,200,0.0,60
m.map,s2.scen,20,CBSH2-WDG,0,timeout,,80,60.0,7000,0.0,60
m.map,s1.scen,20,ML-S,0,optimal,90,90,1.0,100,0.2,60
m.map,s2.scen,20,ML-S,0,optimal,95,95,4.0,400,0.4,60
"""


@pytest.fixture
def results(tmp_path):
    path = tmp_path / "runs.csv"
    path.write_text(ROWS)
    return path


def row(t, kind, k, solver):
    sel = (t["row"] == kind) & (t["solver"] == solver) & ((t["k"] == k) if k is not None else True)
    assert sel.sum() == 1
    return t[sel].iloc[0]


def test_hand_computed_table(results):
    t = report.table(report.load([results]), "CBSH2-WDG")
    a, b = row(t, "k", 10, "CBSH2-WDG"), row(t, "k", 10, "ML-S")
    assert (a["runs"], a["solved"], a["commonly_solved"]) == (3, 2, 1)
    assert a["success_pct"] == pytest.approx(200 / 3) and b["success_pct"] == pytest.approx(200 / 3)
    assert (a["solved_with_baseline"], b["solved_with_baseline"]) == (2, 1)
    assert (a["runtime_s"], a["ct_nodes"], b["runtime_s"], b["ct_nodes"]) == (1.0, 100, 0.5, 50)
    assert b["oracle_s"] == pytest.approx(0.1) and b["search_s"] == pytest.approx(0.4)
    assert a["par10_s"] == pytest.approx((1 + 3 + 600) / 3)
    assert b["par10_s"] == pytest.approx((0.5 + 600 + 10) / 3)  # memory_limit counts as unsolved
    a, b = row(t, "k", 20, "CBSH2-WDG"), row(t, "k", 20, "ML-S")
    assert (a["success_pct"], b["success_pct"]) == (50.0, 100.0)
    assert (a["runtime_s"], b["runtime_s"], a["ct_nodes"], b["ct_nodes"]) == (2.0, 1.0, 200, 100)
    assert (a["par10_s"], b["par10_s"]) == (pytest.approx(301), pytest.approx(2.5))
    gain = row(t, "improvement", None, "ML-S")  # the map's commonly solved instances, k pooled: (1+2)/2 vs (0.5+1)/2
    assert gain["runtime_s"] == pytest.approx(50.0) and gain["ct_nodes"] == pytest.approx(50.0)
    assert gain["par10_s"] == pytest.approx(100 * (1 - (0.5 + 600 + 10 + 1 + 4) / (1 + 3 + 600 + 2 + 600)))
    assert row(t, "overall", None, "CBSH2-WDG")["success_pct"] == 60.0
    assert row(t, "overall", None, "ML-S")["success_pct"] == 80.0


def test_hand_computed_ratios(results):
    r = report.ratios(report.load([results]), "CBSH2-WDG")
    assert list(zip(r["map"], r["k"])) == [("m", "all"), ("m", "10"), ("m", "20"), ("all", "all")]
    for scope in ("m", "all"):
        x = r[(r["map"] == scope) & (r["k"] == "all")].iloc[0]
        assert x["instances"] == 2  # k=10 s1 and k=20 s1: both ratios 0.5
        assert (x["runtime_ratio"], x["ct_nodes_ratio"]) == (pytest.approx(0.5), pytest.approx(0.5))
        assert math.isnan(x["runtime_ci_low"]) and math.isnan(x["runtime_ci_high"])  # no interval from 2 instances
        assert x["runtime_wilcoxon_p"] == pytest.approx(0.5)  # two pairs, both the same sign: p = 2 / 2^2
    for k in ("10", "20"):  # one instance each (s1): 0.5 / 1 and 1 / 2 s, 50 / 100 and 100 / 200 nodes
        x = r[(r["map"] == "m") & (r["k"] == k)].iloc[0]
        assert (x["instances"], x["runtime_ratio"], x["ct_nodes_ratio"]) == (1, pytest.approx(0.5), pytest.approx(0.5))
        assert math.isnan(x["runtime_wilcoxon_p"])


def test_the_command_writes_markdown_csv_and_plots(results, tmp_path):
    out = tmp_path / "report"
    done = subprocess.run([sys.executable, "-m", "mlcbs.experiments.report", str(results), "--out", str(out)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    md = (out / "table.md").read_text()
    assert "| 10 | CBSH2-WDG | 3 | 66.7 | 2 (2) | 1 | 1.000 | 100 | 0.000 | 1.000 | 201.33 |" in md
    assert "| 10 | ML-S | 3 | 66.7 | 2 (1) | 1 | 0.500 | 50 | 0.100 | 0.400 | 203.50 |" in md
    # An improvement says what the paired test on the same instances calls it (2 pairs: p = 0.5).
    assert "| | improvement over CBSH2-WDG: ML-S | 5 | 80.0 | 4 | 2 | 50.0% (not significant, p = 0.5) | 50.0% (not significant, p = 0.5) | | | 49.0% |" in md
    assert md in done.stdout
    csv = pd.read_csv(out / "table.csv")
    assert set(csv["row"]) == {"k", "improvement", "overall"}
    assert "| m | all | ML-S | CBSH2-WDG | 2 | 0.500 [fewer than 5 instances] | 0.5 |" in (out / "ratios.md").read_text()
    for png in ("success_vs_k.png", "success_vs_time.png", "runtime_scatter.png"):
        assert (out / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", png
    for pdf in ("success_vs_k.pdf", "success_vs_time.pdf", "runtime_scatter.pdf"):  # for a paper, beside the PNG
        assert (out / pdf).read_bytes().startswith(b"%PDF"), pdf
    assert report.paper_name("room-32-32-4") == "room (room-32-32-4)" and report.paper_name("m") == "m"


def test_an_old_file_needs_the_time_limit(tmp_path):
    old = tmp_path / "old.csv"
    old.write_text("\n".join(line.rsplit(",", 1)[0] for line in ROWS.splitlines()) + "\n")
    with pytest.raises(ValueError, match="give --time-limit"):
        report.load([old])
    assert report.main([str(old), "--out", str(tmp_path / "o"), "--no-plots"]) == 2
    assert report.main([str(old), "--out", str(tmp_path / "o"), "--no-plots", "--time-limit", "60"]) == 0
    t = report.table(report.load([old], time_limit=60), "CBSH2-WDG")
    assert row(t, "k", 10, "CBSH2-WDG")["par10_s"] == pytest.approx((1 + 3 + 600) / 3)


def test_maps_differing_in_a_version_suffix_are_one_map_and_repeated_rows_count_once(tmp_path):
    path = tmp_path / "r.csv"
    text = ROWS.replace("m.map,s1.scen,10", "m-v2.map,s1.scen,10")
    path.write_text(text + text.splitlines()[1] + "\n")  # a repeated run
    df = report.load([path])
    assert set(df["family"]) == {"m"} and len(df) == 10
    assert math.isclose(report.table(df, "CBSH2-WDG").query("row == 'overall'")["runs"].sum(), 10)


def test_no_interval_from_fewer_than_five_instances_and_a_variant_is_named_as_one(results, tmp_path):
    r = report.ratios(report.load([results]), "CBSH2-WDG")
    assert "0.500 [fewer than 5 instances]" in report.ratios_markdown(r)
    # An ML-S row that ran with o0_when_cardinals (the job column says so) is the variant, not the paper's ML-S.
    job = '{"options": {"selector": "linear", "o0_when_cardinals": true, "heuristic": "wdg"}}'
    rows = results.read_text().splitlines()
    variant = tmp_path / "variant.csv"
    variant.write_text("\n".join([rows[0] + ",job"] + [f'{line},"{job.replace(chr(34), chr(34) * 2)}"'
                                                         if ",ML-S," in line else line + "," for line in rows[1:]]) + "\n")
    assert set(report.load([variant])["label"]) == {"CBSH2-WDG", "ML-S+o0cardinals"}

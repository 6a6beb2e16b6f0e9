"""The frontier benchmark (benchmarks.frontier): the report's counts, ratios and criteria on hand-made
CSVs, and a run on a tiny instance that resumes, refuses another clock or limit and survives a crashed run."""

import dataclasses
import shutil
from pathlib import Path

import pandas as pd
import pytest

from benchmarks import frontier, frontier_report
from mlcbs.files import read_rows

REPO = Path(__file__).resolve().parents[1]
MAPS = REPO / "maps" / "movingai"
EXE = shutil.which("mlcbs")
if EXE is None:
    pytest.fail("the mlcbs executable is not on PATH (pip install .)", pytrace=False)
ML = "CBSH2-WDG+T+C+R+ML"
CONFIGS = ["CBSH2-WDG", "CBSH2-WDG+T+C+R", ML]


def write_results(path: Path, rows: list[tuple]) -> Path:
    """rows: (config or solver, scen, status, cost, runtime_s, hl_expanded[, k]), room-32-32-4, k = 30 unless given."""
    pd.DataFrame([dict(map="room-32-32-4.map", scen=f"room-32-32-4-random-{s}.scen", k=(*k, 30)[0], solver=c,
                       status=st, cost=cost, runtime_s=t, hl_expanded=n, clock="cpu", time_limit=30)
                  for c, s, st, cost, t, n, *k in rows]).to_csv(path, index=False)
    return path


def write_reference(path: Path, rows: list[tuple]) -> Path:
    """rows: (solver, scen, status, cost, runtime_s), room-32-32-4 k = 30; plus suite p1 at k = 25: CBSH2-RTC-wdg
    solving scenario 1 (the speed check's instance) but not 2, and CBSH2-RTC-full on 9."""
    rows = [("frontier", 30, *r) for r in rows] + [("p1", 25, "CBSH2-RTC-wdg", 1, "optimal", 50, 1.0),
                                                   ("p1", 25, "CBSH2-RTC-wdg", 2, "timeout", None, 30),
                                                   ("p1", 25, "CBSH2-RTC-full", 9, "optimal", 1, 0.001)]
    pd.DataFrame([dict(suite=su, map="room-32-32-4", k=k, scen=s, solver=c, status=st, cost=cost, runtime_s=t,
                       hl_expanded=1, peak_rss_mb=1, time_limit_s=30) for su, k, c, s, st, cost, t in rows]
                 ).to_csv(path, index=False)
    return path


MODEL_SOLVER = f"{ML}:room-32-32-4-ml-o"
OURS = [("CBSH2-WDG", 1, "optimal", 100, 2.0, 40), ("CBSH2-WDG", 2, "timeout", None, 30, 9),
        ("CBSH2-WDG", 3, "timeout", None, 30, 9),
        ("CBSH2-WDG+T+C+R", 1, "optimal", 100, 0.5, 10), ("CBSH2-WDG+T+C+R", 2, "optimal", 200, 1.0, 5),
        ("CBSH2-WDG+T+C+R", 3, "timeout", None, 30, 9),
        (MODEL_SOLVER, 1, "optimal", 100, 0.4, 20), (MODEL_SOLVER, 2, "optimal", 200, 2.0, 5),
        (MODEL_SOLVER, 3, "optimal", 300, 8.0, 7),
        # the speed check's rerun of a p1 instance: not part of the frontier tables
        ("CBSH2-WDG", 1, "optimal", 50, 0.3, 3, 25)]
REFERENCE = [("CBSH2-RTC-full", 1, "optimal", 100, 1.0), ("CBSH2-RTC-full", 2, "optimal", 200, 2.0),
             ("CBSH2-RTC-full", 3, "timeout", None, 30),
             ("CBSH2-RTC-CHBP", 1, "optimal", 100, 1.0), ("CBSH2-RTC-CHBP", 2, "optimal", 200, 1.0),
             ("CBSH2-RTC-CHBP", 3, "timeout", None, 30)]


def line(text: str, start: str) -> str:
    """The first line of the report starting so (a (map, k) has one in each table)."""
    found = [s for s in text.splitlines() if s.startswith(start)]
    assert found, (start, text)
    return found[0]


def test_report_counts_ratios_and_criteria(tmp_path):
    text = frontier_report.report_file(write_results(tmp_path / "f.csv", OURS), CONFIGS,
                                       write_reference(tmp_path / "ref.csv", REFERENCE))
    assert line(text, "room-32-32-4              30").split() == ["room-32-32-4", "30", "1/3", "2/3", "3/3", "2", "2"]
    assert line(text, "total").split() == ["total", "1/3", "2/3", "3/3", "2", "2"]
    # only scen 1 is solved by all three: its CT nodes and runtime
    assert "on the 1 instances every configuration solves" in text
    assert line(text, "all").split() == ["all", "1", "40", "/", "2.00", "10", "/", "0.50", "20", "/", "0.40"]
    # ratios: T+C+R / full (0.5/1 * 1/2)^(1/2); ML / CHBP (0.4/1 * 2/1)^(1/2)
    assert "(no frontier rows in the reference)" in line(text, "CBSH2-RTC-wdg")
    assert line(text, "CBSH2-RTC-full").split()[1:12] == ["2", "2", "|", "2.00x", "on", "1",
                                                          "2", "|", "0.50x", "on", "2"]
    assert f"{(0.4 * 2.0) ** 0.5:.2f}x on 2" in line(text, "CBSH2-RTC-CHBP")
    assert line(text, "(a)").startswith("(a) PASS  best reasoning configuration CBSH2-WDG+T+C+R solved 2 >= "
                                        "CBSH2-RTC-full 2")
    assert line(text, "(b)").startswith("(b) PASS") and "0.50x on 2" in line(text, "(b)")
    # the frontier suite has no CBSH2-RTC-wdg rows here either: (c) is on p1, 0.3 / 1.0 where both solve
    assert line(text, "(c)").startswith("(c) info  CBSH2-WDG rerun / CBSH2-RTC-wdg runtime geometric mean 0.30x "
                                        "on 1 solved by both on the reference suite p1 (1 instances rerun)")
    assert "room-32-32-4              25" not in text
    assert line(text, "(d)").startswith(f"(d) PASS  {ML} solved 3 > CBSH2-RTC-CHBP 2")
    assert "partial" not in text
    assert line(text, "optimal costs disagreeing").endswith(": 0 instances")
    # the targets against CHBP: 40 solved, CT nodes <= 1.0x and runtime <= 0.4x on the instances both solve
    assert line(text, "  FAIL  CBSH2-WDG+T+C+R solved").endswith("solved 2 of 3, target >= 3")  # 40 of 45
    assert f"CT nodes {50 ** 0.5:.2f}x on 2 both solve, target <= 1.0x" in line(text, "  FAIL  CBSH2-WDG+T+C+R CT")
    assert f"runtime {0.5 ** 0.5:.2f}x on 2 both solve" in line(text, "  FAIL  CBSH2-WDG+T+C+R runtime")


def test_movingai_report_has_its_own_targets(tmp_path):
    # 1.2x CHBP's solved count, 0.5x its runtime, no map where it solves more; CHBP solves scenarios 1 and 2
    results = write_results(tmp_path / "f.csv", OURS)
    text = frontier_report.report_file(results, CONFIGS, write_reference(tmp_path / "ref.csv", REFERENCE), "movingai")
    assert "target >= 40" not in text and "the MovingAI suite's" in text
    assert line(text, "  FAIL  CBSH2-WDG+T+C+R solved").endswith("solved 2, 1.00x CBSH2-RTC-CHBP's 2, target >= 3")
    assert f"runtime {0.5 ** 0.5:.2f}x on 2 both solve, target <= 0.5x" in line(text, "  FAIL  CBSH2-WDG+T+C+R runtime")
    assert line(text, "  PASS  CBSH2-WDG+T+C+R maps").endswith("solves more: none (more than it on 0)")
    assert line(text, f"  PASS  {ML} solved").endswith("solved 3, 1.50x CBSH2-RTC-CHBP's 2, target >= 3")
    assert line(text, f"  PASS  {ML} maps").endswith("none (more than it on 1)")
    # CHBP solving all three: room-32-32-4 is a map where it solves more than T+C+R
    ref = [r if r[:2] != ("CBSH2-RTC-CHBP", 3) else ("CBSH2-RTC-CHBP", 3, "optimal", 300, 1.0) for r in REFERENCE]
    text = frontier_report.report_file(results, CONFIGS, write_reference(tmp_path / "ref3.csv", ref), "movingai")
    assert line(text, "  FAIL  CBSH2-WDG+T+C+R maps").endswith("solves more: room-32-32-4 (more than it on 0)")


def test_report_fails_criteria_and_lists_cost_disagreements(tmp_path):
    # T+C+R solves scen 2 only, slower than the reference (2.56 / 2); ML finds another cost there
    ours = [r for r in OURS if r[0] != "CBSH2-WDG+T+C+R" and r[:2] != (MODEL_SOLVER, 2)]
    ours += [("CBSH2-WDG+T+C+R", 1, "timeout", None, 30, 9), ("CBSH2-WDG+T+C+R", 2, "optimal", 200, 2.56, 5),
             ("CBSH2-WDG+T+C+R", 3, "timeout", None, 30, 9), (MODEL_SOLVER, 2, "optimal", 201, 2.0, 5)]
    ref = [r for r in REFERENCE if r[0] != "CBSH2-RTC-CHBP"] + [("CBSH2-RTC-CHBP", s, "optimal", 100 * s, 1.0)
                                                                for s in (1, 2, 3)]
    ref = [r if r[:2] != ("CBSH2-RTC-CHBP", 3) else (*r[:3], 300, 1.0) for r in ref]
    text = frontier_report.report_file(write_results(tmp_path / "f.csv", ours), CONFIGS,
                                       write_reference(tmp_path / "ref.csv", ref))
    assert line(text, "(a)").startswith("(a) FAIL  best reasoning configuration CBSH2-WDG+T+C+R solved 1 >= "
                                        "CBSH2-RTC-full 2")
    assert line(text, "(b)").startswith("(b) FAIL") and "1.28x on 1" in line(text, "(b)")
    assert line(text, "(d)").startswith(f"(d) FAIL  {ML} solved 3 > CBSH2-RTC-CHBP 3")
    assert line(text, "optimal costs disagreeing").endswith(": 1 instances")
    assert line(text, "  room-32-32-4 k=30 scen 2:").count("200") == 3 and "201" in text


def test_run_resumes_and_refuses_other_settings(tmp_path, monkeypatch, capsys):
    monkeypatch.setitem(frontier.SUITES, "frontier", dataclasses.replace(frontier.FRONTIER, maps=(("empty-16-16", (2,)),),
                                                                              scenarios=(1, 2)))
    monkeypatch.setattr(frontier, "ML_MODEL", "room-32-32-4-ml-o")
    csv = tmp_path / "f.csv"
    args = ["--maps", str(MAPS), "--csv", str(csv), "--time-limit", "5", "--exe", EXE,
            "--reference", str(tmp_path / "none.csv")]
    assert frontier.main(args + ["--configs", "CBSH2-WDG", ML]) == 0
    rows = list(read_rows(csv))
    # instance-major: both configurations of scenario 1 before scenario 2
    assert [(r["scen"], r["solver"]) for r in rows] == [
        (f"empty-16-16-random-{s}.scen", c) for s in (1, 2) for c in ("CBSH2-WDG", f"{ML}:room-32-32-4-ml-o")]
    assert {(r["status"], r["clock"], r["time_limit"]) for r in rows} == {("optimal", "cpu", "5")}
    assert (tmp_path / "f_table.txt").read_text().startswith(f"results: {csv} (clock=cpu, time_limit=5")
    capsys.readouterr()
    assert frontier.main(args + ["--configs", "CBSH2-WDG", ML, "CBSH2-WDG+T"]) == 0
    assert capsys.readouterr().out.startswith(f"2 runs to do (4 in {csv})")
    assert len(list(read_rows(csv))) == 6
    assert frontier.main(args + ["--configs", "CBSH2-WDG", ML, "CBSH2-WDG+T"]) == 0
    assert capsys.readouterr().out.startswith(f"0 runs to do (6 in {csv})")
    assert frontier.main([*args, "--clock", "wall"]) == 2
    assert frontier.main([*args[:5], "6", *args[6:]]) == 2
    err = capsys.readouterr().err
    assert f"{csv}, line 2: measured with clock=cpu time_limit=5, not clock=wall" in err
    assert "not clock=cpu time_limit=6" in err
    assert len(list(read_rows(csv))) == 6


def test_a_crashed_run_is_an_unsolved_row(tmp_path):
    crash = tmp_path / "crash"
    crash.write_text("#!/bin/sh\nkill -9 $$\n")
    crash.chmod(0o755)
    run = frontier.job("CBSH2-WDG", MAPS, "room-32-32-4", 30, 1)
    row = frontier.run_one(str(crash), run, 1, "cpu", 100, ["map", "scen", "k", "solver", "status", "cost"])
    assert row == {"map": "room-32-32-4.map", "scen": "room-32-32-4-random-1.scen", "k": 30, "solver": "CBSH2-WDG",
                   "status": "crashed", "cost": "", "clock": "cpu", "time_limit": "1"}


def test_speed_check_reruns_the_p1_instances_cbsh2_rtc_wdg_solved(tmp_path):
    ref = write_reference(tmp_path / "ref.csv", REFERENCE)
    assert [(r.config, r.scen_name(), r.k) for r in frontier.speed_runs(MAPS, ref)] == [
        ("CBSH2-WDG", "room-32-32-4-random-1.scen", 25)]


def test_validation_scenarios_with_one_model_compare_no_reference(tmp_path, monkeypatch, capsys):
    # Scenarios away from the reference's 1-5 validate a model choice: no reference, no speed check.
    monkeypatch.setitem(frontier.SUITES, "frontier", dataclasses.replace(frontier.FRONTIER, maps=(("empty-16-16", (2,)),),
                                                                              scenarios=(1, 2)))
    monkeypatch.setattr(frontier, "ML_MODEL", "room-32-32-4-ml-o")
    ref = write_reference(tmp_path / "ref.csv", REFERENCE)
    csv = tmp_path / "v.csv"
    assert frontier.main(["--maps", str(MAPS), "--csv", str(csv), "--time-limit", "5", "--exe", EXE,
                          "--reference", str(ref), "--scenarios", "6", "7", "--model", "room-32-32-4-ml-s-tcr",
                          "--configs", "CBSH2-WDG", ML]) == 0
    assert capsys.readouterr().out.startswith("4 runs to do")
    assert [(r["scen"], r["solver"]) for r in read_rows(csv)] == [
        (f"empty-16-16-random-{s}.scen", c) for s in (6, 7) for c in ("CBSH2-WDG", f"{ML}:room-32-32-4-ml-s-tcr")]
    assert "CBSH2-RTC" not in (tmp_path / "v_table.txt").read_text()

"""The standalone executable: summary line, stats CSV (appended, one header), paths file format."""

from __future__ import annotations

import csv
import re
import shutil
import subprocess

import pytest

import mlcbs

EXE = shutil.which("mlcbs")
if EXE is None:  # these tests must fail, not skip, without it: `pip install .` puts it on PATH
    pytest.fail("the mlcbs executable is not on PATH (pip install .)", pytrace=False)

EXPECTED_COLUMNS = ["map", "scen", "k", "solver", "seed", "status", "cost", "lower_bound", "root_cost",
                    "hl_expanded", "hl_generated", "ll_expanded", "runtime_s", "peak_rss_mb"]


def run(*args):
    return subprocess.run([EXE, *map(str, args)], capture_output=True, text=True)


def test_summary_csv_and_paths(tmp_path, maps):
    m, s = maps / "random-32-32-20.map", maps / "random-32-32-20-random-2.scen"
    stats, paths = tmp_path / "stats.csv", tmp_path / "paths.txt"
    for seed in (0, 1):
        done = run("-m", m, "-a", s, "-k", 12, "-t", 30, "-o", stats, "--outputPaths", paths, "--seed", seed)
        assert done.returncode == 0, done.stderr
        assert re.match(r"optimal cost=\d+ lower_bound=\d+ root_cost=\d+ hl_expanded=\d+", done.stdout)

    rows = list(csv.DictReader(open(stats)))
    assert len(rows) == 2 and list(rows[0])[: len(EXPECTED_COLUMNS)] == EXPECTED_COLUMNS
    assert open(stats).read().count("map,scen,k") == 1
    assert [r["seed"] for r in rows] == ["0", "1"] and {r["status"] for r in rows} == {"optimal"}
    assert {"time_low_level_s", "time_conflicts_s", "time_other_s"} <= set(rows[0])

    # paths: "t:(x,y),(x,y),...," per time step; parse back and validate independently.
    inst = mlcbs.Instance.load(str(m), str(s), 12)
    lines = open(paths).read().splitlines()
    per_step = []
    for t, line in enumerate(lines):
        head, _, body = line.partition(":")
        assert int(head) == t and body.endswith(",")
        per_step.append([tuple(map(int, xy)) for xy in re.findall(r"\((\d+),(\d+)\)", body)])
    assert all(len(step) == 12 for step in per_step)
    agent_paths = [[step[a] for step in per_step] for a in range(12)]
    assert mlcbs.validate(inst, agent_paths) == int(rows[-1]["cost"])


def test_timeout_row_has_empty_cost_and_a_lower_bound(tmp_path, maps):
    stats = tmp_path / "stats.csv"
    done = run("-m", maps / "random-32-32-20.map", "-a", maps / "random-32-32-20-random-1.scen", "-k", 60,
               "-t", 0.5, "-o", stats)
    assert done.returncode == 0 and done.stdout.startswith("timeout cost=-")
    row = next(csv.DictReader(open(stats)))
    assert row["status"] == "timeout" and row["cost"] == "" and int(row["lower_bound"]) >= int(row["root_cost"])


def test_refuses_to_append_to_a_foreign_csv(tmp_path, maps):
    stats = tmp_path / "other.csv"
    stats.write_text("a,b,c\n1,2,3\n")
    done = run("-m", maps / "empty-16-16.map", "-a", maps / "empty-16-16-random-1.scen", "-k", 3, "-o", stats)
    assert done.returncode == 2 and "different header" in done.stderr
    assert stats.read_text() == "a,b,c\n1,2,3\n"


def test_help_exits_zero():
    done = run("--help")
    assert done.returncode == 0 and "usage: mlcbs" in done.stdout


def test_the_default_is_the_strongest_configuration_and_config_names_the_others(tmp_path, maps):
    # Named configurations (one registry, cpp/options/configurations.hpp): each name is the engine's name
    # of its options; the executable's default is CBSH2-WDG+T+C+R+CH, the paper's baseline CBSH2-WDG.
    configs = mlcbs.configurations()
    assert list(configs)[:5] == ["CBS", "ICBS", "CBSH-CG", "CBSH-DG", "CBSH2-WDG"] and len(configs) == 20
    assert mlcbs.DEFAULT_CONFIGURATION == "CBSH2-WDG+T+C+R+CH" and mlcbs.PAPER_BASELINE == "CBSH2-WDG"
    inst = mlcbs.Instance.load(str(maps / "random-32-32-20.map"), str(maps / "random-32-32-20-random-1.scen"), 30)
    for name, options in configs.items():
        assert mlcbs.solve(inst, node_limit=1, **options).solver == name
    base = [EXE, "-m", str(maps / "random-32-32-20.map"), "-a", str(maps / "random-32-32-20-random-1.scen"), "-k", "30"]
    runs = {}
    for name, extra in [("default", []), ("baseline", ["--config", "CBSH2-WDG"]),
                        ("override", ["--target", "0", "--config", "CBSH2-WDG+T+C"])]:  # options override --config
        done = subprocess.run(base + extra, capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        runs[name] = dict(kv.split("=") for kv in done.stdout.split()[1:])
    assert runs["default"]["solver"] == "CBSH2-WDG+T+C+R+CH" and runs["baseline"]["solver"] == "CBSH2-WDG"
    assert runs["override"]["solver"] == "CBSH2-WDG+C"
    for name, config in [("default", "CBSH2-WDG+T+C+R+CH"), ("baseline", "CBSH2-WDG")]:
        res = mlcbs.solve(inst, **configs[config])
        assert int(runs[name]["hl_expanded"]) == res.stats["hl_expanded"] and int(runs[name]["cost"]) == res.cost
    bad = subprocess.run(base + ["--config", "CBSH3"], capture_output=True, text=True)
    assert bad.returncode == 2 and "unknown configuration 'CBSH3': one of CBS, ICBS" in bad.stderr

"""Bad .map / .scen input and bad CLI arguments give a clear "file:line: problem" error.

Fixtures live in tests/fixtures/bad/: good.map (4x3, one wall at (1,1)) and good.scen
(3 agents) are the base; every other file changes exactly one thing in one of them.
Each case is checked through Python (mlcbs.InputError, a ValueError) and through the
`mlcbs` executable (exit status 2, message on stderr, input files untouched).
"""
import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

import mlcbs

FIX = Path(__file__).parent / "fixtures" / "bad"
GOOD_MAP, GOOD_SCEN = "good.map", "good.scen"


def exact(text):
    """Regex for a literal message; the file name in it may be preceded by a directory."""
    return re.escape(text) + "$"


# (id, map file, scen file, k, expected message: literal text the error must end with)
MAP_CASES = [
    ("map_empty", "map_empty.map", "map_empty.map:1: malformed header: file ends before 'type'"),
    ("map_no_type", "map_no_type.map",
     "map_no_type.map:1: malformed header: expected 'type <name>', got 'height 3'"),
    ("map_height_not_a_number", "map_height_nan.map", "map_height_nan.map:2: height 'three' is not an integer"),
    ("map_no_map_line", "map_no_map_line.map",
     "map_no_map_line.map:4: malformed header: expected 'map', got '....'"),
    # Too few rows: points at the 'height' line; too many: at the first extra row.
    ("map_too_few_rows", "map_few_rows.map", "map_few_rows.map:2: map has 2 rows, header says height 3"),
    ("map_too_many_rows", "map_many_rows.map", "map_many_rows.map:8: map has 4 rows, header says height 3"),
    ("map_wrong_row_length", "map_row_length.map",
     "map_row_length.map:6: map row 1 has 5 characters, expected width 4"),
    ("map_unknown_character", "map_unknown_char.map",
     "map_unknown_char.map:6: unknown map character 'x' at column 2"),
    ("map_missing", "no_such_file.map", "no_such_file.map: cannot open file for reading: No such file or directory"),
]

SCEN_CASES = [
    ("scen_empty", "scen_empty.scen", 3, "scen_empty.scen:1: malformed header: file ends before 'version'"),
    ("scen_no_version", "scen_no_version.scen", 3,
     "scen_no_version.scen:1: malformed header: expected 'version <number>', got '0\tgood.map\t4\t3\t0\t0\t3\t2\t5'"),
    ("scen_bad_version", "scen_bad_version.scen", 3,
     "scen_bad_version.scen:1: malformed header: expected 'version <number>', got 'version one'"),
    ("scen_wrong_field_count", "scen_field_count.scen", 3,
     "scen_field_count.scen:3: expected 9 fields (bucket map width height sx sy gx gy length), got 8"),
    ("scen_not_integer", "scen_not_integer.scen", 3, "scen_not_integer.scen:3: goal x '1.5' is not an integer"),
    ("scen_start_blocked", "scen_start_blocked.scen", 3,
     "scen_start_blocked.scen:3: start (1,1) of agent 1 is on a blocked cell"),
    ("scen_goal_blocked", "scen_goal_blocked.scen", 3,
     "scen_goal_blocked.scen:4: goal (1,1) of agent 2 is on a blocked cell"),
    ("scen_start_outside", "scen_start_outside.scen", 3,
     "scen_start_outside.scen:3: start (4,0) of agent 1 is outside the 4x3 map"),
    ("scen_goal_outside", "scen_goal_outside.scen", 3,
     "scen_goal_outside.scen:4: goal (3,-1) of agent 2 is outside the 4x3 map"),
    ("scen_duplicate_start", "scen_duplicate_start.scen", 3,
     "scen_duplicate_start.scen:4: duplicate start (3,0): agents 1 and 2"),
    ("scen_duplicate_goal", "scen_duplicate_goal.scen", 3,
     "scen_duplicate_goal.scen:4: duplicate goal (0,2): agents 1 and 2"),
    ("scen_other_map_size", "scen_other_size.scen", 3,
     "scen_other_size.scen:2: scenario is for a 5x3 map but {map} is 4x3"),
    ("k_larger_than_scen", GOOD_SCEN, 4, "good.scen: k = 4 agents requested but the scenario has only 3"),
    ("k_zero", GOOD_SCEN, 0, "good.scen: number of agents k = 0 must be at least 1"),
    ("k_negative", GOOD_SCEN, -3, "good.scen: number of agents k = -3 must be at least 1"),
    ("scen_missing", "no_such_file.scen", 3, "no_such_file.scen: cannot open file for reading: No such file or directory"),
]

# Every case as (id, map, scen, k, message); map errors are paired with the good scen.
ALL_CASES = [(cid, m, GOOD_SCEN, 3, msg) for cid, m, msg in MAP_CASES] + [
    (cid, GOOD_MAP, s, k, msg) for cid, s, k, msg in SCEN_CASES
]


def expected(msg, map_path):
    return exact(msg.format(map=map_path))


# ---------------------------------------------------------------- base fixtures are good


def test_good_base_loads():
    inst = mlcbs.Instance.load(str(FIX / GOOD_MAP), str(FIX / GOOD_SCEN), 3)
    assert inst.num_agents == 3
    assert inst.starts == [(0, 0), (3, 0), (0, 2)]
    assert inst.goals == [(3, 2), (0, 2), (3, 0)]
    assert not inst.grid.passable(1, 1)


def test_movingai_terrain_characters_are_known():
    # .GS@ / OTW. : '.', 'G', 'S' passable; '@', 'O', 'T', 'W' blocked.
    g = mlcbs.Grid.load(str(FIX / "terrain.map"))
    assert (g.width, g.height) == (4, 2)
    row0 = [g.passable(x, 0) for x in range(4)]
    row1 = [g.passable(x, 1) for x in range(4)]
    assert row0 == [True, True, True, False]
    assert row1 == [False, False, False, True]


def test_input_error_is_a_value_error():
    assert issubclass(mlcbs.InputError, ValueError)


# ---------------------------------------------------------------- Python


@pytest.mark.parametrize("map_name, msg", [(m, msg) for _, m, msg in MAP_CASES], ids=[c[0] for c in MAP_CASES])
def test_grid_load_reports(map_name, msg):
    with pytest.raises(mlcbs.InputError, match=expected(msg, "")):
        mlcbs.Grid.load(str(FIX / map_name))


@pytest.mark.parametrize("case", ALL_CASES, ids=[c[0] for c in ALL_CASES])
def test_instance_load_reports(case):
    _, map_name, scen_name, k, msg = case
    map_path = str(FIX / map_name)
    with pytest.raises(ValueError, match=expected(msg, map_path)) as info:
        mlcbs.Instance.load(map_path, str(FIX / scen_name), k)
    assert isinstance(info.value, mlcbs.InputError)
    # The message names the full path of the offending file, not just its base name.
    assert str(FIX) in str(info.value)


def test_directory_instead_of_file():
    with pytest.raises(ValueError, match=exact(f"{FIX}: is a directory, not a file")):
        mlcbs.Grid.load(str(FIX))
    with pytest.raises(ValueError, match=exact(f"{FIX}: is a directory, not a file")):
        mlcbs.Instance.load(str(FIX / GOOD_MAP), str(FIX), 1)


# ---------------------------------------------------------------- CLI

MLCBS = shutil.which("mlcbs")
if MLCBS is None:  # the CLI cases must fail, not skip, without it: `pip install .` puts it on PATH
    pytest.fail("the mlcbs executable is not on PATH (pip install .)", pytrace=False)


def snapshot(paths):
    return {p: (p.read_bytes(), p.stat().st_mtime_ns) for p in paths if p.exists()}


def run(args, cwd):
    return subprocess.run([MLCBS, *args], cwd=cwd, capture_output=True, text=True, timeout=60)


@pytest.fixture
def work(tmp_path):
    """A private copy of the fixtures, so a misbehaving CLI cannot damage the checked-in files."""
    d = tmp_path / "in"
    shutil.copytree(FIX, d)
    return d


def assert_bad_input(proc, pattern):
    assert proc.returncode == 2, (proc.returncode, proc.stdout, proc.stderr)
    assert proc.stdout == ""
    err = proc.stderr.strip()
    assert err.startswith("mlcbs: error: "), err
    assert "internal error" not in err
    assert re.search(pattern, err), (pattern, err)


def test_cli_good_base_solves(work):
    proc = run(["-m", GOOD_MAP, "-a", GOOD_SCEN, "-k", "3", "-t", "5"], work)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith("optimal cost=15 ")


@pytest.mark.parametrize("case", ALL_CASES, ids=[c[0] for c in ALL_CASES])
def test_cli_reports(case, work):
    _, map_name, scen_name, k, msg = case
    map_path, scen_path = work / map_name, work / scen_name
    stats = work / "stats.csv"
    before = snapshot([map_path, scen_path])
    proc = run(["-m", str(map_path), "-a", str(scen_path), "-k", str(k), "-t", "5", "-o", str(stats)], work)
    assert_bad_input(proc, expected(msg, str(map_path)))
    assert snapshot([map_path, scen_path]) == before, "the CLI modified an input file"
    assert not stats.exists(), "a stats row was written for bad input"


CLI_ARG_CASES = [
    ("missing_m", ["-a", GOOD_SCEN, "-k", "3"], "missing -m MAP"),
    ("missing_a", ["-m", GOOD_MAP, "-k", "3"], "missing -a SCEN"),
    ("missing_k", ["-m", GOOD_MAP, "-a", GOOD_SCEN], "missing -k N"),
    ("no_arguments", [], "missing -m MAP"),
    ("k_without_value", ["-m", GOOD_MAP, "-a", GOOD_SCEN, "-k"], "option -k needs a value"),
    ("k_not_numeric", ["-m", GOOD_MAP, "-a", GOOD_SCEN, "-k", "two"], "option -k: 'two' is not a valid number"),
    ("k_not_integer", ["-m", GOOD_MAP, "-a", GOOD_SCEN, "-k", "1.5"], "option -k: '1.5' is not a valid number"),
    ("unknown_option", ["-m", GOOD_MAP, "-a", GOOD_SCEN, "-k", "3", "--frobnicate", "1"],
     "unknown option --frobnicate"),
    # An unknown option given last is still reported as unknown, not as "needs a value".
    ("unknown_option_last", ["-m", GOOD_MAP, "-a", GOOD_SCEN, "-k", "3", "--frobnicate"],
     "unknown option --frobnicate"),
    ("unknown_selector", ["-m", GOOD_MAP, "-a", GOOD_SCEN, "-k", "3", "--selector", "best"],
     "option --selector: 'best' is not one of o0, o0-latest, earliest, random, o1, o2, o1o2, linear"),
    ("unknown_heuristic", ["-m", GOOD_MAP, "-a", GOOD_SCEN, "-k", "3", "--heuristic", "xyz"],
     "option --heuristic: 'xyz' is not one of none, cg, dg, wdg"),
    ("bad_bypass", ["-m", GOOD_MAP, "-a", GOOD_SCEN, "-k", "3", "--bypass", "yes"],
     "option --bypass: 'yes' is not 0 or 1"),
    ("t_zero", ["-m", GOOD_MAP, "-a", GOOD_SCEN, "-k", "3", "-t", "0"], "option -t: '0' is not a finite number > 0"),
    ("t_negative", ["-m", GOOD_MAP, "-a", GOOD_SCEN, "-k", "3", "-t", "-2"],
     "option -t: '-2' is not a finite number > 0"),
    ("t_not_numeric", ["-m", GOOD_MAP, "-a", GOOD_SCEN, "-k", "3", "-t", "soon"],
     "option -t: 'soon' is not a finite number > 0"),
    ("bad_clock", ["-m", GOOD_MAP, "-a", GOOD_SCEN, "-k", "3", "--clock", "cycles"],
     "option --clock: 'cycles' is not one of wall, cpu"),
]


@pytest.mark.parametrize("args, msg", [c[1:] for c in CLI_ARG_CASES], ids=[c[0] for c in CLI_ARG_CASES])
def test_cli_argument_errors(args, msg, work):
    before = snapshot([work / GOOD_MAP, work / GOOD_SCEN])
    assert_bad_input(run(args, work), "^mlcbs: error: " + exact(msg))
    assert snapshot([work / GOOD_MAP, work / GOOD_SCEN]) == before


@pytest.mark.parametrize("flag", ["-o", "--output", "--outputPaths"])
@pytest.mark.parametrize("target", [GOOD_MAP, GOOD_SCEN, "sub/../" + GOOD_MAP, "./" + GOOD_SCEN])
def test_cli_refuses_to_overwrite_an_input(flag, target, work):
    (work / "sub").mkdir()
    before = snapshot([work / GOOD_MAP, work / GOOD_SCEN])
    proc = run(["-m", GOOD_MAP, "-a", GOOD_SCEN, "-k", "3", "-t", "5", flag, target], work)
    assert_bad_input(proc, "^mlcbs: error: " + exact(f"{target}: output file is an input file; refusing to overwrite it"))
    assert snapshot([work / GOOD_MAP, work / GOOD_SCEN]) == before


def test_cli_refuses_output_through_a_symlink(work):
    os.symlink(work / GOOD_MAP, work / "alias.csv")
    before = snapshot([work / GOOD_MAP, work / GOOD_SCEN])
    proc = run(["-m", GOOD_MAP, "-a", GOOD_SCEN, "-k", "3", "-o", "alias.csv"], work)
    assert_bad_input(proc, exact("alias.csv: output file is an input file; refusing to overwrite it"))
    assert snapshot([work / GOOD_MAP, work / GOOD_SCEN]) == before

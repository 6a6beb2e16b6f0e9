"""benchmarks.calibrate_grid: the k grid of a suite, from real solves of MovingAI scenarios."""
from pathlib import Path

from benchmarks import calibrate_grid
from mlcbs.files import read_rows

ROOT = Path(__file__).resolve().parents[1]


def test_the_grid_spans_from_all_solved_to_none():
    assert calibrate_grid.grid_of({10: 2, 15: 2, 22: 1, 33: 0}, 2) == [12, 17, 22, 28, 33]
    assert calibrate_grid.grid_of({10: 2, 15: 2}, 2)[-1] == 15  # all solved up to the map's last k


def test_a_calibration_probes_real_scenarios_and_resumes(tmp_path, capsys):
    csv = tmp_path / "calibration.csv"
    args = ["--maps", str(ROOT / "maps" / "movingai"), "--only", "empty-8-8", "--time-limit", "2", "--csv", str(csv)]
    assert calibrate_grid.main(args) == 0
    first = capsys.readouterr().out
    rows = list(read_rows(csv))
    assert {r["map"] for r in rows} == {"empty-8-8"} and {r["scen"] for r in rows} == {"1", "2"}
    assert rows[0]["k"] == "10" and all(r["status"] in ("optimal", "timeout") for r in rows)
    assert "('empty-8-8', [" in first
    assert calibrate_grid.main(args) == 0  # every probe is in the file: nothing is solved again
    again = capsys.readouterr().out
    assert len(list(read_rows(csv))) == len(rows) and again.count("scen") == 0
    assert again.strip().splitlines()[-2] == first.strip().splitlines()[-2]

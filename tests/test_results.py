"""results/ as a product: every folder has a README naming what made it (command, commit, machine, clock), the
index lists every folder, and the README's Regenerate commands, run in a scratch copy of the repository's
results, give tables identical to the committed ones."""
import filecmp
import re
from pathlib import Path

import pytest

from benchmarks.frontier import REFERENCE
from code_blocks import ROOT, run_blocks, scratch

RESULTS = ROOT / "results"
FOLDERS = sorted(p.name for p in RESULTS.iterdir() if p.is_dir())
TABLES = ("*.md", "*.csv", "*.txt")


@pytest.mark.parametrize("folder", FOLDERS)
def test_every_result_says_what_made_it(folder):
    readme = RESULTS / folder / "README.md"
    assert readme.is_file(), f"results/{folder} has no README.md"
    text = readme.read_text()
    for field in ("made by", "data from", "machine"):
        assert re.search(rf"^\| {field} \|", text, re.M), f"results/{folder}/README.md has no '| {field} |' row"
    assert f"`{folder}/`" in (RESULTS / "README.md").read_text(), f"results/README.md does not list {folder}/"


def regenerable():
    return [f for f in FOLDERS if (RESULTS / f / "README.md").is_file()
            and "## Regenerate" in (RESULTS / f / "README.md").read_text()]


@pytest.mark.parametrize("folder", regenerable())
def test_the_regenerate_commands_give_the_committed_tables(folder, tmp_path):
    work = scratch(tmp_path)
    readme = RESULTS / folder / "README.md"
    regenerate = readme.read_text().split("## Regenerate", 1)[1]
    if "benchmarks.frontier" in regenerate and "--suite movingai" not in regenerate and not REFERENCE.exists():
        pytest.skip(f"the frontier's tables compare with {REFERENCE}, which this machine does not have")
    page = tmp_path / "regenerate.md"
    page.write_text(regenerate)
    for made in (work / "results" / folder).rglob("*"):
        if made.is_file() and made.name != "README.md" and made.suffix in (".md", ".txt", ".png", ".pdf") \
                or made.name in ("table.csv", "ratios.csv"):
            made.unlink()  # the commands must make them again
    run_blocks(page, work)
    committed = [p for pattern in TABLES for p in (RESULTS / folder).rglob(pattern) if p.name != "README.md"]
    for table in committed:
        again = work / "results" / table.relative_to(RESULTS)
        assert again.is_file(), f"the Regenerate commands of results/{folder} do not make {table.name}"
        assert filecmp.cmp(table, again, shallow=False), f"{table.relative_to(ROOT)} differs when made again"

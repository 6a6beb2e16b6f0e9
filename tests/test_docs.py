"""The front door and the docs: the README within about 200 lines, the documentation site builds with warnings as
errors (MkDocs, mkdocs.yml), and every code block of the docs runs as written (tests/code_blocks.py says how)."""
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from code_blocks import LANGUAGES, blocks, indented_code, python_blocks, run_blocks, scratch

ROOT = Path(__file__).resolve().parents[1]
PAGES = sorted(p.name for p in (ROOT / "docs").glob("*.md"))


@pytest.mark.parametrize("page", PAGES)
def test_every_code_block_is_one_a_test_runs(page):
    text = (ROOT / "docs" / page).read_text()
    assert not indented_code(text), f"{page}: indented code blocks (fence them as ```bash): {indented_code(text)[:3]}"
    assert text.count("```") == 2 * len(blocks(ROOT / "docs" / page)), f"{page}: a fence the test does not parse"
    for lang, body, _ in blocks(ROOT / "docs" / page):
        assert lang in LANGUAGES, f"{page}: a ```{lang} block (one of {sorted(LANGUAGES)})"
        if lang == "yaml":
            yaml.safe_load(body)


@pytest.mark.parametrize("page", [p for p in PAGES if any(lang in ("bash", "python")
                                                          for lang, _, _ in blocks(ROOT / "docs" / p))])
def test_the_pages_code_runs(page, tmp_path):
    run_blocks(ROOT / "docs" / page, scratch(tmp_path))


def test_the_readme_is_a_front_door_not_a_notebook():
    assert len((ROOT / "README.md").read_text().splitlines()) <= 200


def test_the_site_builds_strictly(tmp_path):
    pytest.importorskip("material")
    done = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "-d", str(tmp_path / "site")],
                          cwd=ROOT, capture_output=True, text=True, env={"NO_MKDOCS_2_WARNING": "1", "PATH": "/usr/bin:/bin"})
    assert done.returncode == 0, done.stdout + done.stderr
    assert (tmp_path / "site" / "index.html").is_file()


def test_the_readmes_python_example_runs(tmp_path):
    work = scratch(tmp_path)
    for i, block in enumerate(python_blocks(ROOT / "README.md")):
        script = work / f"example{i}.py"
        script.write_text(block)
        done = subprocess.run([sys.executable, str(script)], cwd=work, capture_output=True, text=True, timeout=600)
        assert done.returncode == 0, f"README.md, example {i + 1}:\n{done.stderr[-2000:]}"


def test_every_docs_page_is_in_the_site():
    nav = (ROOT / "mkdocs.yml").read_text()
    pages = {p.name for p in (ROOT / "docs").glob("*.md")}
    assert pages == set(re.findall(r": (\S+\.md)$", nav, re.M))


def test_the_readme_links_resolve():
    text = (ROOT / "README.md").read_text()
    for target in re.findall(r"\]\(([^)#]+)\)", text):
        assert (ROOT / target).exists(), target
    assert shutil.which("mlcbs") is not None


def test_the_executables_reference_is_its_option_table_and_its_help():
    from mlcbs.options import options_markdown
    page = (ROOT / "docs" / "executable.md").read_text()
    block = re.search(r"<!-- options:[^>]*-->\n(.*?)<!-- /options -->", page, re.S).group(1)
    assert block == options_markdown(), ("docs/executable.md's option table is stale: replace it with "
                                         "python -c 'from mlcbs.options import options_markdown; print(options_markdown())'")
    shown = subprocess.run(["mlcbs", "--help"], capture_output=True, text=True).stdout
    missing = sorted({f for f in re.findall(r"--[A-Za-z]+", shown) if f not in page})
    assert not missing, f"flags of mlcbs --help the reference does not mention: {missing}"

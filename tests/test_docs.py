"""The front door and the docs: the README within about 200 lines, the documentation site builds with warnings as
errors (MkDocs, mkdocs.yml), and every code block of the docs runs as written.

A page's ```bash and ```python blocks run in order, in a scratch folder beside the repository's maps and a copy of
its results, as a reader would run them one after another. A command too long for a test (a sweep of hours) says
how its test scales it, in a comment right before its block: `<!-- test: replace "OLD" "NEW" ... -->` replaces
text in the block, `<!-- test: append ARGS -->` appends ARGS to each of its commands. ```text blocks are output
and ```yaml blocks configuration (parsed); no other code block, and no indented one, may hide a command."""
import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
PAGES = sorted(p.name for p in (ROOT / "docs").glob("*.md"))
BLOCK = re.compile(r"^(?:<!-- test: (?P<how>[^\n]*?) -->\n)?```(?P<lang>[a-z]*)\n(?P<body>.*?)^```$", re.S | re.M)
LANGUAGES = {"bash", "python", "text", "yaml"}


def blocks(path: Path) -> list[tuple[str, str, str]]:
    """(language, body, how its test scales it) of each fenced block of a page, in order."""
    return [(m["lang"], m["body"], m["how"] or "") for m in BLOCK.finditer(path.read_text())]


def python_blocks(path: Path) -> list[str]:
    return [body for lang, body, _ in blocks(path) if lang == "python"]


def scaled(body: str, how: str) -> str:
    """The block as its test runs it (see the module's docstring)."""
    words = shlex.split(how)
    while words:
        verb = words.pop(0)
        if verb == "replace":
            old, new = words.pop(0), words.pop(0)
            assert old in body, f"test: replace {old!r}: not in the block"
            body = body.replace(old, new)
        elif verb == "append":
            extra = words.pop(0)
            body = re.sub(r"^(?!#)(.*[^\\\s])$", lambda m: f"{m[1]} {extra}", body, flags=re.M)
        else:
            raise AssertionError(f"unknown test directive {verb!r} in <!-- test: {how} -->")
    return body


def indented_code(text: str) -> list[str]:
    """Lines that Markdown would read as an indented code block (4 spaces after a blank line, outside fences)."""
    found, fenced, previous = [], False, ""
    for line in text.splitlines():
        if line.startswith("```"):
            fenced = not fenced
        elif not fenced and line.startswith("    ") and line.strip() and not previous.strip():
            found.append(line)
        previous = line
    return found


@pytest.mark.parametrize("page", PAGES)
def test_every_code_block_is_one_a_test_runs(page):
    text = (ROOT / "docs" / page).read_text()
    assert not indented_code(text), f"{page}: indented code blocks (fence them as ```bash): {indented_code(text)[:3]}"
    assert text.count("```") == 2 * len(blocks(ROOT / "docs" / page)), f"{page}: a fence the test does not parse"
    for lang, body, _ in blocks(ROOT / "docs" / page):
        assert lang in LANGUAGES, f"{page}: a ```{lang} block (one of {sorted(LANGUAGES)})"
        if lang == "yaml":
            yaml.safe_load(body)


def scratch(tmp_path: Path) -> Path:
    work = tmp_path / "work"
    work.mkdir()
    (work / "maps").symlink_to(ROOT / "maps")
    shutil.copytree(ROOT / "results", work / "results")
    return work


@pytest.mark.parametrize("page", [p for p in PAGES if any(lang in ("bash", "python")
                                                          for lang, _, _ in blocks(ROOT / "docs" / p))])
def test_the_pages_code_runs(page, tmp_path):
    work = scratch(tmp_path)
    env = {**os.environ, "PYTHONPATH": str(ROOT), "MPLBACKEND": "Agg"}
    for i, (lang, body, how) in enumerate(blocks(ROOT / "docs" / page)):
        if lang == "bash":
            command = ["bash", "-euo", "pipefail", "-c", scaled(body, how)]
        elif lang == "python":
            script = work / f"block{i}.py"
            script.write_text(scaled(body, how))
            command = [sys.executable, str(script)]
        else:
            continue
        done = subprocess.run(command, cwd=work, env=env, capture_output=True, text=True, timeout=900)
        assert done.returncode == 0, (f"{page}, block {i + 1} ({lang}):\n{scaled(body, how)}\n"
                                      f"stdout: {done.stdout[-1500:]}\nstderr: {done.stderr[-2500:]}")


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

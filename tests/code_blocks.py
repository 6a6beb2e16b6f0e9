"""The code blocks of Markdown pages as the tests run them (tests/test_docs.py, tests/test_results.py).

A page's ```bash and ```python blocks run in order, in a scratch folder beside the repository's maps and a copy of
its results, as a reader would run them one after another. A command too long for a test (a sweep of hours) says
how its test scales it, in a comment right before its block: `<!-- test: replace "OLD" "NEW" ... -->` replaces
text in the block, `<!-- test: append ARGS -->` appends ARGS to each of its commands. ```text blocks are output
and ```yaml blocks configuration; no other code block, and no indented one, may hide a command."""
import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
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


def scratch(tmp_path: Path) -> Path:
    work = tmp_path / "work"
    work.mkdir()
    (work / "maps").symlink_to(ROOT / "maps")
    shutil.copytree(ROOT / "results", work / "results")
    return work




def run_blocks(page: Path, work: Path, only=lambda body: True) -> None:
    """Runs the page's bash and python blocks in order in `work`; fails naming the block and its output."""
    env = {**os.environ, "PYTHONPATH": str(ROOT), "MPLBACKEND": "Agg"}
    for i, (lang, body, how) in enumerate(blocks(page)):
        if lang not in ("bash", "python") or not only(body):
            continue
        code = scaled(body, how)
        if lang == "bash":
            command = ["bash", "-euo", "pipefail", "-c", code]
        else:
            script = work / f"block{i}.py"
            script.write_text(code)
            command = [sys.executable, str(script)]
        done = subprocess.run(command, cwd=work, env=env, capture_output=True, text=True, timeout=900)
        assert done.returncode == 0, (f"{page.name}, block {i + 1} ({lang}):\n{code}\n"
                                      f"stdout: {done.stdout[-1500:]}\nstderr: {done.stderr[-2500:]}")

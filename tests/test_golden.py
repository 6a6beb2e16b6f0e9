"""The golden check: every configuration of tests/golden_stats.py (heuristics, selectors, the learned selector and
its shortlist, each reasoning module, collection with one and two threads) on its fixed instances, each ended by a
node limit, gives byte for byte the outputs committed in tests/golden/expected.jsonl: the summary line, the stats
row without timings, the paths' and the collected data's SHA-256. A change meant to alter the searches re-records:

    rm tests/golden/expected.jsonl && python tests/golden_stats.py record tests/golden/expected.jsonl --exe $(which mlcbs)
"""

from __future__ import annotations

import shutil
import subprocess
import sys

from conftest import REPO

EXPECTED = REPO / "tests" / "golden" / "expected.jsonl"


def test_every_configuration_searches_as_recorded():
    exe = shutil.which("mlcbs")
    assert exe is not None, "the mlcbs executable is not on PATH (pip install .)"
    done = subprocess.run([sys.executable, str(REPO / "tests" / "golden_stats.py"), "check", str(EXPECTED), "--exe", exe],
                          cwd=REPO, capture_output=True, text=True, timeout=1200)
    assert done.returncode == 0, done.stdout[-6000:] + done.stderr[-2000:]
    assert done.stdout.strip().endswith("identical")

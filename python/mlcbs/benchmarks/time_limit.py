"""Is the time limit honoured at large k? Wall time of the executable against its -t, per k and option.

    python -m mlcbs.benchmarks.time_limit [--limit 2] [--k 100,200,300,400] [--options "" "--selector o1"]

Runs `mlcbs` on random-32-32-20 (scenario 1) for each k and option set, measures the wall time of the whole
process (reading the input included) and prints it beside the limit, with the overrun. The reliability issue
asks for the limit to hold within a small margin whatever the option.
"""

from __future__ import annotations

import argparse
import shlex
import shutil
import subprocess
import sys
import time
from pathlib import Path

MAPS = Path("maps/movingai")  # run from the repository, as the other benchmarks


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--limit", type=float, default=2.0)
    p.add_argument("--k", default="100,200,300,400")
    p.add_argument("--maps", type=Path, default=MAPS)
    p.add_argument("--options", nargs="*", default=["", "--heuristic dg", "--selector o1", "--selector o2"])
    a = p.parse_args(argv)
    exe = shutil.which("mlcbs")
    if exe is None:
        p.error("the mlcbs executable is not on PATH (pip install .)")
    m, s = a.maps / "random-32-32-20.map", a.maps / "random-32-32-20-random-1.scen"
    print(f"{'options':<16} {'k':>4} {'limit_s':>8} {'wall_s':>8} {'over_s':>7}  status")
    worst = 0.0
    for options in a.options:
        for k in (int(v) for v in a.k.split(",")):
            start = time.monotonic()
            done = subprocess.run([exe, "-m", str(m), "-a", str(s), "-k", str(k), "-t", str(a.limit),
                                   *shlex.split(options)], capture_output=True, text=True)
            wall = time.monotonic() - start
            worst = max(worst, wall - a.limit)
            status = done.stdout.split(" ", 1)[0] if done.returncode == 0 else f"exit {done.returncode}"
            print(f"{options or 'default':<16} {k:>4} {a.limit:>8.2f} {wall:>8.3f} {wall - a.limit:>+7.3f}  {status}",
                  flush=True)
    print(f"largest overrun: {worst:+.3f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""ML-S and ML-O against CBSH2-WDG on the protocol's evaluation instances (mlcbs.protocol), per map at its
collection k and at its larger k, in one command:

    python -m mlcbs.benchmarks.protocol_eval [--maps random room ...] [--seeds 3001-3025] [--time-limit S]
                                             [--csv results/protocol_eval.csv] [--workers 2]

Each map uses its shipped `<map>-ml-s` and `<map>-ml-o`, the evaluation seeds and the map's time limit (60 s,
300 s on city and game) unless --time-limit is given. Runs go through mlcbs.benchmarks.learned, so the CSV
keeps every finished run and a rerun resumes; each (map, k) prints its table, PAR10 and CT-node ratios.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .. import protocol
from ..errors import reports_input_errors
from . import learned
from ..runs import default_workers


@reports_input_errors
def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--maps", nargs="+", default=list(protocol.SHORT_NAMES), choices=list(protocol.SHORT_NAMES))
    p.add_argument("--seeds", default=f"{protocol.seeds('evaluation')[0]}-{protocol.seeds('evaluation')[-1]}")
    p.add_argument("--time-limit", type=float, help="seconds per solve (default: the map's)")
    p.add_argument("--csv", type=Path, default=Path("results/protocol_eval.csv"))
    p.add_argument("--workers", type=int, default=default_workers())
    a = p.parse_args(argv)
    for short in a.maps:
        m = protocol.get(short)
        limit = a.time_limit if a.time_limit is not None else m.eval_time_limit
        for k in (m.k, m.larger_k):
            print(f"=== {short} k={k} ({limit:g} s)", flush=True)
            learned.main([m.ml_s, m.ml_o, str(m.map_file()), "--k", str(k), "--seeds", a.seeds, "--time-limit",
                          str(limit), "--csv", str(a.csv), "--workers", str(a.workers)])
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Golden check for refactors that must not change any output.

Runs the executable on a fixed set of instances and options, each ended by a node limit (never the clock), and
prints one JSON line per run: the summary line and the stats CSV row without the timing and memory columns, the
paths file's SHA-256 and, with --collect, the data files' SHA-256. `record OUT` writes them, `check OUT` compares.
    python tests/golden_stats.py record /tmp/golden.jsonl [--exe build/mlcbs]
"""
import argparse, csv, hashlib, json, os, resource, subprocess, sys, tempfile, time

MOVINGAI = "maps/movingai"
INSTANCES = [
    (f"{MOVINGAI}/random-32-32-20.map", f"{MOVINGAI}/random-32-32-20-random-1.scen", 20),
    (f"{MOVINGAI}/random-32-32-20.map", f"{MOVINGAI}/random-32-32-20-random-1.scen", 25),
    (f"{MOVINGAI}/random-32-32-20.map", f"{MOVINGAI}/random-32-32-20-random-1.scen", 30),
    (f"{MOVINGAI}/room-32-32-4.map", f"{MOVINGAI}/room-32-32-4-random-1.scen", 15),
    (f"{MOVINGAI}/room-32-32-4.map", f"{MOVINGAI}/room-32-32-4-random-1.scen", 20),
    (f"{MOVINGAI}/maze-128-128-2.map", f"{MOVINGAI}/maze-128-128-2-random-1.scen", 10),
    ("tests/fixtures/corridor_rooms.map", "tests/fixtures/corridor_rooms.scen", 4),
    ("tests/fixtures/rectangle/empty-16-16.map", "tests/fixtures/rectangle/empty-16-16-crossings.scen", 8),
]
CHEAP, LOOKAHEAD = 3000, 150  # node limits
CONFIGS = [
    ("default", [], CHEAP),
    ("h-none", ["--heuristic", "none"], CHEAP),
    ("h-cg", ["--heuristic", "cg"], CHEAP),
    ("h-dg", ["--heuristic", "dg"], CHEAP),
    ("plain-cbs", ["--heuristic", "none", "--selector", "earliest", "--bypass", "0"], CHEAP),
    ("s-o1", ["--selector", "o1"], LOOKAHEAD),
    ("s-o2", ["--selector", "o2"], LOOKAHEAD),
    ("s-o1o2", ["--selector", "o1o2"], LOOKAHEAD),
    ("s-earliest", ["--selector", "earliest"], CHEAP),
    ("s-random", ["--selector", "random", "--seed", "3"], CHEAP),
    ("model", ["--model", "random-20-20-25-v1-ml-s"], CHEAP),
    ("model-shortlist", ["--model", "random-20-20-25-v1-ml-s", "--shortlist", "5"], LOOKAHEAD),
    ("target", ["--target", "1"], CHEAP),
    ("corridor", ["--corridor", "1"], CHEAP),
    ("rectangle", ["--rectangle", "1"], CHEAP),
    ("tcr", ["--target", "1", "--corridor", "1", "--rectangle", "1"], CHEAP),
    ("tcr-clusters", ["--target", "1", "--corridor", "1", "--rectangle", "1", "--clusterHeuristic", "1"], CHEAP),
    ("collect-o1", ["--selector", "o1", "--threads", "1"], LOOKAHEAD, "collect"),
    ("collect-o1-threads2", ["--selector", "o1", "--threads", "2"], LOOKAHEAD, "collect"),
    ("collect-o0-dg", ["--heuristic", "dg", "--threads", "1"], LOOKAHEAD, "collect"),
]
VOLATILE = {"runtime_s", "peak_rss_mb", "version"}
# With two threads the recorded data are the same, but the low-level, MDD and pair-search counters depend on which thread gets
# to a shared memo (low-level, MDD, pair weight) first.
THREAD_DEPENDENT = ("ll_", "mdd_", "pair_searches", "pair_memo_hits")


def drop_counters(row, prefixes):
    row["stats"] = {k: v for k, v in row.get("stats", {}).items() if not k.startswith(prefixes)}
    row["summary"] = " ".join(w for w in row["summary"].split() if not w.startswith(prefixes))
    return row


def normalize(row, ignored=()):
    if "threads2" in row["run"]:
        drop_counters(row, THREAD_DEPENDENT)
    return drop_counters(row, tuple(ignored)) if ignored else row


def sha(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def run_all(exe):
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for config in CONFIGS:
            name, flags, limit = config[:3]
            collect = len(config) > 3
            for map_path, scen, k in INSTANCES:
                tag = f"{name}/{os.path.basename(scen)}/k{k}"
                stats, paths, prefix = f"{tmp}/s.csv", f"{tmp}/p.txt", f"{tmp}/c"
                for p in (stats, paths, prefix + ".svmrank", prefix + ".csv"):
                    if os.path.exists(p):
                        os.remove(p)
                # Each run's flags are on the paper's baseline (the executable's default has reasoning on).
                cmd = [exe, "-m", map_path, "-a", scen, "-k", str(k), "-t", "600", "--nodeLimit", str(limit),
                       "-o", stats, "--outputPaths", paths, "--config", "CBSH2-WDG"] + flags + (["--collect", prefix] if collect else [])
                out = subprocess.run(cmd, capture_output=True, text=True)
                row = {"run": tag, "rc": out.returncode, "stderr": out.stderr}
                summary = out.stdout.split()
                row["summary"] = " ".join(w for w in summary if not w.startswith("runtime_s="))
                if os.path.exists(stats):
                    with open(stats) as f:
                        rec = list(csv.DictReader(f))[0]
                    row["stats"] = {k: v for k, v in rec.items() if k not in VOLATILE and not k.startswith("time_")}
                row["paths_sha"] = sha(paths) if os.path.exists(paths) else None
                if collect:
                    row["svmrank_sha"] = sha(prefix + ".svmrank")
                    row["sidecar_sha"] = sha(prefix + ".csv")
                rows.append(row)
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mode", choices=["record", "check"])
    ap.add_argument("file")
    ap.add_argument("--exe", default="build/mlcbs")
    ap.add_argument("--ignore", default="", help="comma-separated prefixes of counters left out of `check`, for a "
                    "change meant to alter only the work done, not the search (e.g. ll_,mdd_,pair_)")
    a = ap.parse_args()
    t0, r0 = time.time(), resource.getrusage(resource.RUSAGE_CHILDREN)
    rows = run_all(a.exe)
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    ll = sum(int(r.get("stats", {}).get("ll_expanded", 0)) for r in rows)
    print(f"{len(rows)} runs, children cpu {cpu:.2f}s (user {r1.ru_utime - r0.ru_utime:.2f}s), wall {time.time() - t0:.1f}s, "
          f"ll_expanded total {ll}", file=sys.stderr)
    if a.mode == "record":
        with open(a.file, "x") as f:  # expectations are re-recorded deliberately: remove the file first
            for r in rows:
                f.write(json.dumps(r, sort_keys=True) + "\n")
        return 0
    with open(a.file) as f:
        golden = [json.loads(line) for line in f]
    ignored = [p for p in a.ignore.split(",") if p]
    bad = 0
    for g, r in zip(golden, rows):
        g, r = normalize(g, ignored), normalize(json.loads(json.dumps(r, sort_keys=True)), ignored)
        if g != r:
            bad += 1
            print("DIFF", g["run"], "\n  golden:", g, "\n  now:   ", r)
    if len(golden) != len(rows):
        bad += 1
        print("DIFF: run count", len(golden), len(rows))
    print(f"{len(rows) - bad}/{len(rows)} identical" if bad == 0 else f"{bad} differ")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())

"""Tables and plots from results files, the paper's way (Tables 1 and 3, the success-rate figures):

    mlcbs-report RESULTS.csv [RESULTS.csv ...] --out DIR [--baseline CBSH2-WDG] [--time-limit S]
    python -m mlcbs.experiments.report ...            (the same)

writes, in DIR (the files are derived, so they are replaced):

- `table.md`, `table.csv`: per map and k, for every solver: the runs, the success rate, the instances solved
  by both the solver and the baseline, the mean runtime, CT size (CT nodes expanded), oracle time and search
  time (runtime minus oracle time) on the instances solved by every solver of that map and k ("commonly
  solved"), and PAR10 (the mean runtime over all runs, an unsolved run counting 10 times its time limit). Per
  map, the improvement over the baseline: 1 - solver / baseline for the runtime and CT size over the map's
  commonly solved instances (all k pooled) and for PAR10 over all the map's runs. Then the overall success of
  each solver over all runs.
- `ratios.md`, `ratios.csv`: per map and overall, for every solver against the baseline on the instances both
  solve: the geometric means of the runtime and CT-size ratios (solver / baseline; CT sizes below 1 count as 1)
  with 95% bootstrap intervals (10,000 resamples of the instances, seed 0), and the p-value of a two-sided
  Wilcoxon signed-rank test of the log ratios.
- `success_vs_k.png` (success rate against k, one panel per map), `success_vs_time.png` (the share of a map's
  runs, all k, solved within t seconds, for t up to the limit, from the runs at the largest limit: one panel per
  map, a line per solver), `runtime_scatter.png` (log-log runtimes of each solver against the baseline's on the
  same instances, a panel per solver; unsolved runs sit at their limit), each with a PDF beside it.

Maps that differ only in a `-vN` suffix (random-20-20-25-v1..v5) are one map here, as in the paper. An
instance is (map, scenario, k, solver seed). A solver is a row's `solver` name; when rows of one name on one map differ in
their configuration (the `job` column: an option, the model, the time limit; the seed aside), each
configuration is its own solver, named with what differs, e.g. `CBSH2-WDG[selector=o1]`. Rows with the same
job key count once. Files from before the `job` columns are read too (PAR10 then needs --time-limit).
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
from pathlib import Path
from typing import Optional

import numpy as np
import pandas as pd

from mlcbs.errors import reports_input_errors
from mlcbs.files import InputError, parse_json, read_rows, write_replacing
from mlcbs import protocol
from mlcbs.options import selector_variant

REQUIRED = ["map", "scen", "k", "solver", "status", "runtime_s", "hl_expanded"]
BOOTSTRAP = 10_000


# ---- reading --------------------------------------------------------------------------------------------------

def family(map_name: str) -> str:
    """A map's name in the report: the file name without .map and without a -vN suffix."""
    return re.sub(r"-v\d+$", "", str(map_name).removesuffix(".map"))


def _check_job(job: str, source: str) -> None:
    """InputError naming the file unless a run's `job` cell is empty or a JSON object whose options are an object."""
    if not job:
        return
    d = parse_json(job, f"{source}: the job column", "a job description")
    if not isinstance(d, dict) or not isinstance(d.get("options", {}), dict):
        raise InputError(f"{source}: the job column is not a job description (a JSON object with an options object)")


def _signature(job: str) -> str:
    """The configuration of a run apart from its instance and seed (what tells solvers of one name apart)."""
    if not job:
        return ""
    d = json.loads(job)
    options = dict(d.get("options", {}))
    options.pop("seed", None)
    return json.dumps({"options": options, "model_sha256": d.get("model_sha256"), "solver": d.get("solver"),
                       "version": d.get("version")}, sort_keys=True)


def _clock(job: str) -> str:
    """What a run's time limit and runtime_s counted: "wall" (also for runs that could not choose) or "cpu"."""
    return json.loads(job).get("options", {}).get("clock", "wall") if job else "wall"


def clock_note(df: pd.DataFrame) -> str:
    clocks = set(df["clock"])
    if clocks == {"cpu"}:
        return ("Times are CPU seconds of the solving process (clock=cpu: the limit is the same however loaded the "
                "machine was).")
    if clocks == {"wall"}:
        return "Times are wall-clock seconds."
    return "Times are wall-clock seconds for some runs and CPU seconds (clock=cpu) for others: see the labels."


def _differences(signatures: list[str]) -> dict[str, str]:
    """For signatures of one solver name: a short text of what each one's options are where they differ."""
    parsed = {s: json.loads(s) for s in signatures}
    flat = {s: {**{f"{k}": v for k, v in p["options"].items()}, "model": (p["model_sha256"] or "")[:8],
                "version": p["version"]} for s, p in parsed.items()}
    keys = sorted({k for f in flat.values() for k in f})
    differing = [k for k in keys if len({json.dumps(f.get(k)) for f in flat.values()}) > 1]
    return {s: ",".join(f"{k}={_short(flat[s].get(k))}" for k in differing) for s in signatures}


def _short(v) -> str:
    if isinstance(v, float) and v.is_integer():
        return str(int(v))
    return str(v).lower() if isinstance(v, bool) else str(v)


def _named_variant(solver: str, job: str) -> str:
    """The name of what ran: a selector's variant recorded under the plain selector's name (rows written before a
    job was named by its variant: ML-S run with o0_when_cardinals, O0 with a shortlist) gets the variant's name,
    ML-S+o0cardinals, CBSH2-WDG+T+C+R+CH+shortlist5."""
    variant = selector_variant(json.loads(job).get("options", {})) if job else ""
    return solver + variant if variant and not solver.endswith(variant) else solver


def load(paths: list[Path], time_limit: Optional[float] = None) -> pd.DataFrame:
    """The rows of the results files, one frame: checked columns, numbers parsed, a `label` per solver
    configuration, `family`, `instance`, `solved`, `limit` (each run's time limit) and `par10`."""
    frames = []
    for path in paths:
        rows = list(read_rows(Path(path)))
        if not rows:
            continue
        df = pd.DataFrame(rows)
        missing = [c for c in REQUIRED if c not in df.columns]
        if missing:
            raise InputError(f"{path}: not a results file (no column {', '.join(missing)})")
        if "time_limit" not in df.columns or (df["time_limit"] == "").any():
            if time_limit is None:
                raise InputError(f"{path}: has runs without a time_limit column (an older file): give --time-limit")
            df["time_limit"] = df.get("time_limit", pd.Series([""] * len(df))).replace("", str(time_limit))
        df["source"] = str(path)
        frames.append(df)
    if not frames:
        raise InputError(f"no runs in {', '.join(str(p) for p in paths)}")
    df = pd.concat(frames, ignore_index=True)
    if "job_key" in df.columns:
        keyed = df["job_key"].fillna("") != ""
        df = pd.concat([df[keyed].drop_duplicates("job_key"), df[~keyed]], ignore_index=True)
    for c in ("k", "runtime_s", "hl_expanded", "time_limit", "time_oracle_s"):
        if c in df.columns:
            df[c] = pd.to_numeric(df[c], errors="coerce")
    bad = df[df[["k", "runtime_s", "hl_expanded", "time_limit"]].isna().any(axis=1)]
    if len(bad):
        raise InputError(f"{bad.iloc[0]['source']}: a row with a k, runtime_s, hl_expanded or time_limit that is not "
                         f"a number ({bad.iloc[0]['solver']} {bad.iloc[0]['scen']})")
    df["k"] = df["k"].astype(int)
    df["seed"] = df["seed"].replace("", "0") if "seed" in df.columns else "0"
    if "time_oracle_s" not in df.columns:
        df["time_oracle_s"] = np.nan
    if "job" in df.columns:
        for source, job in zip(df["source"], df["job"].fillna("")):
            _check_job(job, source)
    if "job" in df.columns:
        df["solver"] = [_named_variant(s, job) for s, job in zip(df["solver"], df["job"].fillna(""))]
    df["signature"] = df["job"].fillna("").map(_signature) if "job" in df.columns else ""
    df["clock"] = df["job"].fillna("").map(_clock) if "job" in df.columns else "wall"
    df["label"] = df["solver"]
    # Told apart within a map only: ML-S is one configuration per map, even though its model differs by map.
    for (_, name), group in df.groupby([df["map"].map(family), "solver"]):
        signatures = sorted(set(group["signature"]))
        if len(signatures) > 1:
            known = [s for s in signatures if s]
            text = _differences(known) if len(known) > 1 else {s: "" for s in known}
            text[""] = "no job column"
            df.loc[group.index, "label"] = group["signature"].map(lambda s: f"{name}[{text[s]}]" if text[s] else name)
    df["family"] = df["map"].map(family)
    df["instance"] = df["map"].astype(str) + "|" + df["scen"].astype(str) + "|" + df["k"].astype(str) + "|" + \
        df["seed"].astype(str)
    df["solved"] = df["status"] == "optimal"
    df["limit"] = df["time_limit"]
    df["par10"] = df["runtime_s"].where(df["solved"], 10 * df["limit"])
    df["search_s"] = df["runtime_s"] - df["time_oracle_s"]
    duplicated = df.duplicated(["label", "instance"])
    if duplicated.any():
        row = df[duplicated].iloc[0]
        print(f"warning: {duplicated.sum()} runs repeat a solver's instance and count once (e.g. {row['label']} "
              f"{row['map']} {row['scen']} k={row['k']} seed={row['seed']} in {row['source']})", file=sys.stderr)
        df = df[~duplicated].reset_index(drop=True)
    return df


def ordered_labels(df: pd.DataFrame, baseline: str) -> list[str]:
    """The solvers, the baseline first, then in order of first appearance."""
    labels = list(dict.fromkeys(df["label"]))
    return sorted(labels, key=lambda s: (s != baseline, labels.index(s)))


# ---- tables ----------------------------------------------------------------------------------------------------

def commonly_solved(group: pd.DataFrame, labels: list[str]) -> list[str]:
    """The instances solved by every one of `labels` in this group."""
    solved = group[group["solved"]].groupby("instance")["label"].apply(set)
    return sorted(i for i, s in solved.items() if set(labels) <= s)


def table(df: pd.DataFrame, baseline: str) -> pd.DataFrame:
    """Table 1 / Table 3 in long form: one row per (map, k, solver), then per map one improvement row per solver,
    then one overall row per solver."""
    labels = ordered_labels(df, baseline)
    out = []
    for fam, by_map in df.groupby("family", sort=True):
        present = [s for s in labels if s in set(by_map["label"])]
        pooled_common = []
        for k, group in by_map.groupby("k", sort=True):
            here = [s for s in present if s in set(group["label"])]
            common = commonly_solved(group, here)
            pooled_common += common
            base_solved = set(group[(group["label"] == baseline) & group["solved"]]["instance"])
            for s in here:
                mine = group[group["label"] == s]
                both = mine[mine["instance"].isin(common)]
                out.append({"row": "k", "map": fam, "k": k, "solver": s, "runs": len(mine),
                            "solved": int(mine["solved"].sum()), "success_pct": 100 * mine["solved"].mean(),
                            "solved_with_baseline": (int(mine[mine["solved"]]["instance"].isin(base_solved).sum())
                                                     if baseline in here else np.nan),
                            "commonly_solved": len(common), "runtime_s": _mean(both["runtime_s"]),
                            "ct_nodes": _mean(both["hl_expanded"]), "oracle_s": _mean(both["time_oracle_s"]),
                            "search_s": _mean(both["search_s"]), "par10_s": mine["par10"].mean()})
        if baseline in present:
            common = by_map[by_map["instance"].isin(pooled_common)]
            base_common = common[common["label"] == baseline]
            base_all = by_map[by_map["label"] == baseline]
            for s in present:
                mine, mine_all = common[common["label"] == s], by_map[by_map["label"] == s]
                out.append({"row": "improvement", "map": fam, "k": np.nan, "solver": s, "runs": len(mine_all),
                            "solved": int(mine_all["solved"].sum()), "success_pct": 100 * mine_all["solved"].mean(),
                            "commonly_solved": len(set(pooled_common)),
                            "runtime_s": _gain(mine["runtime_s"], base_common["runtime_s"]),
                            "ct_nodes": _gain(mine["hl_expanded"], base_common["hl_expanded"]),
                            "par10_s": _gain(mine_all["par10"], base_all["par10"])})
    for s in labels:
        mine = df[df["label"] == s]
        out.append({"row": "overall", "map": "all", "k": np.nan, "solver": s, "runs": len(mine),
                    "solved": int(mine["solved"].sum()), "success_pct": 100 * mine["solved"].mean(),
                    "par10_s": mine["par10"].mean()})
    return pd.DataFrame(out)


def _mean(values: pd.Series) -> float:
    values = values.dropna()
    return float(values.mean()) if len(values) else float("nan")


def _gain(mine: pd.Series, base: pd.Series) -> float:
    """The improvement 1 - mean(mine) / mean(base), in percent."""
    if not len(mine) or not len(base) or base.mean() == 0:
        return float("nan")
    return 100 * (1 - mine.mean() / base.mean())


def log_ratios(mine, base, floor: float) -> np.ndarray:
    """log(mine / base) per instance, each figure raised to at least `floor` (a solve of 0 CT nodes counts as 1)."""
    return np.log(np.maximum(np.asarray(mine, float), floor) / np.maximum(np.asarray(base, float), floor))


MIN_INTERVAL_INSTANCES = 5  # fewer: the geometric mean alone, no interval (a bootstrap of 2 values says nothing)


def _geomean_ci(log_ratios: np.ndarray, rng: np.random.Generator) -> tuple[float, float, float]:
    if len(log_ratios) == 0:
        return (float("nan"),) * 3
    if len(log_ratios) < MIN_INTERVAL_INSTANCES:
        return float(np.exp(log_ratios.mean())), float("nan"), float("nan")
    means = rng.choice(log_ratios, size=(BOOTSTRAP, len(log_ratios)), replace=True).mean(axis=1)
    lo, hi = np.quantile(means, [0.025, 0.975])
    return float(np.exp(log_ratios.mean())), float(np.exp(lo)), float(np.exp(hi))


def _wilcoxon(log_ratios: np.ndarray) -> float:
    if len(log_ratios) < 2 or not np.any(log_ratios != 0):
        return float("nan")
    from scipy.stats import wilcoxon
    return float(wilcoxon(log_ratios).pvalue)


def ratios(df: pd.DataFrame, baseline: str) -> pd.DataFrame:
    """Per map (its k pooled, then each k) and overall, each solver against the baseline on the instances both
    solve. Column k: "all" where the k are pooled."""
    out = []
    labels = [s for s in ordered_labels(df, baseline) if s != baseline]
    if baseline not in set(df["label"]):
        return pd.DataFrame(out)
    scopes = []
    for fam, g in df.groupby("family", sort=True):
        scopes += [(fam, "all", g)] + [(fam, str(k), gk) for k, gk in g.groupby("k", sort=True)]
    scopes.append(("all", "all", df))
    for scope, k, group in scopes:
        base = group[(group["label"] == baseline) & group["solved"]].set_index("instance")
        for s in labels:
            mine = group[(group["label"] == s) & group["solved"]].set_index("instance")
            both = base.index.intersection(mine.index)
            if not len(both):
                continue
            rng = np.random.default_rng(0)
            row = {"map": scope, "k": k, "solver": s, "baseline": baseline, "instances": len(both)}
            for name, column in (("runtime", "runtime_s"), ("ct_nodes", "hl_expanded")):
                logs = log_ratios(mine.loc[both, column], base.loc[both, column],
                                  1.0 if column == "hl_expanded" else 1e-9)
                g, lo, hi = _geomean_ci(logs, rng)
                row.update({f"{name}_ratio": g, f"{name}_ci_low": lo, f"{name}_ci_high": hi,
                            f"{name}_wilcoxon_p": _wilcoxon(logs)})
            out.append(row)
    return pd.DataFrame(out)


def _fmt(v, spec: str) -> str:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    return format(v, spec)


SIGNIFICANCE = 0.05  # an improvement whose paired Wilcoxon test has p above this is printed as not significant


def _verdict(ratios: Optional[pd.DataFrame], fam: str, solver: str, measure: str) -> str:
    """What the paired test on the same instances says of an improvement (ratios(), the map's k pooled)."""
    if ratios is None:
        return ""
    row = ratios[(ratios["map"] == fam) & (ratios["k"] == "all") & (ratios["solver"] == solver)]
    p = row[f"{measure}_wilcoxon_p"].iloc[0] if len(row) else float("nan")
    if math.isnan(p):
        return " (no test)"
    return f" (p = {p:.2g})" if p < SIGNIFICANCE else f" (not significant, p = {p:.2g})"


def table_markdown(t: pd.DataFrame, baseline: str, note: str = "", ratios: Optional[pd.DataFrame] = None) -> str:
    """The table as Markdown; with `ratios`, each improvement says what the paired test calls it."""
    lines = [f"Success rate; runtime, CT size (nodes expanded), oracle and search time as means over the instances "
             f"solved by every solver of the map and k; PAR10 over all runs (unsolved: 10 x the limit). "
             f"Baseline: {baseline}." + (f" {note}" if note else ""), ""]
    if baseline not in set(t["solver"]):
        lines[-1:] = [f"(The baseline {baseline} is not among the solvers: pass --baseline NAME, one of "
                      f"{', '.join(dict.fromkeys(t['solver']))}.)", ""]
    for fam, rows in t[t["row"] != "overall"].groupby("map", sort=False):
        lines += [f"### {fam}", "",
                  f"| k | solver | runs | success % | solved (with {baseline}) | common | runtime s | CT nodes | "
                  "oracle s | search s | PAR10 s |", "|---|---|---|---|---|---|---|---|---|---|---|"]
        for _, r in rows[rows["row"] == "k"].iterrows():
            lines.append(f"| {r['k']:.0f} | {r['solver']} | {r['runs']} | {_fmt(r['success_pct'], '.1f')} | "
                         f"{r['solved']} ({_fmt(r['solved_with_baseline'], '.0f')}) | {r['commonly_solved']:.0f} | "
                         f"{_fmt(r['runtime_s'], '.3f')} | {_fmt(r['ct_nodes'], ',.0f')} | {_fmt(r['oracle_s'], '.3f')} | "
                         f"{_fmt(r['search_s'], '.3f')} | {_fmt(r['par10_s'], '.2f')} |")
        for _, r in rows[(rows["row"] == "improvement") & (rows["solver"] != baseline)].iterrows():
            lines.append(f"| | improvement over {baseline}: {r['solver']} | {r['runs']} | {_fmt(r['success_pct'], '.1f')} "
                         f"| {r['solved']} | {r['commonly_solved']:.0f} | {_fmt(r['runtime_s'], '.1f')}%"
                         f"{_verdict(ratios, fam, r['solver'], 'runtime')} | {_fmt(r['ct_nodes'], '.1f')}%"
                         f"{_verdict(ratios, fam, r['solver'], 'ct_nodes')} | | | {_fmt(r['par10_s'], '.1f')}% |")
        lines.append("")
    lines += ["### overall", "", "| solver | runs | solved | success % | PAR10 s |", "|---|---|---|---|---|"]
    for _, r in t[t["row"] == "overall"].iterrows():
        lines.append(f"| {r['solver']} | {r['runs']} | {r['solved']} | {_fmt(r['success_pct'], '.1f')} | "
                     f"{_fmt(r['par10_s'], '.2f')} |")
    return "\n".join(lines) + "\n"


def ratios_markdown(r: pd.DataFrame) -> str:
    lines = ["Geometric means of solver / baseline on the instances both solve, 95% bootstrap intervals, and the "
             "p-value of a paired Wilcoxon signed-rank test of the log ratios (below 1: the solver is faster / "
             "smaller).", "",
             "| map | k | solver | baseline | instances | runtime ratio [95% CI] | p | CT-size ratio [95% CI] | p |",
             "|---|---|---|---|---|---|---|---|---|"]
    def ratio(x, name: str) -> str:
        if math.isnan(x[f"{name}_ci_low"]):
            return f"{x[f'{name}_ratio']:.3f} [fewer than {MIN_INTERVAL_INSTANCES} instances]"
        return f"{x[f'{name}_ratio']:.3f} [{x[f'{name}_ci_low']:.3f}, {x[f'{name}_ci_high']:.3f}]"

    for _, x in r.iterrows():
        lines.append(f"| {x['map']} | {x['k']} | {x['solver']} | {x['baseline']} | {x['instances']} | "
                     f"{ratio(x, 'runtime')} | {_fmt(x['runtime_wilcoxon_p'], '.2g')} | {ratio(x, 'ct_nodes')} | "
                     f"{_fmt(x['ct_nodes_wilcoxon_p'], '.2g')} |")
    return "\n".join(lines) + "\n"


# ---- plots -----------------------------------------------------------------------------------------------------

def _panels(n: int):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    cols = min(3, max(1, n))
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.4 * rows), squeeze=False)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    return plt, fig, list(axes.flat)


MARKERS, LINES = "osD^vxP*", ("-", "--", "-.", ":")


def _style(i: int) -> dict:
    """Solver i's marker, line style and colour: told apart in print without colour too."""
    return {"marker": MARKERS[i % len(MARKERS)], "linestyle": LINES[i % len(LINES)], "color": f"C{i % 10}"}


def paper_name(fam: str) -> str:
    """A map's panel title: the paper's name for the protocol's maps, room (room-32-32-4); the map's own else."""
    for short in protocol.SHORT_NAMES:
        if family(protocol.get(short).stem) == fam:
            return f"{short} ({fam})"
    return fam


def _figure_legend(fig, axes) -> None:
    """One legend for the figure, below the panels: every line of every panel, once."""
    legend = {}
    for ax in axes:
        for handle, label in zip(*ax.get_legend_handles_labels()):
            legend.setdefault(label, handle)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    fig.legend(legend.values(), legend.keys(), loc="lower center", ncol=min(6, len(legend)), fontsize=8, frameon=False)


def _save(plt, fig, path: Path) -> None:
    """PNG at `path`, PDF beside it."""
    fig.savefig(path, dpi=150)
    fig.savefig(path.with_suffix(".pdf"))
    plt.close(fig)


def plot_success_vs_k(df: pd.DataFrame, baseline: str, path: Path) -> None:
    """Success rate against k, a panel per map, a marker and line style per solver, the instances per point in the
    title; written as PNG at `path` and as PDF beside it."""
    labels = ordered_labels(df, baseline)
    families = sorted(df["family"].unique())
    plt, fig, axes = _panels(len(families))
    for ax, fam in zip(axes, families):
        mine = df[df["family"] == fam]
        for i, s in enumerate(labels):
            rate = mine[mine["label"] == s].groupby("k")["solved"].mean() * 100
            if len(rate):
                ax.plot(rate.index, rate.values, label=s, markersize=5, **_style(i))
        counts = sorted(set(mine.groupby(["label", "k"]).size()))
        ax.set_title(f"{paper_name(fam)}, {'/'.join(map(str, counts))} instances per point", fontsize=9)
        ax.set_xticks(sorted(mine["k"].unique()))
        ax.set_xlabel("agents k")
        ax.set_ylabel("success rate (%)")
        ax.set_ylim(-3, 103)
        ax.grid(alpha=0.3)
    _figure_legend(fig, axes)
    _save(plt, fig, path)


def plot_success_vs_time(df: pd.DataFrame, baseline: str, path: Path) -> None:
    """Per map, the share of its runs (all k) solved within t, from the runs at the largest limit of each solver, a
    marker and line style per solver; PNG at `path`, PDF beside it."""
    labels = ordered_labels(df, baseline)
    families = sorted(df["family"].unique())
    plt, fig, axes = _panels(len(families))
    for ax, fam in zip(axes, families):
        mine = df[df["family"] == fam]
        mine = mine[mine["limit"] == mine.groupby("solver")["limit"].transform("max")]
        limit = float(mine["limit"].max())
        t = np.geomspace(max(1e-3, min(limit / 1e4, float(mine["runtime_s"].min()) or 1e-3)), limit, 200)
        counts = set()
        for i, s in enumerate(labels):
            runs = mine[mine["label"] == s]
            if not len(runs):
                continue
            counts.add(len(runs))
            times = np.sort(runs[runs["solved"]]["runtime_s"].to_numpy())
            share = 100 * np.searchsorted(times, t, side="right") / len(runs)
            ax.plot(t, share, label=s, markersize=4, markevery=25, **_style(i))
        ax.set_xscale("log")
        ax.set_title(f"{paper_name(fam)}, {'/'.join(map(str, sorted(counts)))} runs, limit {limit:g} s", fontsize=9)
        ax.set_xlabel("time (s)")
        ax.set_ylabel("solved within the time (%)")
        ax.set_ylim(-3, 103)
        ax.grid(alpha=0.3)
    _figure_legend(fig, axes)
    _save(plt, fig, path)


def plot_runtime_scatter(df: pd.DataFrame, baseline: str, path: Path) -> bool:
    """Each solver's runtime against the baseline's on the same instances, log-log, a panel per solver and a marker
    per map (a cross: unsolved by one of the two, at its limit); PNG at `path`, PDF beside it."""
    others = [s for s in ordered_labels(df, baseline) if s != baseline]
    if baseline not in set(df["label"]) or not others:
        return False
    plt, fig, axes = _panels(len(others))
    base = df[df["label"] == baseline].set_index("instance")
    families = sorted(df["family"].unique())
    for ax, s in zip(axes, others):
        mine = df[df["label"] == s].set_index("instance")
        both = base.index.intersection(mine.index)
        x = base.loc[both, "runtime_s"].where(base.loc[both, "solved"], base.loc[both, "limit"]).clip(lower=1e-4)
        y = mine.loc[both, "runtime_s"].where(mine.loc[both, "solved"], mine.loc[both, "limit"]).clip(lower=1e-4)
        solved_both = base.loc[both, "solved"] & mine.loc[both, "solved"]
        for c, fam in enumerate(families):
            sel = mine.loc[both, "family"] == fam
            if not sel.any():
                continue
            ax.scatter(x[sel & solved_both], y[sel & solved_both], s=12, alpha=0.6, color=f"C{c}",
                       marker=MARKERS[c % len(MARKERS)], label=paper_name(fam))
            ax.scatter(x[sel & ~solved_both], y[sel & ~solved_both], s=18, alpha=0.8, color=f"C{c}", marker="x")
        if len(both):
            lo, hi = float(min(x.min(), y.min())), float(max(x.max(), y.max()))
            ax.plot([lo, hi], [lo, hi], color="grey", linewidth=0.8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(f"{baseline} runtime (s)")
        ax.set_ylabel(f"{s} runtime (s)")
        ax.set_title(f"{s} against {baseline}, {len(both)} runs (x: unsolved by one)", fontsize=9)
        ax.grid(alpha=0.3)
    _figure_legend(fig, axes)
    _save(plt, fig, path)
    return True


# ---- the command -----------------------------------------------------------------------------------------------

def write_report(paths: list[Path], out: Path, baseline: str = "CBSH2-WDG", time_limit: Optional[float] = None,
                 plots: bool = True) -> list[Path]:
    """Writes the tables and plots of the results files into `out` and returns them. The files are derived, so they
    replace the older ones, all at once when all are written (files.write_replacing): a failed write (a full disk)
    leaves the older report whole and no temporary file."""
    df = load([Path(p) for p in paths], time_limit)
    out = Path(out)
    t, r = table(df, baseline), ratios(df, baseline)

    def make(staging: Path) -> list[str]:
        names = []
        for name, text in (("table.md", table_markdown(t, baseline, clock_note(df), r)),
                           ("table.csv", t.to_csv(index=False)), ("ratios.md", ratios_markdown(r)),
                           ("ratios.csv", r.to_csv(index=False))):
            (staging / name).write_text(text, encoding="utf-8")
            names.append(name)
        if plots:
            plot_success_vs_k(df, baseline, staging / "success_vs_k.png")
            plot_success_vs_time(df, baseline, staging / "success_vs_time.png")
            names += ["success_vs_k.png", "success_vs_k.pdf", "success_vs_time.png", "success_vs_time.pdf"]
            if plot_runtime_scatter(df, baseline, staging / "runtime_scatter.png"):
                names += ["runtime_scatter.png", "runtime_scatter.pdf"]
        return names

    return write_replacing(out, make)


def read_markdown(written: list[Path]) -> str:
    return "\n".join(p.read_text(encoding="utf-8") for p in written if p.suffix == ".md")


# The text tables of the benchmark scripts (benchmarks.*), kept as they print.

def commonly_solved_table(df: pd.DataFrame, configs: list[str]) -> str:
    """Per (map, k) and configuration: solved counts, and runtime / CT-node statistics on the instances solved by
    every configuration."""
    df = df[df["solver"].isin(configs)].copy()
    df["solved"] = df["status"] == "optimal"
    lines = []
    for (map_name, k), group in df.groupby(["map", "k"], sort=True):
        runs = group.pivot_table(index="scen", columns="solver", values="solved", aggfunc="first")
        present = [c for c in configs if c in runs.columns]
        common = runs.index[runs[present].fillna(False).all(axis=1)] if present else []
        lines.append(f"\n{map_name}  k={k}  ({len(runs)} instances, {len(common)} solved by all)")
        width = max([12, *(len(c) for c in present)])
        lines.append(f"  {'solver':<{width}} {'solved':>7} {'med_s':>8} {'mean_s':>8} {'med_nodes':>10} {'mean_nodes':>11}")
        for c in present:
            mine = group[group["solver"] == c]
            solved = mine[mine["solved"]]
            both = mine[mine["scen"].isin(common)]
            cell = lambda s, f: f"{f(s):.3f}" if len(s) else "-"
            nodes = lambda s, f: f"{f(s):.0f}" if len(s) else "-"
            lines.append(f"  {c:<{width}} {len(solved):>3}/{len(mine):<3} {cell(both['runtime_s'], pd.Series.median):>8} "
                         f"{cell(both['runtime_s'], pd.Series.mean):>8} {nodes(both['hl_expanded'], pd.Series.median):>10} "
                         f"{nodes(both['hl_expanded'], pd.Series.mean):>11}")
    return "\n".join(lines)


def node_ratio(df: pd.DataFrame, baseline: str, config: str) -> tuple[float, int]:
    """Total CT nodes expanded by `baseline` over `config` on the instances both solve, and their number."""
    solved = df[df["status"] == "optimal"]
    a = solved[solved["solver"] == baseline].set_index(["map", "scen", "k"])["hl_expanded"]
    b = solved[solved["solver"] == config].set_index(["map", "scen", "k"])["hl_expanded"]
    both = a.index.intersection(b.index)
    if len(both) == 0:
        return float("nan"), 0
    return float(a[both].sum()) / max(1.0, float(b[both].sum())), len(both)


def cost_disagreements(df: pd.DataFrame) -> pd.DataFrame:
    """Instances on which configurations that solved them report different costs (must be empty)."""
    solved = df[df["status"] == "optimal"]
    costs = solved.groupby(["map", "scen", "k"])["cost"].nunique()
    return costs[costs > 1].reset_index()


@reports_input_errors
def main(argv: Optional[list[str]] = None) -> int:
    p = argparse.ArgumentParser(prog="mlcbs-report", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("results", type=Path, nargs="+", help="results CSVs (mlcbs-experiment, the benchmarks)")
    p.add_argument("--out", type=Path, required=True, help="the folder of the tables and plots")
    p.add_argument("--baseline", default="CBSH2-WDG", help="the solver the others are compared with")
    p.add_argument("--time-limit", type=float, help="seconds, for runs whose file has no time_limit column")
    p.add_argument("--no-plots", action="store_true")
    a = p.parse_args(argv)
    written = write_report(a.results, a.out, a.baseline, a.time_limit, plots=not a.no_plots)
    print(read_markdown(written))
    print("written: " + ", ".join(str(w) for w in written))
    return 0


if __name__ == "__main__":
    sys.exit(main())

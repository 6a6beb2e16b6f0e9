"""The frontier benchmark's report: solved counts, the commonly solved instances, the ratios to the reference
solvers of ../shared/reference/cbsh2rtc.csv and issue 9's criteria as PASS/FAIL lines (see frontier.py).

The reference has no CBSH2-RTC-wdg rows in the frontier suite, so the machine-speed check (c) compares CBSH2-WDG
with it on the reference's suite p1 (instances of other (map, k), run by the same command): rows of the results on
p1 instances are that check, the others the frontier suite.

Rows of a solver that is not an mlcbs configuration are an external solver measured by the same command (frontier
--external, benchmarks/external.py). They are compared as the reference's solvers are, and in place of the
reference's figures of a solver of the same name: the comparison solvers are the measured ones and the reference's
others. Measured runs whose solution the validator refused (status invalid) are listed."""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd

from mlcbs import configs
from mlcbs.errors import InputError
from mlcbs.experiments.suites import MOVINGAI

INSTANCE = ["map", "k", "scen_no"]
REF_WDG, REF_FULL, REF_CHBP = "CBSH2-RTC-wdg", "CBSH2-RTC-full", "CBSH2-RTC-CHBP"
REFERENCE_SOLVERS = [REF_WDG, REF_FULL, REF_CHBP]
BASELINE = "CBSH2-WDG"
RATIO_TARGET = 0.7       # criterion (b): runtime geometric mean at most 0.7x of CBSH2-RTC-full's
EARLIER_WDG_RATIO = 0.50  # (c): our CBSH2-WDG / CBSH2-RTC-wdg as measured earlier (the machine-speed check)
MIN_TIME = 1e-3           # runtimes below the clocks' resolution count as 1 ms in geometric means


def load_results(csv: Path) -> pd.DataFrame:
    """The frontier CSV's rows with `map` the map's stem, `scen_no` the scenario's number and `config` the
    registry name of the solver (the model dropped)."""
    df = pd.read_csv(csv)
    missing = {"map", "scen", "k", "solver", "status", "cost", "runtime_s", "hl_expanded"} - set(df.columns)
    if missing:
        raise InputError(f"{csv}: not a frontier results file (no columns {sorted(missing)})")
    df["map"] = df["map"].map(lambda p: Path(p).stem)
    scen = df["scen"].astype(str).str.extract(r"-(\d+)\.scen$", expand=False)
    if scen.isna().any():
        raise InputError(f"{csv}: scenario names not of the form <map>-random-<n>.scen: "
                         f"{sorted(df.scen[scen.isna()].unique())[:3]}")
    df["scen_no"] = scen.astype(int)
    df["config"] = df.solver.map(configs.config_of)
    return df


SUITE, SPEED_SUITE = "frontier", "p1"


def load_reference(path: Path) -> pd.DataFrame:
    """The reference's rows of both suites (`suite` frontier, and p1 for the machine-speed check)."""
    ref = pd.read_csv(path)
    missing = {"suite", "map", "k", "scen", "solver", "status", "cost", "runtime_s"} - set(ref.columns)
    if missing:
        raise InputError(f"{path}: not the reference file (no columns {sorted(missing)})")
    ref = ref[ref.suite.isin([SUITE, SPEED_SUITE])].rename(columns={"scen": "scen_no"})
    return ref.assign(config=ref.solver)


def speed_instances(ref: pd.DataFrame) -> pd.DataFrame:
    """The p1 instances CBSH2-RTC-wdg solved (map, k, scen_no): our CBSH2-WDG reruns them for the speed check (its
    timeouts would add no ratio, only 30 s each)."""
    solved = (ref.suite == SPEED_SUITE) & (ref.config == REF_WDG) & (ref.status == "optimal")
    return ref[solved][INSTANCE].drop_duplicates()


def _solved(df: pd.DataFrame, solver: str) -> pd.DataFrame:
    return df[(df.config == solver) & (df.status == "optimal")].set_index(INSTANCE)


def gm_ratio(mine: pd.DataFrame, theirs: pd.DataFrame, column: str = "runtime_s",
             floor: float = MIN_TIME) -> tuple[float, int]:
    """Geometric mean of `column` (runtime, or CT nodes with floor 1) mine / theirs over the instances both solved
    (indexed by INSTANCE) where both report it, and how many."""
    both = [i for i in mine.index.intersection(theirs.index)
            if not (pd.isna(mine[column][i]) or pd.isna(theirs[column][i]))]
    if len(both) == 0:
        return math.nan, 0
    logs = [math.log(max(float(mine[column][i]), floor)) - math.log(max(float(theirs[column][i]), floor))
            for i in both]
    return math.exp(sum(logs) / len(logs)), len(both)


def _fmt_ratio(ratio: float, n: int) -> str:
    return "-" if n == 0 else f"{ratio:.2f}x on {n}"


class Frontier:
    """The run's rows and the reference's, with the counts and ratios the report and its criteria use."""

    def __init__(self, df: pd.DataFrame, ref: pd.DataFrame | None, config_names: list[str]):
        if ref is None:
            ref = pd.DataFrame(columns=["suite", *INSTANCE, "config", "status", "cost", "runtime_s"])
        speed = df.set_index(INSTANCE).index.isin(speed_instances(ref).set_index(INSTANCE).index)
        self.speed = df[speed & (df.config == BASELINE)]
        self.speed_ref = ref[ref.suite == SPEED_SUITE]
        self.df = df[~speed & df.config.isin(config_names)]
        self.configs = [c for c in config_names if (self.df.config == c).any()]
        # External solvers measured by the same command: in place of the reference's figures of the same name.
        measured = df[~speed & ~df.config.isin(list(configs.REGISTRY))].assign(suite=SUITE)
        self.measured = list(dict.fromkeys(measured.config))
        self.ref_file = ref[ref.suite == SUITE]
        kept = self.ref_file[~self.ref_file.config.isin(self.measured)]
        self.ref = pd.concat([d for d in (kept, measured) if len(d)]) if len(measured) else kept
        self.ref_solvers = [s for s in REFERENCE_SOLVERS if (self.ref.config == s).any()] + \
                           [s for s in self.measured if s not in REFERENCE_SOLVERS]

    def speed_check(self) -> tuple[float, int, int]:
        """CBSH2-WDG / CBSH2-RTC-wdg runtime geometric mean on the p1 instances both solve, their count and the
        p1 instances rerun."""
        ratio, n = gm_ratio(_solved(self.speed, BASELINE), _solved(self.speed_ref, REF_WDG))
        return ratio, n, len(self.speed)

    def reached(self, config: str) -> pd.Index:
        return self.df[self.df.config == config].set_index(INSTANCE).index

    def solved(self, config: str) -> pd.DataFrame:
        return _solved(self.df, config)

    def ref_solved(self, solver: str, on: pd.Index | None = None) -> pd.DataFrame:
        s = _solved(self.ref, solver)
        return s if on is None else s[s.index.isin(on)]

    def ref_reached(self, solver: str) -> pd.Index:
        return self.ref[self.ref.config == solver].set_index(INSTANCE).index

    def label(self, solver: str) -> str:
        return f"{solver} (measured)" if solver in self.measured else solver

    def ratio(self, config: str, solver: str, column: str = "runtime_s") -> tuple[float, int]:
        return gm_ratio(self.solved(config), self.ref_solved(solver), column, MIN_TIME if column == "runtime_s" else 1)

    def measured_vs_reference(self) -> list[str]:
        """Each measured solver against the reference's figures of the same name on the instances both have: does the
        measurement reproduce them (status, CT nodes, cost) and at what speed (the machine's, for that solver)."""
        lines = []
        for s in self.measured:
            ours = self.ref[self.ref.config == s].set_index(INSTANCE)
            theirs = self.ref_file[self.ref_file.config == s].set_index(INSTANCE)
            both = ours.index.intersection(theirs.index)
            if len(both) == 0:
                continue
            ours, theirs = ours.loc[both], theirs.loc[both]
            solved = (ours.status == "optimal") & (theirs.status == "optimal")
            ratio, n = gm_ratio(ours[solved], theirs[solved])
            nodes = int((ours.hl_expanded[solved].astype(float) == theirs.hl_expanded[solved].astype(float)).sum())
            lines.append(f"  {s}: status the same on {int((ours.status == theirs.status).sum())} of {len(both)}; "
                         f"on the {int(solved.sum())} both solve, CT nodes the same on {nodes}, runtime measured / "
                         f"reference {_fmt_ratio(ratio, n)}")
        return lines

    def invalid(self) -> list[str]:
        """The measured external runs whose claimed solution the validator refused."""
        bad = self.ref[(self.ref.config.isin(self.measured)) & (self.ref.status == "invalid")]
        return [f"  {r['map']} k={r.k} scen {r.scen_no}: {r.config} claimed cost "
                f"{'-' if pd.isna(r.cost) else int(r.cost)}" for _, r in bad.iterrows()]

    def common(self) -> pd.Index:
        """The instances every configuration of the report solved."""
        sets = [self.solved(c).index for c in self.configs]
        out = sets[0] if sets else pd.Index([])
        for s in sets[1:]:
            out = out.intersection(s)
        return out

    def cost_disagreements(self) -> list[str]:
        replaced = self.ref_file[self.ref_file.config.isin(self.measured)]
        replaced = replaced.assign(config=replaced.config + " (reference)")
        frames = [d[d.status == "optimal"] for d in (self.df, self.ref, replaced, self.speed, self.speed_ref)]
        rows = pd.concat([d for d in frames if len(d)]) if any(len(d) for d in frames) else frames[0]
        out = []
        for key, g in rows.groupby(INSTANCE):
            if g.cost.astype(float).nunique() > 1:
                costs = ", ".join(f"{c} {int(v)}" for c, v in zip(g.config, g.cost.astype(float)))
                out.append(f"  {key[0]} k={key[1]} scen {key[2]}: {costs}")
        return out


def _map_ks(f: Frontier) -> list[tuple]:
    """The (map, k) of the run, in the run's order, then the reference's others."""
    pairs = list(zip(f.df["map"], f.df.k)) + list(zip(f.ref["map"], f.ref.k))
    return list(dict.fromkeys((m, int(k)) for m, k in pairs))


def _cell(text: str, width: int) -> str:
    return f"{text:>{width}}"


def _ref_count(f: Frontier, solver: str, g: pd.DataFrame) -> str:
    """A comparison solver's solved count: of the instances reached when measured here, else the reference's."""
    solved = int((g.status == "optimal").sum())
    if solver not in f.measured:
        return str(solved)
    return f"{solved}/{len(g)}" if len(g) else "-"


def _solved_table(f: Frontier, width: int) -> list[str]:
    names = f.configs + f.ref_solvers
    lines = ["solved per (map, k): ours of the instances reached; the reference's of 5 (measured elsewhere)"]
    if f.measured:
        lines.append(f"measured in this run, of the instances reached (in place of any reference figures): "
                     f"{', '.join(f.measured)}")
    lines.append(f"{'map':<24}{'k':>4}" + "".join(_cell(n, width) for n in names))
    for m, k in _map_ks(f):
        row = f"{m:<24}{k:>4}"
        for c in f.configs:
            g = f.df[(f.df.config == c) & (f.df["map"] == m) & (f.df.k == k)]
            row += _cell(f"{int((g.status == 'optimal').sum())}/{len(g)}" if len(g) else "-", width)
        for s in f.ref_solvers:
            g = f.ref[(f.ref.config == s) & (f.ref["map"] == m) & (f.ref.k == k)]
            row += _cell(_ref_count(f, s, g), width)
        lines.append(row)
    total = f"{'total':<28}" + "".join(_cell(f"{len(f.solved(c))}/{len(f.reached(c))}", width) for c in f.configs)
    return lines + [total + "".join(_cell(_ref_count(f, s, f.ref[f.ref.config == s]), width) for s in f.ref_solvers)]


def _common_table(f: Frontier, width: int) -> list[str]:
    common = f.common()
    lines = [f"on the {len(common)} instances every configuration solves: mean CT nodes expanded / mean runtime s",
             f"{'map':<24}{'k':>4}{'n':>4}" + "".join(_cell(c, width) for c in f.configs)]
    groups = [((m, k), common[(common.get_level_values("map") == m) & (common.get_level_values("k") == k)])
              for m, k in _map_ks(f)] + [(("all", ""), common)]
    for (m, k), on in groups:
        if len(on) == 0:
            continue
        row = f"{m:<24}{k:>4}{len(on):>4}"
        for c in f.configs:
            s = f.solved(c).loc[on]
            row += _cell(f"{s.hl_expanded.mean():.0f} / {s.runtime_s.mean():.2f}", width)
        lines.append(row)
    return lines


def _reference_table(f: Frontier, width: int) -> list[str]:
    lines = ["against the reference (or the solver measured in this run): its solved count (of all 45, or of the "
             "instances it reached when measured, and of the instances each configuration reached);",
             "per configuration the runtime geometric mean mlcbs / reference on the instances both solve (count)",
             f"{'reference':<18}{'solved':>7}" + "".join(_cell(c, width) for c in f.configs)]
    for s in REFERENCE_SOLVERS + [s for s in f.ref_solvers if s not in REFERENCE_SOLVERS]:
        solved = (f"{len(f.ref_solved(s))}/{len(f.ref_reached(s))}" if s in f.measured else str(len(f.ref_solved(s))))
        row = f"{s:<18}{solved:>7}"
        for c in f.configs:
            ratio, n = f.ratio(c, s)
            row += _cell(f"{len(f.ref_solved(s, f.reached(c)))} | {_fmt_ratio(ratio, n)}", width)
        note = "   (measured in this run)" if s in f.measured else "" if s in f.ref_solvers else \
            "   (no frontier rows in the reference)"
        lines.append(row + note)
    lines += ["", "CT nodes expanded: per configuration the geometric mean mlcbs / reference on the instances both "
                  "solve (count)",
              f"{'reference':<25}" + "".join(_cell(c, width) for c in f.configs)]
    for s in f.ref_solvers:
        lines.append(f"{s:<25}" + "".join(_cell(_fmt_ratio(*f.ratio(c, s, "hl_expanded")), width)
                                          for c in f.configs))
    return lines


def _verdict(ok: bool | None) -> str:
    return "n/a " if ok is None else "PASS" if ok else "FAIL"


def criteria(f: Frontier) -> list[str]:
    """Issue 9's criteria: (a) the best reasoning configuration solves at least as many as CBSH2-RTC-full, (b) its
    runtime geometric mean is at most 0.7x of CBSH2-RTC-full's on the instances both solve, (c) alongside, the
    machine-speed check CBSH2-WDG / CBSH2-RTC-wdg, (d) the learned configuration solves more than CHBP."""
    lines = ["issue 9's criteria"]
    full_suite = len(f.ref_file.drop_duplicates(INSTANCE)) or len(f.ref.drop_duplicates(INSTANCE)) or None

    def partial(c: str) -> str:
        n = len(f.reached(c))
        return f" [partial: {n} of {full_suite} instances reached]" if full_suite and n < full_suite else ""

    reasoning = [c for c in f.configs if c in {**configs.REASONING, **configs.CLUSTERS, **configs.SAFE_INTERVALS}]
    if reasoning and REF_FULL not in f.ref_solvers:
        lines += [f"(a) n/a   no {REF_FULL} rows", f"(b) n/a   no {REF_FULL} rows"]
    elif reasoning:
        best = max(reasoning, key=lambda c: (len(f.solved(c)), -f.ratio(c, REF_FULL)[0]
                                             if f.ratio(c, REF_FULL)[1] else -math.inf))
        mine, theirs = len(f.solved(best)), len(f.ref_solved(REF_FULL, f.reached(best)))
        lines.append(f"(a) {_verdict(mine >= theirs)}  best reasoning configuration {best} solved {mine} >= "
                     f"{f.label(REF_FULL)} {theirs} on the same instances{partial(best)}")
        ratio, n = f.ratio(best, REF_FULL)
        lines.append(f"(b) {_verdict(ratio <= RATIO_TARGET if n else None)}  {best} / {f.label(REF_FULL)} runtime "
                     f"geometric mean {_fmt_ratio(ratio, n)} commonly solved, target <= {RATIO_TARGET}x")
    else:
        lines += ["(a) n/a   no reasoning configuration in the run", "(b) n/a   no reasoning configuration in the run"]
    ratio, n = f.ratio(BASELINE, REF_WDG)
    where = "frontier suite"
    if n == 0:  # the reference has no CBSH2-RTC-wdg frontier rows: its suite p1, rerun by the same command
        ratio, n, rerun = f.speed_check()
        where = f"reference suite {SPEED_SUITE} ({rerun} instances rerun)"
    lines.append(f"(c) info  {BASELINE} rerun / {f.label(REF_WDG)} runtime geometric mean {_fmt_ratio(ratio, n)} "
                 f"solved by both on the {where}; earlier measured {EARLIER_WDG_RATIO:.2f}x (the machine-speed check)")
    learned = [c for c in f.configs if c in configs.ML]
    for c in learned:
        if REF_CHBP not in f.ref_solvers:
            lines.append(f"(d) n/a   no {REF_CHBP} rows")
            continue
        mine, theirs = len(f.solved(c)), len(f.ref_solved(REF_CHBP, f.reached(c)))
        lines.append(f"(d) {_verdict(mine > theirs)}  {c} solved {mine} > {f.label(REF_CHBP)} {theirs} on the same "
                     f"instances{partial(c)}")
    if not learned:
        lines.append("(d) n/a   no learned configuration in the run")
    return lines


SOLVED_TARGET, CHBP_NODES_TARGET, CHBP_RUNTIME_TARGET = 40 / 45, 1.0, 0.4


def _reasoning_configs(f: Frontier) -> list[str]:
    """The run's mlcbs configurations beyond the paper's five, which the targets against CHBP are for."""
    return [c for c in f.configs if c in configs.REGISTRY and c not in configs.CONFIGS]


def chbp_targets(f: Frontier) -> list[str]:
    """The targets past the cluster heuristic, for each reasoning configuration: at least 40 of the frontier suite's 45
    solved (that share of the instances reached), and against CBSH2-RTC-CHBP on the instances both solve at most 1.0x
    its CT nodes and 0.4x its runtime."""
    reasoning = _reasoning_configs(f)
    if REF_CHBP not in f.ref_solvers or not reasoning:
        return []
    lines = [f"targets against {f.label(REF_CHBP)}"]
    for c in reasoning:
        solved, reached = len(f.solved(c)), len(f.reached(c))
        target = math.ceil(SOLVED_TARGET * reached - 1e-9)
        nodes, n = f.ratio(c, REF_CHBP, "hl_expanded")
        runtime, _ = f.ratio(c, REF_CHBP)
        lines.append(f"  {_verdict(solved >= target)}  {c} solved {solved} of {reached}, target >= {target}")
        lines.append(f"  {_verdict(nodes <= CHBP_NODES_TARGET if n else None)}  {c} CT nodes {_fmt_ratio(nodes, n)}"
                     f" both solve, target <= {CHBP_NODES_TARGET}x")
        lines.append(f"  {_verdict(runtime <= CHBP_RUNTIME_TARGET if n else None)}  {c} runtime "
                     f"{_fmt_ratio(runtime, n)} both solve, target <= {CHBP_RUNTIME_TARGET}x")
    return lines + [""]


MOVINGAI_SOLVED_FACTOR, MOVINGAI_RUNTIME_TARGET = 1.2, 0.5


def movingai_targets(f: Frontier) -> list[str]:
    """The whole MovingAI benchmark's targets, for each reasoning configuration against CBSH2-RTC-CHBP measured in the
    same command: at least 1.2x its solved count on the instances reached, at most 0.5x its runtime on the instances
    both solve, and no map where it solves more."""
    reasoning = _reasoning_configs(f)
    if REF_CHBP not in f.ref_solvers or not reasoning:
        return []

    def per_map(solved: pd.DataFrame) -> pd.Series:
        return solved.index.get_level_values("map").value_counts()

    lines = [f"targets against {f.label(REF_CHBP)}, the MovingAI suite's"]
    for c in reasoning:
        theirs = f.ref_solved(REF_CHBP, f.reached(c))
        mine = f.solved(c)
        target = math.ceil(MOVINGAI_SOLVED_FACTOR * len(theirs) - 1e-9)
        runtime, n = f.ratio(c, REF_CHBP)
        ours_by_map, theirs_by_map = per_map(mine), per_map(theirs)
        behind = sorted(m for m, count in theirs_by_map.items() if count > ours_by_map.get(m, 0))
        ahead = sum(1 for m, count in ours_by_map.items() if count > theirs_by_map.get(m, 0))
        lines.append(f"  {_verdict(len(mine) >= target)}  {c} solved {len(mine)}, "
                     f"{len(mine) / max(1, len(theirs)):.2f}x {REF_CHBP}'s {len(theirs)}, target >= {target}")
        lines.append(f"  {_verdict(runtime <= MOVINGAI_RUNTIME_TARGET if n else None)}  {c} runtime "
                     f"{_fmt_ratio(runtime, n)} both solve, target <= {MOVINGAI_RUNTIME_TARGET}x")
        lines.append(f"  {_verdict(not behind)}  {c} maps where {REF_CHBP} solves more: "
                     f"{', '.join(behind) if behind else 'none'} (more than it on {ahead})")
    return lines + [""]


def report(df: pd.DataFrame, ref: pd.DataFrame | None, config_names: list[str], title: str = "",
           suite: str = SUITE) -> str:
    f = Frontier(df, ref, config_names)
    width = max([16] + [len(c) + 2 for c in f.configs + f.ref_solvers])
    models = sorted(set(s for s in f.df.solver if ":" in s))
    lines = [title] if title else []
    if models:
        lines.append("models: " + ", ".join(models))
    lines += _solved_table(f, width) + [""] + _common_table(f, width) + [""]
    if ref is not None or f.measured:
        targets = movingai_targets(f) if suite == MOVINGAI.name else chbp_targets(f)
        lines += _reference_table(f, 2 * width) + [""] + criteria(f) + [""] + targets
    else:  # e.g. validation scenarios the reference did not measure: its counts and the criteria would be zeros
        lines += ["no reference compared, so no criteria", ""]
    if f.measured:
        again = f.measured_vs_reference()
        if again:
            lines += ["measured solvers against the reference's figures of the same name (the same instances):",
                      *again, ""]
        invalid = f.invalid()
        lines += [f"measured external runs whose solution mlcbs's validator refused: {len(invalid)}", *invalid]
    disagree = f.cost_disagreements()
    lines.append(f"optimal costs disagreeing between configurations or with the reference: {len(disagree)} instances")
    return "\n".join(lines + disagree)


def report_file(csv: Path, config_names: list[str], reference: Path | None, suite: str = SUITE) -> str:
    df = load_results(csv)
    settings = ", ".join(f"{c}={df[c].iloc[0]}" for c in ("clock", "time_limit") if c in df.columns and len(df))
    return report(df, load_reference(reference) if reference is not None else None, config_names,
                  f"results: {csv} ({settings})", suite)

"""Tables of benchmark results: per configuration and (map, k), solved counts and runtime / CT-node
statistics on the instances solved by every configuration."""

from __future__ import annotations

import pandas as pd


def commonly_solved_table(df: pd.DataFrame, configs: list[str]) -> str:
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

"""Moved to mlcbs.report (the report of every results file: `mlcbs-report`); the text tables the benchmark
scripts print are re-exported here so that existing imports keep working."""

from mlcbs.report import commonly_solved_table, cost_disagreements, node_ratio  # noqa: F401

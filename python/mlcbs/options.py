"""The solver's options as Python sees them, made from the C++ option table (option_table.hpp): solve()'s typed
keyword signature and docstring, and what Hydra's solver schema is made from (mlcbs.experiments.experiment)."""

from __future__ import annotations

import inspect
import os
from typing import Any, Optional

from mlcbs import _core

__all__ = ["OPTIONS", "PYTHON_TYPES", "selector_variant", "option_defaults", "options_markdown", "solve", "solver_name"]

OPTIONS: list[dict] = _core.option_table()  # name, flag, type, default, help; min/max or choices
PYTHON_TYPES = {"bool": bool, "int": int, "float": float, "str": str, "list[float]": "list[float]"}  # the table's types


def option_defaults() -> dict[str, Any]:
    """Every option's default: the strongest configuration (mlcbs.DEFAULT_CONFIGURATION), as for every door."""
    return {o["name"]: o["default"] for o in OPTIONS}


def options_markdown() -> str:
    """The solver options as a Markdown table (the docs' reference, docs/executable.md, checked by tests/test_docs.py)."""
    def default(o: dict) -> str:
        return "[]" if o["type"] == "list[float]" else str(int(o["default"]) if o["type"] == "bool" else o["default"])
    rows = ["| flag | Python keyword | type | default | what it does |", "|---|---|---|---|---|"]
    for o in OPTIONS:
        flag = f"`{o['flag']}`" if o["flag"] else "(Python only)"
        values = f" (one of {', '.join(o['choices'])})" if "choices" in o else ""
        rows.append(f"| {flag} | `{o['name']}` | {o['type']} | `{default(o)}` | {o['help']}{values} |")
    return "\n".join(rows) + "\n"


def solver_name(config: Optional[str] = None, **options: Any) -> str:
    """The name the engine gives a configuration and solve() keywords: SolveResult.solver without a model's name
    (CBSH2-WDG+T+C+R, CBSH2-WDG+T+C+R+ML+o0cardinals, ...)."""
    if options.get("selector") == "linear" and not len(options.get("linear_weights", ())):
        options = {**options, "linear_weights": [0.0] * len(_core.feature_names())}  # the name does not depend on them
    return _core.solver_name(config=config, **options)


def selector_variant(options: dict) -> str:
    """What the engine's name adds to a selector for a variant of it: of the learned selector (`+o0cardinals`,
    `+shortlist5`), or of another with a shortlist (O0's `+shortlist5`); "" for the plain selector. A result of a
    variant carries it in its name."""
    if options.get("selector") == "linear":
        return solver_name(**options).partition("+ML")[2]
    full, plain = solver_name(**options), solver_name(**{**options, "shortlist": 0})
    return full[len(plain):] if full.startswith(plain) else ""


def solve(instance: _core.Instance, *, config: Optional[str] = None, model: Optional[str] = None,
          recorder: Optional[_core.DatasetWriter] = None, **options: Any) -> _core.SolveResult:
    if model is not None:
        from mlcbs.model_files import is_model_name, shipped_models_dir
        models_dir = str(shipped_models_dir()) if is_model_name(model) else None
        model = model if is_model_name(model) else os.fspath(model)
        if not is_model_name(model) and "/" not in model and not model.endswith(".json"):
            model = f"./{model}"  # a path given as os.PathLike: the executable's rule would take it for a name
        return _core.solve(instance, config=config, model=model, models_dir=models_dir, recorder=recorder, **options)
    return _core.solve(instance, config=config, recorder=recorder, **options)


solve.__doc__ = _core.solve.__doc__.split("\n", 1)[-1].lstrip() if _core.solve.__doc__ else None
solve.__signature__ = inspect.Signature(
    [inspect.Parameter("instance", inspect.Parameter.POSITIONAL_OR_KEYWORD, annotation=_core.Instance),
     inspect.Parameter("config", inspect.Parameter.KEYWORD_ONLY, default=None, annotation=Optional[str]),
     inspect.Parameter("model", inspect.Parameter.KEYWORD_ONLY, default=None, annotation=Optional[str]),
     inspect.Parameter("recorder", inspect.Parameter.KEYWORD_ONLY, default=None,
                       annotation=Optional[_core.DatasetWriter]),
     *(inspect.Parameter(o["name"], inspect.Parameter.KEYWORD_ONLY, default=o["default"], annotation=PYTHON_TYPES[o["type"]])
       for o in OPTIONS)],
    return_annotation=_core.SolveResult)

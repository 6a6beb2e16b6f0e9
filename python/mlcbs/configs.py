"""Named solver configurations (keyword arguments of mlcbs.solve), as the CBS literature names them.

One registry, REGISTRY: a configuration's name is the solver name the engine prints for its options (the summary
line, the stats CSV `solver` column, mlcbs.solve(...).solver), checked by tests/test_configs.py. The learned one
needs a model and is named by the executable with it: CBSH2-WDG+T+C+R+ML is `CBSH2-WDG+T+C+R+ML:<model>`
(solver_name() below).
"""

from itertools import combinations

# The paper's five (Huang et al., AAAI 2021); CONFIGS keeps its old meaning, the paper's set.
CONFIGS = {
    "CBS": dict(heuristic="none", selector="earliest", bypass=False),
    "ICBS": dict(heuristic="none", selector="o0", bypass=True),
    "CBSH-CG": dict(heuristic="cg", selector="o0", bypass=True),
    "CBSH-DG": dict(heuristic="dg", selector="o0", bypass=True),
    "CBSH2-WDG": dict(heuristic="wdg", selector="o0", bypass=True),
}
PAPER = CONFIGS

# Symmetry reasoning on CBSH2-WDG (issue 9), every combination, in the engine's naming order T, C, R.
_MODULES = {"T": "target", "C": "corridor", "R": "rectangle"}
REASONING = {
    "CBSH2-WDG+" + "+".join(letters): {**CONFIGS["CBSH2-WDG"], **{_MODULES[m]: True for m in letters}}
    for n in (1, 2, 3) for letters in combinations("TCR", n)
}

# The learned selector on top of all three reasonings; the model is chosen per run (a shipped name or a file).
ML_SUFFIX = "+ML"
ML = {"CBSH2-WDG+T+C+R+ML": {**REASONING["CBSH2-WDG+T+C+R"], "selector": "linear"}}

REGISTRY = {**CONFIGS, **REASONING, **ML}


def needs_model(name: str) -> bool:
    return REGISTRY[name].get("selector") == "linear"


def solver_name(name: str, model: str | None = None) -> str:
    """The engine's name of a run of configuration `name` (with `model` for a learned one)."""
    if needs_model(name) != (model is not None):
        raise ValueError(f"configuration {name}: " + ("needs a model" if model is None else "takes no model"))
    return name if model is None else f"{name}:{model}"


def config_of(solver: str) -> str:
    """The configuration of an engine solver name: the name itself, or the part before `:<model>`."""
    return solver.split(":", 1)[0]


def executable_args(name: str, model: str | None = None) -> list[str]:
    """The `mlcbs` executable's options for configuration `name`."""
    o = REGISTRY[name]
    args = ["--heuristic", o["heuristic"], "--bypass", str(int(o["bypass"]))]
    if needs_model(name):
        solver_name(name, model)  # checks the model is given
        args += ["--model", model]  # --model is the linear selector, and excludes --selector
    else:
        args += ["--selector", o["selector"]]
    for option in _MODULES.values():
        args += [f"--{option}", str(int(o.get(option, False)))]
    return args

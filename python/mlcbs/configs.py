"""Named solver configurations (keyword arguments of mlcbs.solve), as the CBS literature names them.

One registry, REGISTRY: the engine's named configurations (mlcbs.configurations(), the registry the executable's
--config reads) and the learned one on top. A configuration's name is the solver name the engine prints for its
options (the summary line, the stats CSV `solver` column, mlcbs.solve(...).solver), checked by
tests/test_configs.py. The learned one needs a model and is named by the executable with it: CBSH2-WDG+T+C+R+ML is
`CBSH2-WDG+T+C+R+ML:<model>` (solver_name() below).
"""

from mlcbs._core import configurations

_ENGINE = configurations()  # the engine's registry (cpp/options/configurations.hpp): names and options

# The paper's five (Huang et al., AAAI 2021); CONFIGS keeps its old meaning, the paper's set.
PAPER_NAMES = ("CBS", "ICBS", "CBSH-CG", "CBSH-DG", "CBSH2-WDG")
CONFIGS = {name: _ENGINE[name] for name in PAPER_NAMES}
PAPER = CONFIGS


def _search_variant(options: dict) -> bool:
    """Whether the configuration changes how the search runs (safe intervals, the portfolio): its own group."""
    return options["safe_intervals"] or options["portfolio"]


# The cluster heuristic on top of the strongest reasoning (after Shen et al.'s CHBP, ICAPS 2023), and with area
# reasoning beside it.
CLUSTERS = {name: options for name, options in _ENGINE.items() if options["clusters"] and not _search_variant(options)}

# Safe-interval planning of long waits on top of the cluster heuristic.
SAFE_INTERVALS = {name: options for name, options in _ENGINE.items() if options["safe_intervals"]}

# O0 and O0 with its ties to the latest conflict, searching in turns, on top of the strongest reasoning.
PORTFOLIO = {name: options for name, options in _ENGINE.items() if options["portfolio"]}

# Symmetry reasoning on CBSH2-WDG (issue 9), every combination, in the engine's naming order T, C, R; area
# reasoning alone.
REASONING = {name: options for name, options in _ENGINE.items()
             if name not in CONFIGS and not options["clusters"] and not _search_variant(options)}

# The learned selector on top of all three reasonings; the model is chosen per run (a shipped name or a file).
ML_SUFFIX = "+ML"
# With +o0cardinals, O0 picks at nodes with two or more cardinal conflicts (the model elsewhere).
ML = {"CBSH2-WDG+T+C+R+ML": {**REASONING["CBSH2-WDG+T+C+R"], "selector": "linear"},
      "CBSH2-WDG+T+C+R+ML+o0cardinals": {**REASONING["CBSH2-WDG+T+C+R"], "selector": "linear",
                                         "o0_when_cardinals": True}}

# O0 with a lookahead over its top 5: the first f-cardinal conflict (both children raise the bound), after
# Boyarski et al.'s f-aware prioritization (AAAI 2021).
LOOKAHEAD = {"CBSH2-WDG+T+C+R+shortlist5": {**REASONING["CBSH2-WDG+T+C+R"], "shortlist": 5}}

REGISTRY = {**CONFIGS, **REASONING, **CLUSTERS, **SAFE_INTERVALS, **PORTFOLIO, **ML, **LOOKAHEAD}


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

"""
mlcbs C++ core: MovingAI instances and optimal CBS.
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import os
import typing
__all__: list[str] = ['DEFAULT_CONFIGURATION', 'DatasetWriter', 'FEATURE_SCHEMA_VERSION', 'Grid', 'InputError', 'Instance', 'OutputError', 'PAPER_BASELINE', 'SolveResult', 'bind_model', 'cgroup_memory_limit_mb', 'check_solution', 'configurations', 'default_memory_limit_mb', 'feature_names', 'model_configuration', 'o1_labels', 'option_table', 'read_svmrank', 'solve', 'solver_name', 'sum_of_costs']
class InputError(ValueError):
    """
    Bad input: the message names the file, the line and the problem (a ValueError).
    """
class OutputError(InputError):
    """
    An output that could not be written: the message names the file (an InputError).
    """
class Grid:
    """
    A MovingAI grid map (x = column, y = row).
    """
    @staticmethod
    def from_array(passable: numpy.ndarray, name: str = '<array>') -> Grid:
        """
        A grid from a bool array of shape (height, width), True where a cell is passable.
        """
    @staticmethod
    def from_rows(rows: collections.abc.Sequence[str], name: str = '<rows>') -> Grid:
        ...
    @staticmethod
    def load(path: str | os.PathLike[str]) -> Grid:
        """
        Read a .map file (str or os.PathLike); raises InputError (a ValueError) on bad input.
        """
    def distance(self, a: tuple[typing.SupportsInt | typing.SupportsIndex, typing.SupportsInt | typing.SupportsIndex], b: tuple[typing.SupportsInt | typing.SupportsIndex, typing.SupportsInt | typing.SupportsIndex]) -> int | None:
        """
        4-connected distance, None when unreachable.
        """
    def passable(self, x: int, y: int) -> bool:
        ...
    def to_array(self) -> numpy.typing.NDArray[numpy.bool]:
        """
        The bool array of shape (height, width), True where a cell is passable (Grid.from_array's input).
        """
    @property
    def height(self) -> int:
        """
        Rows (y).
        """
    @property
    def num_passable(self) -> int:
        """
        Passable cells.
        """
    @property
    def path(self) -> str:
        """
        The .map file read, or the name given.
        """
    @property
    def width(self) -> int:
        """
        Columns (x).
        """
class Instance:
    """
    A grid and k agents with distinct starts and distinct goals.
    """
    @staticmethod
    def from_agents(grid: Grid, starts: collections.abc.Sequence[tuple[typing.SupportsInt | typing.SupportsIndex, typing.SupportsInt | typing.SupportsIndex]], goals: collections.abc.Sequence[tuple[typing.SupportsInt | typing.SupportsIndex, typing.SupportsInt | typing.SupportsIndex]]) -> Instance:
        """
        Agents from (x, y) starts and goals.
        """
    @staticmethod
    def from_scen(grid: Grid, scen_path: str | os.PathLike[str], k: int) -> Instance:
        ...
    @staticmethod
    def load(map_path: str | os.PathLike[str], scen_path: str | os.PathLike[str], k: int) -> Instance:
        """
        The first k agents of a .scen file on a .map file (paths: str or os.PathLike).
        """
    @staticmethod
    def random(grid: Grid, k: int, seed: int) -> Instance:
        """
        k agents paired at random in the largest connected component (the paper's protocol).
        """
    def __repr__(self) -> str:
        ...
    def write_scen(self, path: str | os.PathLike[str], map_name: str) -> None:
        """
        Write a .scen file; refuses to overwrite an existing file.
        """
    @property
    def goals(self) -> list[tuple[int, int]]:
        """
        Each agent's goal (x, y).
        """
    @property
    def grid(self) -> Grid:
        """
        The map.
        """
    @property
    def num_agents(self) -> int:
        """
        k.
        """
    @property
    def source(self) -> str:
        """
        Where the agents came from: the .scen file, or how they were made.
        """
    @property
    def starts(self) -> list[tuple[int, int]]:
        """
        Each agent's start (x, y).
        """
class SolveResult:
    """
    What solve() returns: the status, the solution and the statistics.
    """
    def __repr__(self) -> str:
        ...
    def path_array(self, agent: typing.SupportsInt | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.int32]:
        """
        The path of one agent as an int array of shape (T + 1, 2), columns x, y.
        """
    @property
    def cost(self) -> int | None:
        """
        The optimal sum of costs, None when unsolved.
        """
    @property
    def lower_bound(self) -> int:
        """
        A proven lower bound on the optimal sum of costs (the cost when solved).
        """
    @property
    def paths(self) -> list:
        """
        One list of (x, y) per agent, from t = 0 to its arrival (empty when unsolved).
        """
    @property
    def solved(self) -> bool:
        """
        Whether an optimal solution was found.
        """
    @property
    def solver(self) -> str:
        """
        The configuration's name (as the stats CSV's solver column).
        """
    @property
    def stats(self) -> dict:
        """
        Statistics by name, as in the stats CSV.
        """
    @property
    def status(self) -> str:
        """
        optimal, timeout, node_limit, memory_limit or no_solution.
        """
class DatasetWriter:
    """
    Writes SVMrank training data (labels from the O1 ranking) and a CSV sidecar of the
    nodes a solve(..., recorder=...) observes. Never overwrites a file. The files appear
    under their names only at close() (or the end of a with-block), complete.
    label_rule='paper' (default): label 1 for the top label_fraction, ties together, the best
    group always in; 'authors': the top 10% with ties, capped at label_fraction (labels.hpp).
    max_nodes > 0: write at most that many nodes, then stop the solve (status 'node_limit').
    """
    def __enter__(self) -> DatasetWriter:
        ...
    def __exit__(self, arg0: typing.Any, arg1: typing.Any, arg2: typing.Any) -> None:
        ...
    def __init__(self, svmrank_path: str | os.PathLike[str], sidecar_path: str | os.PathLike[str], instance_name: str, first_qid: int = 1, label_fraction: float = 0.2, *, label_rule: str = 'paper', max_nodes: int = 0) -> None:
        ...
    def close(self) -> None:
        """
        Publish both files under their final names (OutputError if a write failed).
        """
    def discard(self) -> None:
        """
        Remove both files unpublished.
        """
    @property
    def full(self) -> bool:
        """
        Whether max_nodes nodes have been written.
        """
    @property
    def label_rule(self) -> str:
        """
        'paper' or 'authors'.
        """
    @property
    def max_nodes(self) -> int:
        """
        The cap on nodes written (0: none).
        """
    @property
    def next_qid(self) -> int:
        """
        The SVMrank qid the next node gets.
        """
    @property
    def nodes_skipped(self) -> int:
        """
        Nodes observed but not written (one conflict, or no pair to rank).
        """
    @property
    def nodes_written(self) -> int:
        """
        Nodes written so far.
        """
def bind_model(model: str | os.PathLike[str], *, config: str | None = None, models_dir: str | os.PathLike[str] | None = None) -> dict:
    """
    The model a run of configuration `config` (None: none asked) uses and the configuration it runs under (model_binding.hpp): its own; another asked, the map's model trained for that one, else a note warning of the mix. A dict: name, path, trained_for, configuration, note.
    """
def cgroup_memory_limit_mb(root: str | os.PathLike[str] = '') -> float | None:
    """
    The tightest cgroup memory limit on this process in MB, None if there is none.
    """
def check_solution(instance: Instance, paths: collections.abc.Sequence[collections.abc.Sequence[tuple[typing.SupportsInt | typing.SupportsIndex, typing.SupportsInt | typing.SupportsIndex]]]) -> str:
    """
    Independent check of paths given as (x, y) sequences: '' when valid, else the first problem.
    """
def configurations() -> dict:
    """
    The named solver configurations (mlcbs.solve keyword arguments by name, the paper's first); each name is the solver name solve() gives those options.
    """
def default_memory_limit_mb() -> float:
    """
    The memory limit of a solve with memory_limit_mb=0: 80% of the smaller of physical memory and the
    process's cgroup limit (v1 or v2).
    """
def feature_names() -> list[str]:
    """
    The conflict features' names; index i is feature i + 1 of the paper.
    """
def model_configuration(text: str, path: str | os.PathLike[str]) -> str:
    """
    The configuration a model file's text was trained for (ModelFile::configuration); InputError naming `path`.
    """
def o1_labels(scores: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], label_fraction: float = 0.2, *, label_rule: str = 'paper') -> list[int]:
    """
    The labels a DatasetWriter gives a node's O1 scores (higher is better, inf for an infeasible child):
    the same C++ function, for relabelling a collected data set with another fraction or rule.
    """
def option_table() -> list:
    """
    The solver's options, one dict each (name, flag, type, default, help; min and max, or choices): the table solve()'s keywords, the executable's flags and Hydra's solver schema are made from.
    """
def read_svmrank(path: str | os.PathLike[str], n_features: int) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.int64]]:
    """
    SVMrank data as dense arrays (x: rows x n_features float64, labels: float64, qid: int64), the format
    DatasetWriter writes; indices are 1-based, a missing one is 0. A malformed line raises InputError
    naming the file and the line.
    """
def solve(instance: Instance, *, config: str | None = None, model: str | os.PathLike[str] | None = None, models_dir: str | os.PathLike[str] | None = None, recorder: DatasetWriter | None = None, **kwargs) -> SolveResult:
    """
    Solve optimally (sum of costs) within the limits. The defaults are CBSH2-WDG+T+C+R+CH, the strongest configuration, as for the executable; config names another (configurations(), applied first, the keywords override it): config='CBSH2-WDG' is the paper's baseline. model (a shipped name or a model file) selects conflicts by that learned ranker, under the configuration it was trained for unless config asks for another (then the map's model trained for that one, or a warning). With a recorder (DatasetWriter), every conflict selection is written as training data; a recorder with max_nodes stops the solve once full (status 'node_limit'). Arguments are checked strictly: a wrong type or value raises InputError.
    
    Keyword arguments (the executable's flag in brackets):
      time_limit: float = 60  time limit in seconds, on the clock [--cutoffTime]
      clock: str = wall  what the limit counts: wall = elapsed seconds, cpu = the process's CPU seconds (the same budget however loaded the machine is; runtime_s is then CPU time) [--clock]
      node_limit: int = 0  stop after expanding this many CT nodes (0: no limit) [--nodeLimit]
      seed: int = 0  seed of all tie-breaking [--seed]
      heuristic: str = wdg  CT-node heuristic: none, cg, dg or wdg (CBSH2's) [--heuristic]
      selector: str = o0  conflict selection: o0 = cardinal first, o0-latest = o0 with ties to the latest conflict, earliest, random, or a lookahead oracle: o1 = tightest child bound, o2 = fewest child conflicts, o1o2 = o1, ties by o2; linear = a learned ranker (a model) [--selector]
      clusters: bool = true  the cluster heuristic: groups of pairwise independent agents that cannot all keep their costs add their extra cost to the heuristic's bound [--clusterHeuristic]
      bypass: bool = true  adopt equally cheap child paths with fewer conflicts [--bypass]
      safe_intervals: bool = false  plan single agents by safe intervals (SIPP): waits cost no search, paths cost the same [--safeIntervals]
      portfolio: bool = false  two searches in turns on one thread, O0 with ties to the earliest and to the latest conflict: the first to finish answers (both are optimal) [--portfolio]
      target: bool = true  target reasoning: split a conflict with an agent resting at its goal by length constraints [--target]
      corridor: bool = true  corridor reasoning: split a conflict of two agents crossing a corridor (a chain of cells with two neighbours) in opposite directions by range constraints, one agent kept off its exit until the other can have passed [--corridor]
      pseudo_corridor: bool = false  pseudo-corridor reasoning: split a head-on conflict anywhere (the agents swap cells, or meet at one coming from where the other goes) by the range constraints of a corridor one move long, where its class is at least the plain split's [--pseudoCorridor]
      rectangle: bool = true  rectangle reasoning: split a vertex conflict of two agents crossing a rectangle of equally short paths by barrier constraints, found with the agents' MDDs [--rectangle]
      area: bool = false  area reasoning: split a vertex conflict that rectangles leave by vertex constraints on each agent's exits from the area where the agents' MDDs meet at the same times, when a search of the MDDs proves that no two paths pass both [--area]
      linear_weights: list[float] = []  the linear selector's weights, one per feature (the executable takes them from --model)
      o0_when_cardinals: bool = false  with a model: O0's pick at nodes with two or more cardinal conflicts, the model's elsewhere [--o0WhenCardinals]
      shortlist: int = 0  O0's or the model's first of its top N conflicts (non-cardinal ones skipped) whose two children both raise the bound g + h (O1's lookahead), else its top pick (0: its top pick) [--shortlist]
      pair_node_budget: int = 16  CT expansions per 2-agent WDG sub-search [--pairBudget]
      threads: int = 0  threads scoring a node's children while recording (0: all cores; the data are the same) [--threads]
      reuse_lookahead: bool = true  lookaheads reuse low-level searches across nodes (the same results, faster) [--reuseLookahead]
      memory_limit_mb: float = 0  stop at this resident memory in MB (0: 80% of the smaller of physical memory and the cgroup limit) [--memoryLimit]
    """
def solver_name(*, config: str | None = None, **kwargs) -> str:
    """
    The name the engine gives a configuration and solve() keywords (as SolveResult.solver, without the model's name): CBSH2-WDG+T+C+R, CBSH2-WDG+ML+o0cardinals, ...
    """
def sum_of_costs(instance: Instance, paths: collections.abc.Sequence[collections.abc.Sequence[tuple[typing.SupportsInt | typing.SupportsIndex, typing.SupportsInt | typing.SupportsIndex]]]) -> int:
    ...
DEFAULT_CONFIGURATION: str = 'CBSH2-WDG+T+C+R+CH'
FEATURE_SCHEMA_VERSION: int = 2
PAPER_BASELINE: str = 'CBSH2-WDG'

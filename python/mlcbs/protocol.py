"""The paper's training and evaluation protocol (Section 6) in one place: the six maps, the number of agents
each collection uses, the instance seeds of every set, and the caps and quotas of collection and merging.

    from mlcbs import protocol
    m = protocol.get("random")          # or the map stem: protocol.get("random-20-20-25-v1")
    m.k, m.map_file(), m.seeds("train"), m.ml_s, m.ml_o   # 18, .../random-20-20-25-v1.map, [1..30], ...

Instances are the paper's: k start/goal pairs drawn at random among the cells of the map's largest connected
component, `mlcbs.Instance.random(grid, k, seed)`, one per seed. The seed sets are disjoint, so no training
instance is ever a test, validation or evaluation instance (checked below at import):

    set          seeds        use
    train        1-30         collection for ML-S / ML-O (the paper's 30 training instances per map)
    test         1001-1020    collection of the test data set (the paper's 20; Table 2 metrics)
    validation   2001-2030    choosing settings (C, caps) without touching the evaluation instances
    evaluation   3001-3025    solving runs that compare solvers, at any k (the same seeds for every k)

Collection caps per training or test instance: a time limit of COLLECT_TIME_LIMIT s and at most
COLLECT_MAX_NODES_PER_INSTANCE written CT nodes (the recording and the solve stop there; see mlcbs.learning.collect).
Merging: ML-S takes ML_S_NODES nodes from the map's own training set, at most ML_S_MAX_PER_INSTANCE from
any one instance; ML-O takes ML_O_NODES_PER_MAP nodes from each of the five other maps' training sets, at
most ML_O_MAX_PER_INSTANCE from any one instance; both sampled with MERGE_SEED. Collected folders live at
`<data>/<short>-<set>` (e.g. data/random-train) and merged sets at `<data>/<map stem>-ml-s` / `-ml-o`
(the model names, mlcbs.model_files) and `<data>/<map stem>-test`.

Configurations (CONFIGURATIONS): the protocol collects and trains under the paper's CBSH2-WDG, under symmetry
reasoning (CBSH2-WDG+T+C+R, feature schema 2) and under the default, reasoning with the cluster heuristic
(CBSH2-WDG+T+C+R+CH): the same seeds, everything named with the configuration's suffix (`-tcr`, `-tcrch`):
folders `<data>/<short>-<set>-tcr`, sets and models `<map stem>-ml-s-tcr`, `-ml-o-tcr`, `<map stem>-test-tcr`. A
model is for solving under its configuration. The collections with reasoning use `reasoning_k`, the largest k of
the paper's range for the map (its Table 3): at the collection k, reasoning leaves almost nothing to search
(measured: 1,077 recorded nodes on room's 30 training instances against 17,322 without reasoning, 104 against
6,465 on warehouse, 2,888 against 13,941 on random). Maze's is its paper k, 30, not the range's top, 46: at 46
the O1 lookahead records a handful of nodes per instance in 60 s (165, 3, 52 and 0 on training seeds 1, 2 and
test seeds 1001, 1002), while at 30 no solver finishes the frontier suite's maze instances in 30 s either.
Game's is 65 (its larger evaluation k), not 130: at 130 the root under O1 does not finish in 60 s (0 nodes on
training seeds 1, 2 and test seeds 1001, 1002); at 65 O1 records 466 nodes on seed 1 in 60 s and O0 does not
solve it in 30 s.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from mlcbs.files import InputError

SEEDS: dict[str, range] = {
    "train": range(1, 31),
    "test": range(1001, 1021),
    "validation": range(2001, 2031),
    "evaluation": range(3001, 3026),
}
COLLECTED_SETS = ("train", "test")  # the sets that are recorded as training data

COLLECT_TIME_LIMIT = 60.0
COLLECT_MAX_NODES_PER_INSTANCE = 2000
ML_S_NODES = 5000
ML_S_MAX_PER_INSTANCE = 500      # 10% of the set: no instance can dominate ML-S
ML_O_NODES_PER_MAP = 1000
ML_O_MAX_PER_INSTANCE = 100      # 10% of a map's share, 2% of the ML-O set
MERGE_SEED = 0

CONFIGURATION = "CBSH2-WDG"                       # the paper's
REASONING_CONFIGURATION = "CBSH2-WDG+T+C+R"        # symmetry reasoning
DEFAULT_CONFIGURATION = "CBSH2-WDG+T+C+R+CH"       # the engine's default: reasoning and the cluster heuristic
# The configurations the protocol collects and trains under, with the suffix of their folders, sets and models.
CONFIGURATIONS = {CONFIGURATION: "", REASONING_CONFIGURATION: "-tcr", DEFAULT_CONFIGURATION: "-tcrch"}
FOLLOW_SUFFIX = "-follow"


def suffix(config: str) -> str:
    """The name suffix of the collections, sets and models of a protocol configuration."""
    check_configuration(config)
    return CONFIGURATIONS[config]


def check_configuration(config: str) -> str:
    """`config` if the protocol trains under it, else an InputError naming those it does."""
    if config not in CONFIGURATIONS:
        raise InputError(f"configuration '{config}': the protocol collects and trains under "
                         f"{', '.join(CONFIGURATIONS)}")
    return config


def has_reasoning(config: str) -> bool:
    """Whether a protocol configuration searches with symmetry reasoning (and so collects at `reasoning_k`)."""
    return check_configuration(config) != CONFIGURATION


_SOURCE_ROOT = Path(__file__).resolve().parents[2]  # the repository when running from a source tree
_PACKAGE_ROOT = Path(__file__).resolve().parent     # an installed wheel carries maps/ here (pyproject.toml)


def data_roots() -> list[Path]:
    """Where a relative map path (maps/...) is looked up after the current directory: the installed package's
    maps, then the source tree this package runs from."""
    return [r for r in (_PACKAGE_ROOT, _SOURCE_ROOT) if (r / "maps").is_dir()]


@dataclass(frozen=True)
class ProtocolMap:
    short: str   # the paper's name for the map: game, random, maze, room, warehouse, city
    path: str    # the map file, relative to the repository root
    k: int       # agents in the collected (training and test) instances: the paper's (Table 2), or scaled (paper_k)
    larger_k: int  # the second k of the ML-S / ML-O evaluation (the first is k)
    reasoning_k: int  # agents in the instances collected with symmetry reasoning: the top of the paper's range
    paper_k: int | None = None  # the paper's collection k, where k is scaled down from it (the comment above MAPS says why)

    @property
    def stem(self) -> str:
        """The map file's stem, which names the models (`<stem>-ml-s`, `<stem>-ml-o`)."""
        return Path(self.path).stem

    @property
    def ml_s(self) -> str:
        return self.model("ml-s")

    @property
    def ml_o(self) -> str:
        return self.model("ml-o")

    def collected_k(self, config: str = CONFIGURATION) -> int:
        """Agents in the collected (training and test) instances: k, or reasoning_k with symmetry reasoning."""
        return self.reasoning_k if has_reasoning(config) else self.k

    def model(self, kind: str, config: str = CONFIGURATION) -> str:
        """The model (and merged set) name of kind 'ml-s', 'ml-o' or 'test': `<stem>-<kind>[-tcr|-tcrch]`."""
        if kind not in ("ml-s", "ml-o", "test"):
            raise InputError(f"unknown training set '{kind}': ml-s, ml-o or test")
        return f"{self.stem}-{kind}{suffix(config)}"

    def seeds(self, which: str) -> list[int]:
        return seeds(which)

    def map_file(self, root: os.PathLike | str | None = None) -> Path:
        """The map file under `root`; by default under the current directory if it holds it, else the package's
        (data_roots()). InputError when it is not there."""
        roots = [Path(root)] if root is not None else [Path.cwd(), *data_roots()]
        for r in roots:
            if (r / self.path).is_file():
                return r / self.path
        raise InputError(f"{self.path}: the {self.short} map is not under {' or '.join(str(r) for r in roots)} "
                         "(run from the repository root or pass its path)")

    def folder(self, which: str, data: os.PathLike | str = "data", config: str = CONFIGURATION,
               follow: bool = False) -> Path:
        """Where the collection of set `which` under `config` lives: `<data>/<short>-<which><suffix>`; `follow`: the
        one collected following a learned model (`<data>/<short>-<which><suffix>-follow`, DAgger's data)."""
        seeds(which)
        return Path(data) / f"{self.short}-{which}{suffix(config)}{FOLLOW_SUFFIX if follow else ''}"


# In the paper's order (Section 6): warehouse, room, maze, random, city, game.
# Scaled collection k (paper_k set): on this machine's 60 s, maze at the paper's k = 30 and lak503d at 100 are out of
# reach of every solver (0 of 8 each in 60 s), and a 60 s collection there records a handful of nodes per instance
# (maze 1,038, lak503d 243 nodes from 30 instances): models too thin to learn from, and learned where nothing is
# evaluated. Their collections use the top of the `main` preset's scaled grid instead (maze 20, lak503d 55), where
# CBSH2 solves about a third to a half of the instances in 60 s and O1 is still stopped by the cap on the hard ones.
MAPS: tuple[ProtocolMap, ...] = (
    ProtocolMap("warehouse", "maps/paper/31x79-w5.map", 30, 40, 54),
    ProtocolMap("room", "maps/movingai/room-32-32-4.map", 22, 26, 34),
    ProtocolMap("maze", "maps/movingai/maze-128-128-2.map", 20, 22, 30, paper_k=30),
    ProtocolMap("random", "maps/paper/random-20-20-25-v1.map", 18, 22, 29),
    ProtocolMap("city", "maps/movingai/Paris_1_256.map", 180, 220, 290),
    ProtocolMap("game", "maps/paper/lak503d.map", 55, 65, 65, paper_k=100),
)
SHORT_NAMES = tuple(m.short for m in MAPS)


def seeds(which: str) -> list[int]:
    if which not in SEEDS:
        raise InputError(f"unknown instance set '{which}': one of {', '.join(SEEDS)}")
    return list(SEEDS[which])


def get(name: str) -> ProtocolMap:
    """A protocol map by its short name (`random`) or its map stem (`random-20-20-25-v1`)."""
    for m in MAPS:
        if name in (m.short, m.stem):
            return m
    raise InputError(f"unknown protocol map '{name}': one of {', '.join(SHORT_NAMES)} "
                     f"(or {', '.join(m.stem for m in MAPS)})")


def others(name: str) -> list[ProtocolMap]:
    """The five maps ML-O of `name` is trained on."""
    me = get(name)
    return [m for m in MAPS if m != me]


def _check_disjoint() -> None:
    names = list(SEEDS)
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            common = set(SEEDS[a]) & set(SEEDS[b])
            if common:
                raise AssertionError(f"protocol seed sets {a} and {b} share seeds {sorted(common)[:5]}")


_check_disjoint()

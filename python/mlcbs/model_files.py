"""Model files of the linear conflict ranker: writing them with their provenance, reading and checking them,
and the models shipped inside the package.

A model file is JSON:

    {"schema_version": 2, "feature_names": [... 72 names ...], "weights": [... 72 numbers ...],
     "training": {...}, "metrics": {"train": {...}, "test": {...}}, "provenance": {...}}

`provenance` (optional: older files have none) says where the model came from: the maps, agents and seeds
of the training instances, the oracle followed and the collection limits, the label fraction, C, how nodes
were sampled, the package version, and the train and test sets (path, nodes, instances, metrics).

Files of feature schema 1 (the paper's 67 features, before symmetry reasoning) still load: their weights are
padded with zeros for the features schema 2 added (SCHEMA_FEATURES).

Shipped models live in the package (`mlcbs/shipped_models/<name>.json`), named `<map>-ml-s` (trained on the
map's own data, the paper's ML-S) and `<map>-ml-o` (trained on the five other maps, ML-O), where <map> is
the stem of the map file (`random-20-20-25-v1`, `31x79-w5`, ...). The executable finds the same files
(installed a second time under `<prefix>/share/mlcbs/models`, see `mlcbs --help`).

    mlcbs.models()                                # ['random-20-20-25-v1-ml-s', ...]
    w = mlcbs.load_model("random-20-20-25-v1-ml-s")  # or a path: "my/model.json", pathlib.Path(...)
    m = mlcbs.read_model("random-20-20-25-v1-ml-s")  # the whole file: m.weights, m.provenance, m.metrics

Names and paths: an os.PathLike is always a path; a str is a path when it contains a '/' or ends in
'.json', else the name of a shipped model (a file called like a model name is reached as './name').
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import re
from dataclasses import dataclass, field
from importlib import metadata, resources
from pathlib import Path
from typing import Any, Optional, Union

from mlcbs._core import FEATURE_SCHEMA_VERSION, feature_names, model_configuration
from mlcbs.files import InputError, parse_json, read_text, write_new

__all__ = ["DataSet", "Model", "Provenance", "is_model_name", "load_model", "model_path", "models", "package_version",
           "read_model", "save_model", "shipped_models_dir"]

ModelRef = Union[str, "os.PathLike[str]"]

# Features of each schema version. Schema 1 (the paper's 67) is a prefix of schema 2 (with the symmetry-reasoning
# features 68-72): a schema-1 model reads with zero weights for those, and then scores exactly as it did without
# reasoning (features.hpp).
SCHEMA_FEATURES = {1: 67, 2: 72}


def declared_version(pyproject: Path) -> str:
    """The version a pyproject.toml declares in its [project] table; "unknown" if it cannot be read or has none."""
    try:
        text = pyproject.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        return "unknown"
    project = re.search(r"^\[project\][ \t]*$(.*?)(?=^\[|\Z)", text, re.M | re.S)
    version = project and re.search(r'^version\s*=\s*"([^"]+)"', project.group(1), re.M)
    return version.group(1) if version else "unknown"


def package_version() -> str:
    """The installed distribution's version; running from a source tree without one, the version its
    pyproject.toml declares (run records and model files carry it, so a checkout's runs match an install's)."""
    try:
        return metadata.version("mlcbs")
    except metadata.PackageNotFoundError:
        return declared_version(Path(__file__).resolve().parents[2] / "pyproject.toml")


@dataclass
class DataSet:
    """An SVMrank data set a model was trained or tested on, and the model's metrics on it."""
    path: str
    nodes: Optional[int] = None        # queries (CT nodes) in the file
    instances: Optional[int] = None    # distinct instances they come from (from the sidecar CSV), if known
    metrics: Optional[dict] = None     # queries, swapped_pairs, top_pick_accuracy (ranker.metrics)


@dataclass
class Provenance:
    """Where a model came from. Fields that are not known are None; `extra` keeps keys of newer files."""
    maps: Optional[list] = None            # map names of the training instances
    k: Any = None                          # agents per instance: an int, or {map: k} for several maps
    seeds: Any = None                      # instance seeds: a list, or {map: [seeds]}
    oracle: Optional[str] = None           # the selector followed while collecting (o1, o1o2, ...)
    followed: Optional[list] = None        # models also followed while collecting (DAgger), labelled by the oracle
    time_limit_s: Optional[float] = None   # collection time limit per instance
    clock: Optional[str] = None            # the time limit's clock, wall or cpu (None: not recorded; wall)
    node_limit: Optional[int] = None       # collection CT-node cap per instance (None: none)
    label_fraction: Optional[float] = None
    label_ties: Optional[str] = None       # equal O1 scores for the labels: "equal" (the paper's) or ranked by "o0"
                                           # (mlcbs.learning.ranker.relabel); None: not recorded, the paper's
    C: Optional[float] = None              # SVMrank's C
    sampling: Optional[dict] = None        # how training nodes were drawn: max_nodes, per_map, seed, pairs_per_query
    reasoning: Optional[dict] = None       # the symmetry reasoning the collection's search used ({"target": True,
                                           # ...}; None: none), which the model is for
    train: Optional[DataSet] = None
    test: Optional[DataSet] = None
    package_version: Optional[str] = field(default_factory=package_version)
    extra: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        """The JSON object a model file holds: the fields, then what it had that this version does not know."""
        d = dataclasses.asdict(self)
        extra = d.pop("extra")
        return {**extra, **d}

    @classmethod
    def from_dict(cls, d: dict, path: str = "") -> "Provenance":
        """A model file's provenance object, read strictly (InputError naming `path`); unknown keys are kept."""
        if not isinstance(d, dict):
            raise InputError(f"{path}: provenance is not an object")
        known = {f.name for f in dataclasses.fields(cls)} - {"extra"}
        values = {k: v for k, v in d.items() if k in known}
        for key in ("train", "test"):
            if isinstance(values.get(key), dict):
                ds = values[key]
                names = {f.name for f in dataclasses.fields(DataSet)}
                if "path" not in ds:
                    raise InputError(f"{path}: provenance.{key} has no path")
                values[key] = DataSet(**{k: v for k, v in ds.items() if k in names})
            elif values.get(key) is not None:
                raise InputError(f"{path}: provenance.{key} is not an object")
        values.setdefault("package_version", None)  # unknown, not this build's
        return cls(**values, extra={k: v for k, v in d.items() if k not in known})


@dataclass
class Model:
    """A model file as read: its weights (checked against its feature schema, one per feature of this build) and what
    it records."""
    name: str                  # the shipped name, or the file's stem
    path: str
    weights: list              # a schema-1 file's 67 followed by zeros
    training: dict
    metrics: dict
    provenance: Optional[Provenance]
    schema_version: int = FEATURE_SCHEMA_VERSION  # of the file
    configuration: str = "CBSH2-WDG"  # the named configuration it was trained for (model_binding.hpp), which it runs
                                       # under unless a run asks for another


def shipped_models_dir() -> Path:
    """The package folder of the shipped models (MLCBS_MODELS_DIR, when set, replaces it, as for the executable)."""
    override = os.environ.get("MLCBS_MODELS_DIR")
    if override:
        return Path(override)
    return Path(str(resources.files("mlcbs").joinpath("shipped_models")))  # also in an editable install


def models() -> list:
    """The names of the shipped models, sorted."""
    folder = shipped_models_dir()
    if not folder.is_dir():
        return []
    return sorted(p.stem for p in folder.glob("*.json") if p.is_file())


def is_model_name(ref: ModelRef) -> bool:
    """A str without '/' that does not end in '.json' names a shipped model; anything else is a path."""
    return isinstance(ref, str) and "/" not in ref and not ref.endswith(".json")


def model_path(ref: ModelRef) -> Path:
    """The file of a model given by shipped name or path; InputError for an unknown name."""
    if isinstance(ref, bytes):
        ref = os.fsdecode(ref)
    if not is_model_name(ref):
        return Path(os.fspath(ref))
    path = shipped_models_dir() / f"{ref}.json"
    if not path.is_file():
        shipped = ", ".join(models()) or "none"
        raise InputError(f"{ref}: no shipped model of that name in {shipped_models_dir()} (shipped: {shipped}; "
                         f"a model file is given by a path with a '/' or ending in .json)")
    return path


def read_model(ref: ModelRef) -> Model:
    """The whole model file, checked: InputError naming the file for bad JSON or text that is not UTF-8, another
    feature schema or feature names, a wrong number of weights, weights that are not finite numbers."""
    path = model_path(ref)
    shown = os.fsdecode(path)
    text = read_text(path, max_bytes=64 << 20)
    model = parse_json(text, shown, what="a model file")
    if not isinstance(model, dict):
        raise InputError(f"{shown}: not a model file (not a JSON object)")
    missing = [k for k in ("schema_version", "feature_names", "weights") if k not in model]
    if missing:
        raise InputError(f"{shown}: not a model file (no {', '.join(missing)})")
    version, names, weights = model["schema_version"], model["feature_names"], model["weights"]
    count = SCHEMA_FEATURES.get(version) if isinstance(version, int) and not isinstance(version, bool) else None
    if count is None or names != feature_names()[:count]:
        raise InputError(f"{shown}: made for feature schema {version!r}, this build uses "
                         f"{FEATURE_SCHEMA_VERSION} (features differ)")
    if not isinstance(weights, list) or len(weights) != len(names):
        raise InputError(f"{shown}: {len(weights) if isinstance(weights, list) else 'no list of'} weights for "
                         f"{len(names)} features")
    bad = [i + 1 for i, v in enumerate(weights)
           if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v)]
    if bad:
        raise InputError(f"{shown}: weights {bad[:5]} are not finite numbers")
    provenance = model.get("provenance")
    for key in ("training", "metrics"):
        if not isinstance(model.get(key, {}), dict):
            raise InputError(f"{shown}: {key} is not an object")
    padded = [float(v) for v in weights] + [0.0] * (len(feature_names()) - count)
    trained_for = model_configuration(text, shown)
    return Model(name=ref if is_model_name(ref) else path.stem, path=shown, weights=padded,
                 training=model.get("training", {}), metrics=model.get("metrics", {}),
                 provenance=None if provenance is None else Provenance.from_dict(provenance, shown),
                 schema_version=version, configuration=trained_for)


def load_model(ref: ModelRef) -> list:
    """The weights of a model (shipped name or file path), for solve(..., selector='linear', linear_weights=...)."""
    return read_model(ref).weights


def save_model(path: os.PathLike, weights, settings: Optional[dict] = None, metrics_by_set: Optional[dict] = None,
               *, provenance: Union[Provenance, dict, None] = None, configuration: Optional[str] = None) -> None:
    """Writes a new model file (never over an existing one). `provenance` (a Provenance, or a dict of its fields)
    says where the model came from; it is checked by reading it back as a Provenance. `configuration` names the
    configuration the model was trained for (without it, the one its provenance's reasoning names: CBSH2-WDG with
    that reasoning)."""
    path = Path(path)
    if path.exists():
        raise ValueError(f"{path}: already exists; refusing to overwrite it")
    weights = [float(v) for v in weights]
    if len(weights) != len(feature_names()) or not all(math.isfinite(v) for v in weights):
        raise ValueError(f"{path}: need {len(feature_names())} finite weights, got {len(weights)}")
    model = {"schema_version": FEATURE_SCHEMA_VERSION, "feature_names": feature_names(), "weights": weights,
             "training": settings or {}, "metrics": metrics_by_set or {}}
    if provenance is not None:
        if isinstance(provenance, dict):
            provenance = Provenance.from_dict(provenance, str(path))
        model["provenance"] = provenance.to_dict()
    if configuration is not None:
        model["configuration"] = configuration
    text = json.dumps(model, indent=1)  # a NaN metric (no query with pairs) is written as NaN, as json does
    write_new(path, text + "\n")

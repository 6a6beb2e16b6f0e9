"""The engine's layers as the build declares them: every `#include` of a layer reaches only itself and the layers
it links (cpp/CMakeLists.txt's `mlcbs_layer` lines, transitively), so that, for example, the search never includes
learning. The front ends (cpp/cli, cpp/bindings) may include any layer."""
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CPP = ROOT / "cpp"
FRONT_ENDS = {"cli", "bindings"}


def declared_layers() -> dict[str, set[str]]:
    """Each layer's direct dependencies, from cpp/CMakeLists.txt."""
    text = (ROOT / "cpp" / "CMakeLists.txt").read_text()
    layers = {}
    for name, deps in re.findall(r"^mlcbs_layer\((\w+)((?:\s+[\w:]+)*)\)", text, re.M):
        layers[name] = {d.removeprefix("mlcbs_") for d in deps.split() if d.startswith("mlcbs_")}
    return layers


def reachable(layers: dict[str, set[str]], start: str) -> set[str]:
    seen, todo = {start}, [start]
    while todo:
        for dep in layers[todo.pop()]:
            if dep not in seen:
                seen.add(dep)
                todo.append(dep)
    return seen


def includes(path: Path) -> list[str]:
    return re.findall(r'^#include "([^"]+)"', path.read_text(), re.M)


def test_every_folder_of_cpp_is_a_declared_layer_or_a_front_end():
    layers = declared_layers()
    assert {"core", "search", "learning", "solver"} <= set(layers)
    folders = {p.name for p in CPP.iterdir() if p.is_dir()}
    assert folders == set(layers) | FRONT_ENDS
    for name, deps in layers.items():
        assert deps <= set(layers), f"{name} links an undeclared layer"


def test_the_layers_form_no_cycle():
    layers = declared_layers()
    for name in layers:
        for dep in layers[name]:
            assert name not in reachable(layers, dep), f"{name} and {dep} depend on each other"


def test_each_layer_includes_only_the_layers_it_links():
    layers = declared_layers()
    problems = []
    for name in layers:
        allowed = reachable(layers, name)
        for source in sorted((CPP / name).glob("*.?pp")):
            for included in includes(source):
                layer = included.split("/")[0]
                if "/" not in included or layer not in layers:
                    problems.append(f"{source.relative_to(ROOT)}: includes {included}, not a layer's header")
                elif layer not in allowed:
                    problems.append(f"{source.relative_to(ROOT)}: includes {included}, but {name} does not link {layer}")
    assert not problems, "\n".join(problems)


def test_the_search_does_not_reach_learning():
    layers = declared_layers()
    assert "learning" not in reachable(layers, "search")
    assert "learning" in reachable(layers, "solver")


def test_every_included_header_exists():
    missing = [f"{s.relative_to(ROOT)}: {i}" for s in CPP.glob("*/*.?pp") for i in includes(s)
               if "/" in i and not (CPP / i).is_file()]
    assert not missing, missing


# Python: the package's top-level modules, then mlcbs.learning, then mlcbs.experiments; the developer benchmarks
# (benchmarks/, not installed) may use all three, the package never imports them. Function-level imports count.
PYTHON_LAYERS = ["mlcbs", "mlcbs.learning", "mlcbs.experiments"]


def python_modules() -> dict[str, Path]:
    modules = {}
    for path in sorted((ROOT / "python" / "mlcbs").rglob("*.py")):
        parts = list(path.relative_to(ROOT / "python").with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        modules[".".join(parts)] = path
    return modules


def imported_modules(path: Path, known: set[str]) -> set[str]:
    """The package's modules `path` imports, anywhere in it."""
    import ast
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        names = []
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names = [node.module] + [f"{node.module}.{a.name}" for a in node.names]
        for name in names:
            while name and name not in known:
                name = name.rpartition(".")[0]
            if name and name != "mlcbs":
                found.add(name)
    return found


def layer_of_module(module: str) -> int:
    return max(i for i, layer in enumerate(PYTHON_LAYERS) if module == layer or module.startswith(layer + "."))


def test_python_imports_go_only_downwards_and_never_into_the_benchmarks():
    modules = python_modules()
    problems = []
    for module, path in modules.items():
        text = path.read_text()
        if "import benchmarks" in text or "from benchmarks" in text:
            problems.append(f"{module} imports the benchmarks")
        for imported in imported_modules(path, set(modules)):
            if layer_of_module(imported) > layer_of_module(module):
                problems.append(f"{module} imports {imported}, a layer above it")
    assert not problems, "\n".join(problems)


def test_python_modules_import_no_cycle():
    modules = python_modules()
    graph = {m: imported_modules(p, set(modules)) - {m} for m, p in modules.items()}
    state: dict[str, int] = {}

    def visit(m, trail):
        state[m] = 1
        for n in graph[m]:
            if state.get(n) == 1:
                raise AssertionError("import cycle: " + " -> ".join(trail[trail.index(n):] + [n]))
            if n not in state:
                visit(n, trail + [n])
        state[m] = 2

    for m in graph:
        if m not in state:
            visit(m, [m])

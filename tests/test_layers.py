"""The import picture reads top-down: no module imports from a layer above its own.

Layers, top to bottom: cli, output, design, data, kinematics, model. Only the command line imports
click; only ``output/render.py`` and the command line import rich. Inside ``model/`` the modules
have an order too (:data:`MODEL_ORDER`): each imports only modules before it, so the value
objects (``loop``) import nothing that consumes them. ``data/`` depends on ``model/`` only.
"""

import ast
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1] / "overcon_cli"
LAYERS = ["model", "kinematics", "data", "design", "output", "cli"]
MODEL_ORDER = [
    "text",
    "errors",
    "html",
    "types",
    "loop",
    "notation",
    "conditions",
    "chain",
    "mobility",
    "rrrs",
]


def _imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module:
            out.add(node.module)
    return out


def _layer(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[0] == "overcon_cli" and parts[1] in LAYERS else None


MODULES = sorted(p for p in PKG.rglob("*.py") if p.parent != PKG)


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(PKG)))
def test_no_import_from_a_higher_layer(path):
    own = path.relative_to(PKG).parts[0]
    for mod in _imports(path):
        other = _layer(mod)
        if other is not None:
            assert LAYERS.index(other) <= LAYERS.index(own), f"{path.name} ({own}) imports {mod}"


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(PKG)))
def test_terminal_libraries_only_at_the_top(path):
    rel = path.relative_to(PKG)
    mods = {m.split(".")[0] for m in _imports(path)}
    if "click" in mods:
        assert rel.parts[0] == "cli", rel
    if "rich" in mods:
        assert rel.parts[0] == "cli" or rel.as_posix() == "output/render.py", rel


def test_model_reads_no_files():
    for path in (PKG / "model").rglob("*.py"):
        mods = {m.split(".")[0] for m in _imports(path)}
        assert not mods & {"yaml", "click", "rich", "json", "pathlib"}, path.name


# inside kinematics/rrrs/, bottom to top: a module imports only modules before it
RRRS_ORDER = [
    "params",
    "intrinsic",
    "algebra",
    "arcs",
    "chain",
    "gap",
    "result",
    "branches",
    "assemblies",
    "verdict",
    "closure",
    "families",
    "walk",
]
RRRS = PKG / "kinematics" / "rrrs"


def test_rrrs_modules_are_all_in_the_order():
    assert sorted(p.stem for p in RRRS.glob("*.py") if p.stem != "__init__") == sorted(RRRS_ORDER)


@pytest.mark.parametrize("name", RRRS_ORDER)
def test_rrrs_imports_only_modules_below(name):
    prefix = "overcon_cli.kinematics.rrrs."
    for mod in _imports(RRRS / f"{name}.py"):
        if mod.startswith(prefix):
            other = mod[len(prefix) :].split(".")[0]
            assert RRRS_ORDER.index(other) < RRRS_ORDER.index(name), f"rrrs/{name} imports {other}"
        if mod == "overcon_cli.kinematics.rrrs":
            raise AssertionError(f"rrrs/{name} imports the package itself")


def test_numeric_builds_only_on_se3():
    mods = {m for m in _imports(PKG / "kinematics" / "numeric.py") if m.startswith("overcon_cli.")}
    assert mods <= {"overcon_cli.kinematics.se3"}, mods
    mods = {m for m in _imports(PKG / "kinematics" / "precise.py") if m.startswith("overcon_cli.")}
    assert mods <= {"overcon_cli.kinematics.numeric"}, mods


def _model_modules(path: Path) -> set[str]:
    return {m.split(".")[2] for m in _imports(path) if m.startswith("overcon_cli.model.")}


def test_every_model_module_has_a_place_in_the_order():
    assert sorted(p.stem for p in (PKG / "model").glob("*.py") if p.stem != "__init__") == sorted(MODEL_ORDER)


@pytest.mark.parametrize("name", MODEL_ORDER)
def test_a_model_module_imports_only_earlier_ones(name):
    earlier = set(MODEL_ORDER[: MODEL_ORDER.index(name)])
    later = _model_modules(PKG / "model" / f"{name}.py") - earlier
    assert not later, f"model/{name}.py imports {sorted(later)}, which come after it in {MODEL_ORDER}"


@pytest.mark.parametrize("path", sorted((PKG / "data").rglob("*.py")), ids=lambda p: p.name)
def test_data_depends_on_model_only(path):
    for mod in _imports(path):
        assert _layer(mod) in (None, "model", "data"), f"data/{path.name} imports {mod}"

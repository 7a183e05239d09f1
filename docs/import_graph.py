"""Draw the import structure of the package (docs/imports.png): layers top-down, arrows down.

Run: python docs/import_graph.py   (needs matplotlib)
"""

from __future__ import annotations

import ast
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

PKG = Path(__file__).resolve().parents[1] / "overcon_cli"
LAYERS = ["api", "cli", "output", "design", "data", "kinematics", "model"]
PER_ROW = 11  # modules per row of a layer (a layer with more takes several rows)
WIDTH = 30.0


def _layer(rel: Path) -> str:
    return "api" if len(rel.parts) == 1 else rel.parts[0]


def modules() -> dict[str, set[str]]:
    """Every module (``layer.sub.name``, the public API as ``api.api``) and the modules it imports."""
    names: dict[Path, str] = {}
    for path in sorted(PKG.rglob("*.py")):
        rel = path.relative_to(PKG)
        if rel.name == "__init__.py" or rel.name == "__main__.py" or _layer(rel) not in LAYERS:
            continue
        names[path] = "api.api" if len(rel.parts) == 1 else ".".join(rel.with_suffix("").parts)
    known = set(names.values())
    out: dict[str, set[str]] = {}
    for path, name in names.items():
        deps = set()
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            mod = node.module if isinstance(node, ast.ImportFrom) else None
            if mod and mod.startswith("overcon_cli."):
                dotted = mod.removeprefix("overcon_cli.")
                if dotted in known:
                    deps.add(dotted)
        out[name] = deps - {name}
    return out


def _positions(mods: dict[str, set[str]]) -> tuple[dict[str, tuple[float, float]], dict[str, float]]:
    pos, layer_y, y = {}, {}, 0.0
    for layer in LAYERS:
        row = sorted(m for m in mods if m.split(".")[0] == layer)
        layer_y[layer] = y
        for start in range(0, len(row), PER_ROW):
            chunk = row[start : start + PER_ROW]
            step = WIDTH / PER_ROW
            for k, m in enumerate(chunk):
                pos[m] = ((k - (len(chunk) - 1) / 2) * step, y)
            y -= 0.9
        y -= 0.5
    return pos, layer_y


def _label(m: str) -> str:
    return m.split(".", 1)[1].replace(".", "/") if not m.startswith("api.") else "overcon_cli (API)"


def main() -> None:
    mods = modules()
    pos, layer_y = _positions(mods)
    fig, ax = plt.subplots(figsize=(17, 13))
    for m, deps in mods.items():
        for d in deps:
            (x0, y0), (x1, y1) = pos[m], pos[d]
            same = m.split(".")[0] == d.split(".")[0]
            up = LAYERS.index(d.split(".")[0]) < LAYERS.index(m.split(".")[0])
            color = "red" if up else "#4a6fa5" if same else "0.7"
            ax.annotate(
                "",
                xy=(x1, y1 + 0.12),
                xytext=(x0, y0 - 0.12),
                arrowprops={"arrowstyle": "->", "color": color, "lw": 0.5, "alpha": 0.7},
            )
    for layer, y in layer_y.items():
        ax.text(-WIDTH / 2 - 3.2, y, layer, fontsize=13, weight="bold", va="center")
    for m, (x, y) in pos.items():
        ax.text(
            x,
            y,
            _label(m),
            ha="center",
            va="center",
            fontsize=7,
            bbox={"boxstyle": "round", "fc": "#eef3fb", "ec": "#4a6fa5"},
        )
    ax.set_xlim(-WIDTH / 2 - 3.5, WIDTH / 2 + 1.5)
    ax.set_ylim(min(y for _, y in pos.values()) - 0.6, 0.6)
    ax.axis("off")
    ax.set_title(
        "overcon_cli: modules by layer. Grey: imports of a lower layer (an upward one would be red);"
        " blue: imports within a layer"
    )
    fig.tight_layout()
    out = Path(__file__).with_name("imports.png")
    fig.savefig(out, dpi=90)
    from PIL import Image  # a 64-colour palette keeps the picture small

    Image.open(out).convert("RGB").quantize(64).save(out, optimize=True)


if __name__ == "__main__":
    main()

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
LAYERS = ["cli", "output", "design", "data", "kinematics", "model"]


def modules() -> dict[str, set[str]]:
    out: dict[str, set[str]] = {}
    for path in sorted(PKG.rglob("*.py")):
        rel = path.relative_to(PKG)
        if rel.parts[0] not in LAYERS or rel.name == "__init__.py":
            continue
        name = f"{rel.parts[0]}.{rel.stem}"
        deps = set()
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            mod = node.module if isinstance(node, ast.ImportFrom) else None
            if mod and mod.startswith("overcon_cli.") and len(mod.split(".")) >= 3:
                deps.add(".".join(mod.split(".")[1:3]))
        out[name] = deps - {name}
    return out


def main() -> None:
    mods = modules()
    pos = {}
    for li, layer in enumerate(LAYERS):
        row = sorted(m for m in mods if m.startswith(layer + "."))
        for k, m in enumerate(row):
            pos[m] = ((k - (len(row) - 1) / 2) * 2.3, -li * 1.6)
    fig, ax = plt.subplots(figsize=(15, 9))
    for m, deps in mods.items():
        for d in deps:
            if d not in pos:
                continue
            (x0, y0), (x1, y1) = pos[m], pos[d]
            if y0 == y1:  # within a layer: an arc above the row
                ax.annotate(
                    "",
                    xy=(x1, y1 + 0.16),
                    xytext=(x0, y0 + 0.16),
                    arrowprops={
                        "arrowstyle": "->",
                        "color": "#4a6fa5",
                        "lw": 0.7,
                        "connectionstyle": "arc3,rad=-0.35",
                    },
                )
                continue
            up = y1 > y0
            ax.annotate(
                "",
                xy=(x1, y1 + 0.18),
                xytext=(x0, y0 - 0.18),
                arrowprops={"arrowstyle": "->", "color": "red" if up else "0.65", "lw": 0.6},
            )
    for li, layer in enumerate(LAYERS):
        ax.text(-15.5, -li * 1.6, layer, fontsize=13, weight="bold", va="center")
    for m, (x, y) in pos.items():
        ax.text(
            x,
            y,
            m.split(".")[1],
            ha="center",
            va="center",
            fontsize=8.5,
            bbox={"boxstyle": "round", "fc": "#eef3fb", "ec": "#4a6fa5"},
        )
    ax.set_xlim(-16, 15)
    ax.set_ylim(-len(LAYERS) * 1.6 + 0.9, 0.9)
    ax.axis("off")
    ax.set_title(
        "overcon_cli: modules by layer. Grey: imports of a lower layer (an upward one would be red);"
        " blue arcs: imports within a layer"
    )
    fig.tight_layout()
    fig.savefig(Path(__file__).with_name("imports.png"), dpi=110)


if __name__ == "__main__":
    main()

"""Regenerate the pictures under docs/pictures/ with the overcon commands themselves.

    python docs/make_pictures.py

Every picture is written by the command line (``python -m overcon_cli ...``), so what the
README shows is what a user gets. The animation itself goes to a temporary directory; only its
first frame (``--still``) is kept. Needs the ``plot`` extra (matplotlib, pillow).

``docs/pictures/pictures.json`` records, for every picture, its SHA-256 and for the RRRS plot its
structure (figure size, titles and every text drawn: the title says where the linkage closes).
``tests/output/test_readme_pictures.py`` recomputes the structure with the current code and checks
both, so a picture left stale by a change of the code fails the suite (a structural comparison
that holds across matplotlib versions and fonts, not pixels).
"""

from __future__ import annotations

import hashlib
import json
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "pictures"
MANIFEST = OUT / "pictures.json"
RRRS_PLOT = ["check-rrrs", "examples/mobile.yaml", "-q", "--plot"]
"""The command of ``rrrs_plot.png`` (the output path follows)."""


def rrrs_plot_structure() -> dict[str, Any]:
    """Figure size, axes titles and every text of the RRRS plot, as the current code draws it."""
    import matplotlib

    matplotlib.use("Agg")
    from click.testing import CliRunner
    from matplotlib.figure import Figure

    from overcon_cli.cli import cli

    seen: list[dict[str, Any]] = []
    save = Figure.savefig

    def capture(fig: Figure, *args: Any, **kw: Any) -> None:
        # titles, axis labels and legend entries (tick labels follow the data's rounding: left out)
        texts = [fig.get_suptitle()]
        for ax in fig.axes:
            texts += [ax.get_title(), ax.get_xlabel(), ax.get_ylabel()]
            legend = ax.get_legend()
            texts += [t.get_text() for t in legend.get_texts()] if legend else []
        size = [round(float(x), 3) for x in fig.get_size_inches()]
        seen.append({"size_in": size, "axes": len(fig.axes), "texts": [t for t in texts if t]})
        save(fig, *args, **kw)

    Figure.savefig = capture  # type: ignore[method-assign]
    try:
        with tempfile.TemporaryDirectory() as tmp:
            res = CliRunner().invoke(cli, [*RRRS_PLOT, str(Path(tmp) / "p.png")], catch_exceptions=False)
    finally:
        Figure.savefig = save  # type: ignore[method-assign]
    if res.exit_code != 0 or len(seen) != 1:
        raise RuntimeError(f"the RRRS plot was not drawn once: {res.output}")
    return seen[0]


def sha256(path: Path) -> str:
    """Hex SHA-256 of a file."""
    return hashlib.sha256(path.read_bytes()).hexdigest()


def overcon(*args: str) -> None:
    """Run one overcon command from the repository root; stop on failure."""
    cmd = [sys.executable, "-m", "overcon_cli", *args]
    sys.stderr.write("$ overcon " + " ".join(args) + "\n")
    subprocess.run(cmd, cwd=ROOT, check=True)


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    rel = OUT.relative_to(ROOT)
    # a drawn architecture: group 2, M = 4, grounded where the end effector has all 4 DoF
    overcon("draw", "sg2-M4-P4S5-e1", "--ground", "6", "-o", str(rel / "arch_sg2-M4.png"))
    # one frame of the animation of the same bonding's certified witness geometry
    with tempfile.TemporaryDirectory() as tmp:
        overcon(
            "animate",
            "sg2-M4-P4S5-e1",
            "--ground",
            "6",
            "--frames",
            "4",
            "-o",
            str(Path(tmp) / "motion.gif"),
            "--still",
            str(rel / "motion_frame.png"),
        )
    # the closure plot of the README's mobile RRRS example
    overcon(*RRRS_PLOT, str(rel / "rrrs_plot.png"))
    # the sweep map of the README: where the input hinge of Bennett's spherical hybrid turns fully
    with tempfile.TemporaryDirectory() as tmp:
        grid = ["--vary", "alpha24=0:180:61", "--vary", "alpha46=0:180:61"]
        png = str(rel / "sweep_bennett_spherical.png")
        overcon("sweep", "bennett-spherical", *grid, "-q", "-o", str(Path(tmp) / "d"), "--plot", png)
    manifest = {p.name: {"sha256": sha256(p)} for p in sorted(OUT.glob("*.png"))}
    manifest["rrrs_plot.png"]["structure"] = rrrs_plot_structure()
    MANIFEST.write_text(json.dumps(manifest, indent=2, ensure_ascii=False) + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()

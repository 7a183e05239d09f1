"""Regenerate the pictures under docs/pictures/ with the overcon commands themselves.

    python docs/make_pictures.py

Every picture is written by the command line (``python -m overcon_cli ...``), so what the
README shows is what a user gets. The animation itself goes to a temporary directory; only its
first frame (``--still``) is kept. Needs the ``plot`` extra (matplotlib, pillow).
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "pictures"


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
    overcon("check-rrrs", "examples/mobile.yaml", "-q", "--plot", str(rel / "rrrs_plot.png"))
    # the sweep map of the README: where the input hinge of Bennett's spherical hybrid turns fully
    with tempfile.TemporaryDirectory() as tmp:
        grid = ["--vary", "alpha24=0:180:61", "--vary", "alpha46=0:180:61"]
        png = str(rel / "sweep_bennett_spherical.png")
        overcon("sweep", "bennett-spherical", *grid, "-q", "-o", str(Path(tmp) / "d"), "--plot", png)


if __name__ == "__main__":
    main()

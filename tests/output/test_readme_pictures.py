"""The README's pictures are current: each PNG is the one docs/make_pictures.py recorded, and the
RRRS plot's structure (size, titles, legend: the title says where it closes) is what the current
code draws. A stale picture (the code changed, the picture was not remade) fails here."""

import hashlib
import importlib.util
import json
from pathlib import Path

import pytest

pytest.importorskip("matplotlib")

ROOT = Path(__file__).resolve().parents[2]
PICTURES = ROOT / "docs" / "pictures"


def _make_pictures():
    spec = importlib.util.spec_from_file_location("make_pictures", ROOT / "docs" / "make_pictures.py")
    assert spec and spec.loader
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_every_readme_picture_is_the_one_recorded_with_it():
    manifest = json.loads((PICTURES / "pictures.json").read_text(encoding="utf-8"))
    assert set(manifest) == {p.name for p in PICTURES.glob("*.png")}
    for name, rec in manifest.items():
        assert hashlib.sha256((PICTURES / name).read_bytes()).hexdigest() == rec["sha256"], name


@pytest.mark.slow
def test_the_rrrs_plot_is_what_the_current_code_draws():
    manifest = json.loads((PICTURES / "pictures.json").read_text(encoding="utf-8"))
    now = _make_pictures().rrrs_plot_structure()
    assert now == manifest["rrrs_plot.png"]["structure"], "run python docs/make_pictures.py"
    assert now["texts"][0].startswith("RRRS loop closure — examples/mobile.yaml: mobile")

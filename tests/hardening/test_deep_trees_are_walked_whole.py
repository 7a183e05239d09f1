"""``check-rrrs -r`` walks a directory tree of any depth whole, in the order ``os.walk`` gives
with sorted names (issue 20, case 12: a tree 988 levels deep exited 3 after 987 records, as the
recursive ``os.walk`` met Python's recursion limit)."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from overcon_cli.cli import cli
from overcon_cli.design.rrrs_batch import expand_inputs
from tests.conftest import examples
from tests.hardening.fuzz_support import good_documents

DEPTH = 1200  # beyond the recursion limit (1000), within PATH_MAX for one-letter names
WITH_FILES = (0, 600, DEPTH - 1)


def _deep_tree(root: Path) -> list[str]:
    """``root`` holding ``DEPTH`` nested directories ``d``, a params file at the levels of
    :data:`WITH_FILES`; built through directory descriptors (``os.makedirs`` recurses too)."""
    good = good_documents()[0][0].encode()
    root.mkdir()
    fd = os.open(root, os.O_RDONLY)
    paths, here = [], root
    try:
        for level in range(DEPTH):
            if level in WITH_FILES:
                with open(os.open("p.yaml", os.O_WRONLY | os.O_CREAT, 0o644, dir_fd=fd), "wb") as fh:
                    fh.write(good)
                paths.append(str(here / "p.yaml"))
            os.mkdir("d", dir_fd=fd)
            nxt = os.open("d", os.O_RDONLY, dir_fd=fd)
            os.close(fd)
            fd, here = nxt, here / "d"
    finally:
        os.close(fd)
    return paths


def _remove_deep(root: Path) -> None:
    """Remove the tree (``shutil.rmtree``, and so the clean-up of pytest's temporary directories,
    recurses): with ``rm -rf``, which walks without recursion, else level by level, moving the
    level below up."""
    if shutil.which("rm") and subprocess.run(["rm", "-rf", str(root)], check=False).returncode == 0:
        return
    top = root / "d"
    while top.is_dir():
        if (top / "d").is_dir():
            os.rename(top / "d", root / "up")
        for f in top.iterdir():
            f.unlink()
        top.rmdir()
        if (root / "up").is_dir():
            os.rename(root / "up", top)
    for f in root.iterdir():
        f.unlink()
    root.rmdir()


@pytest.fixture(scope="module")
def deep(tmp_path_factory):
    root = tmp_path_factory.mktemp("deep-tree")
    paths = _deep_tree(root / "deep")
    yield root, paths
    _remove_deep(root / "deep")


def test_a_tree_deeper_than_the_recursion_limit_is_walked_whole(deep):
    root, paths = deep
    assert sys.getrecursionlimit() < DEPTH
    assert list(expand_inputs([str(root / "deep")], recursive=True)) == [(p, None) for p in paths]


def test_check_rrrs_checks_every_file_of_a_deep_tree(runner, monkeypatch, deep):
    tmp_path, paths = deep
    monkeypatch.chdir(tmp_path)
    res = runner.invoke(cli, ["--format", "json", "check-rrrs", "--samples", "360", "-r", "deep"])
    assert res.exit_code == 0, res.stderr[-300:]
    recs = json.loads(res.stdout)
    assert [r["file"] for r in recs] == [os.path.relpath(p, tmp_path) for p in paths]
    assert all(r["verdict"] == "mobile" for r in recs)


_TREE = st.recursive(
    st.sampled_from(["file.yaml", "file.yml", "other.txt"]),
    lambda sub: st.dictionaries(st.sampled_from(["a", "b", "B", "c.yaml", "z", "_"]), sub, max_size=4),
    max_leaves=12,
)


def _build(root: Path, tree: object) -> None:
    if isinstance(tree, dict):
        root.mkdir()
        for name, sub in tree.items():
            _build(root / name, sub)
    else:
        root.write_text(str(tree))


def _reference(top: str) -> list[str]:
    """What the recursive ``os.walk`` gave (shallow trees only)."""
    out = []
    for root, dirs, files in os.walk(top, followlinks=False):
        dirs.sort()
        out += [str(Path(root) / n) for n in sorted(files) if n.endswith((".yaml", ".yml"))]
    return out


@settings(max_examples=examples(40))
@given(tree=st.dictionaries(st.sampled_from(["a", "b", "x.yaml"]), _TREE, min_size=1, max_size=4))
def test_the_walk_gives_the_files_of_os_walk_in_its_order(tmp_path_factory, tree):
    root = tmp_path_factory.mktemp("tree") / "t"
    _build(root, tree)
    (root / "link").symlink_to(root, target_is_directory=True)  # never followed
    got = [p for p, problem in expand_inputs([str(root)], recursive=True) if problem is None]
    assert got == _reference(str(root))

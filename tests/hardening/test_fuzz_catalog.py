"""Fuzz: mutated copies of the packaged catalog (the ``catalog_copy`` pattern of tests/conftest.py).

Every hostile mutation (formulas that cannot be evaluated, ``9**9**9``, a 100 000-term formula,
``blocks: [[S], S]``, counts as strings, an alias bomb, a new block kind, duplicate keys,
cross-kind references, ...) must make ``overcon --catalog COPY catalog validate`` and
``enumerate --mobility 2`` exit 2 with one line and no traceback, each within a small memory
budget (:data:`PEAK_BYTES`, measured by ``tracemalloc``: work bounded without a clock, so a loaded
machine cannot fail it; the speed of these refusals is measured in ``benchmarks/``); hypothesis
then writes random formulas and random field values, which may be valid or not but never cost
more than one clean line.
"""

from __future__ import annotations

import re
import tempfile
import tracemalloc
from collections.abc import Callable
from pathlib import Path

import pytest
from click.testing import CliRunner
from hypothesis import given
from hypothesis import strategies as st

from overcon_cli.cli import cli
from overcon_cli.data.catalog import FILES, default_root
from tests.hardening.fuzz_support import (
    CONTROL,
    FUZZ,
    HANG_GUARD_S,
    good_documents,
    overcon_argv,
    run_watched,
)

COMMANDS = (["catalog", "validate"], ["enumerate", "--mobility", "2"])
PEAK_BYTES = 64 << 20
"""Largest allocation (bytes) one command may make on a hostile catalog (a pristine one: ~2 MB)."""


def copy_catalog(dst: Path) -> Path:
    """A writable copy of the packaged catalog (as the ``catalog_copy`` fixture makes)."""
    root = default_root()
    dst.mkdir()
    for name in FILES.values():
        (dst / name).write_text(root.joinpath(name).read_text(encoding="utf-8"), encoding="utf-8")
    return dst


def edit(root: Path, name: str, pattern: str, repl: str | Callable[[re.Match[str]], str]) -> None:
    """Replace the first match of ``pattern`` (multiline) in ``root/name``; fail if it is absent,
    so that a change of the catalog's layout cannot make a mutation test nothing."""
    path = root / name
    text, n = re.subn(pattern, repl, path.read_text(encoding="utf-8"), count=1, flags=re.MULTILINE)
    assert n == 1, f"{name}: no match for {pattern!r} (the catalog layout changed?)"
    path.write_bytes(text.encode("utf-8"))


DERIVED = r"^( *)derived:\n( *)- \{expr: a24 = 0, dim: 1\}"  # bennett-spherical's first condition
PUBLISHED = r"^( *)published:\n( *)- \{expr: a24 = 0, dim: 1\}"
IDLE = r"^( *)idle_if:\n( *)- - \{expr: S24 = 0, dim: 0\}"
SG1 = "structural_groups.yaml"


def formula(where: str, expr: str) -> Callable[[Path], None]:
    """Put ``expr`` (quoted) in place of bennett-spherical's first condition of ``where``."""
    pattern = {"derived": DERIVED, "published": PUBLISHED, "idle_if": IDLE}[where]
    dash = "- - " if where == "idle_if" else "- "
    quoted = '"' + expr.replace("\\", "\\\\").replace('"', '\\"') + '"'

    def apply(root: Path) -> None:
        dim = 0 if where == "idle_if" else 1
        edit(
            root,
            "rrrs_families.yaml",
            pattern,
            lambda m: f"{m[1]}{where}:\n{m[2]}{dash}{{expr: {quoted}, dim: {dim}}}",
        )

    return apply


def text(name: str, old: str, new: str) -> Callable[[Path], None]:
    return lambda root: edit(root, name, re.escape(old), new.replace("\\", "\\\\"))


def both(*edits: Callable[[Path], None]) -> Callable[[Path], None]:
    def apply(root: Path) -> None:
        for e in edits:
            e(root)

    return apply


def _bomb() -> str:
    items = ['&l0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    items += [f"&l{i} [" + ", ".join([f"*l{i - 1}"] * 9) + "]" for i in range(1, 10)]
    return "[" + ", ".join(items) + "]"


ANG1 = "{id: ang-1, number: 1, name: Two spheres with constant distance, blocks: [S, S], source: Table 3.1}"
SG1_BLOCKS = "    blocks: [{kind: S, joints: [1, 2, 3]}, {kind: S, joints: [4, 5]}]"
NEW_KIND = (
    "entries:\n  - id: quux\n    name: Quux axes\n    class: angular\n    block_kind: Q\n"
    '    notation: {ascii: "?$$$?", unicode: "?$$$?"}\n    source: Table 1\n'
)
HOSTILE: dict[str, Callable[[Path], None]] = {
    "div-zero": formula("derived", "a24/(a13 - a13) = 0"),
    "div-zero-const": formula("derived", "1/0 = a24"),
    "sqrt-neg": formula("derived", "sqrt(-1) = a24"),
    "sqrt-neg-var": formula("derived", "sqrt(-1 - R**2) = 0"),
    "arity-2": formula("derived", "sqrt(a13, a24) = 0"),
    "arity-0": formula("derived", "sin() = 0"),
    "keyword-arg": formula("derived", "sin(x=a24) = 0"),
    "pow-tower": formula("derived", "9**9**9 = a24"),
    "pow-float": formula("derived", "10.0**400 = a24"),
    "pow-var": formula("derived", "a24**a13 = 0"),
    "pow-half": formula("derived", "a24**0.5 = 0"),
    "big-int": formula("derived", "a24 = 10**100000"),
    "big-literal": formula("derived", "a24 = 1" + "0" * 5000),
    "inf-literal": formula("derived", "a24 = 1e999"),
    "overflow-product": formula("derived", "a24 = 1e300*1e300"),
    "100k-terms": formula("derived", "a24" + " + a24" * 99_999 + " = 0"),
    "deep-parens": formula("derived", "(" * 300 + "a24" + ")" * 300 + " = 0"),
    "attribute": formula("derived", "a24.real = 0"),
    "injection": formula("derived", "__import__('os').system('touch PWNED') = 0"),
    "lambda": formula("derived", "(lambda: 0)() = 0"),
    "subscript": formula("derived", "[a24][0] = 0"),
    "conditional": formula("derived", "(a24 if a13 else 0) = 0"),
    "compare": formula("derived", "a24 == 0"),
    "two-equals": formula("derived", "a24 = 0 = 1"),
    "no-equals": formula("derived", "a24"),
    "unknown-name": formula("derived", "b99 = 0"),
    "string-constant": formula("derived", "'x' = 0"),
    "complex-constant": formula("derived", "1j = a24"),
    "non-polynomial": formula("derived", "sin(a24) = 0"),
    "published-div-zero": formula("published", "1/(a24 - a24) = 0"),
    "idle-sqrt-neg": formula("idle_if", "sqrt(-1) = 0"),
    "expr-number": text("rrrs_families.yaml", "- {expr: a24 = 0, dim: 1}", "- {expr: 1, dim: 1}"),
    "expr-list": text("rrrs_families.yaml", "- {expr: a24 = 0, dim: 1}", "- {expr: [a24], dim: 1}"),
    "dim-string": text("rrrs_families.yaml", "- {expr: a24 = 0, dim: 1}", '- {expr: a24 = 0, dim: "1"}'),
    "dim-bool": text("rrrs_families.yaml", "- {expr: a24 = 0, dim: 1}", "- {expr: a24 = 0, dim: true}"),
    "dim-huge": text("rrrs_families.yaml", "- {expr: a24 = 0, dim: 1}", "- {expr: a24 = 0, dim: 99}"),
    "blocks-nested-list": text("angular_conditions.yaml", ANG1, ANG1.replace("[S, S]", "[[S], S]")),
    "blocks-mapping": text("angular_conditions.yaml", ANG1, ANG1.replace("[S, S]", "[{S: 1}, S]")),
    "blocks-string": text("angular_conditions.yaml", ANG1, ANG1.replace("[S, S]", "SS")),
    "blocks-unknown": text("angular_conditions.yaml", ANG1, ANG1.replace("[S, S]", "[S, Q]")),
    "count-string": text("published_counts.yaml", "count: 12,", 'count: "12",'),
    "count-float": text("published_counts.yaml", "count: 12,", "count: 12.0,"),
    "count-huge": text("published_counts.yaml", "count: 12,", "count: 1" + "0" * 400 + ","),
    "count-list": text("published_counts.yaml", "count: 12,", "count: [12],"),
    "per-column-strings": text(
        "published_counts.yaml",
        "per_column: {a: 23, b: 23, c: 23, d: 23}",
        'per_column: {a: "23", b: "23", c: "23", d: "23"}',
    ),
    "per-column-list": text("published_counts.yaml", "per_column: {a: 23,", "per_column: {a: [23],"),
    "per-column-list-itself": text(
        "published_counts.yaml", "per_column: {a: 23, b: 23, c: 23, d: 23}", "per_column: [23, 23, 23, 23]"
    ),
    "joints-string": text("end_effector_chains.yaml", "joints: 0,", 'joints: "0",'),
    "lambda-string": text("bonding_rule.yaml", "lambda: 5", 'lambda: "5"'),
    "lambda-huge": text("bonding_rule.yaml", "lambda: 5", "lambda: 100000000000000000000"),
    "lambda-float": text("bonding_rule.yaml", "lambda: 5", "lambda: 5.0"),
    "number-5000-digits": text(SG1, "  - id: sg-1\n    number: 1\n", "  - id: sg-1\n    number: 1" + "0" * 5000 + "\n"),
    "number-octal": text(SG1, "  - id: sg-1\n    number: 1\n", "  - id: sg-1\n    number: 01\n"),
    "alias-bomb": lambda root: edit(root, SG1, r"^    printed: .*$", "    printed: " + _bomb()),
    "alias-simple": both(
        text("angular_conditions.yaml", "source: Table 3.1}", "source: &src Table 3.1}"),
        text("angular_conditions.yaml", "source: Table 3.2}", "source: *src}"),
    ),
    "anchor-only": text("angular_conditions.yaml", "source: Table 3.1}", "source: &src Table 3.1}"),
    "new-block-kind": both(
        text("joint_conditions.yaml", "entries:\n", NEW_KIND),
        text(SG1, SG1_BLOCKS, SG1_BLOCKS.replace("kind: S", "kind: Q")),
    ),
    "kind-two-letters": text("joint_conditions.yaml", "block_kind: P", "block_kind: PP"),
    "duplicate-key-flow": text("angular_conditions.yaml", "{id: ang-1, number: 1,", "{id: ang-1, number: 1, number: 2,"),
    "duplicate-key-block": text(SG1, "    condition: ang-1\n", "    condition: ang-1\n    condition: ang-2\n"),
    "duplicate-top-key": lambda root: (root / "linear_angular_conditions.yaml").write_text(
        (root / "linear_angular_conditions.yaml").read_text() + "entries: []\n"
    ),
    "duplicate-id": text("angular_conditions.yaml", "{id: ang-2,", "{id: ang-1,"),
    "cross-kind-condition": text(SG1, "    condition: ang-1\n", "    condition: lin-1\n"),
    "cross-kind-relation": text(SG1, "    relations: [ss-centre-distance]", "    relations: [pp-equal-twist]"),
    "unknown-relation": text(SG1, "    relations: [ss-centre-distance]", "    relations: [nope]"),
    "example-unknown-group": text("example_manipulators.yaml", "    group: sg-4\n", "    group: sg-99\n"),
    "example-cross-class": text("example_manipulators.yaml", "    group: sg-4\n", "    group: sg-13\n"),
    "wrong-kind": text("angular_conditions.yaml", "kind: angular_conditions", "kind: linear_angular_conditions"),
    "entries-mapping": text("end_effector_chains.yaml", "entries:\n", "entries: {}\nold:\n"),
    "id-number": text("angular_conditions.yaml", "{id: ang-1,", "{id: 1,"),
    "python-tag": text("angular_conditions.yaml", "source: Table 3.1}", "source: !!python/object/apply:os.system ['touch PWNED']}"),
    "deep-nesting": lambda root: edit(root, SG1, r"^    printed: .*$", "    printed: " + "[" * 100_000 + "]" * 100_000),
    "nul-byte": text("angular_conditions.yaml", "Two spheres", "Two\x00spheres"),
    "huge-file": lambda root: (root / SG1).write_text((root / SG1).read_text() + ("#" + "x" * 1022 + "\n") * 2048),
    "empty-file": lambda root: (root / "relations.yaml").write_text(""),
    "missing-file": lambda root: (root / "published_counts.yaml").unlink(),
    "directory-file": lambda root: ((root / "published_counts.yaml").unlink(), (root / "published_counts.yaml").mkdir()),
    "latin1-file": lambda root: (root / "bonding_rule.yaml").write_bytes(b"# caf\xe9\n" + (root / "bonding_rule.yaml").read_bytes()),
}  # fmt: skip


def _run(root: Path, args: list[str]) -> tuple[int, str, int]:
    """Exit code, stderr and peak allocation (bytes) of one in-process command."""
    tracemalloc.start()
    try:
        res = CliRunner().invoke(cli, ["--catalog", str(root), *args])
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert res.exception is None or isinstance(res.exception, SystemExit), repr(res.exception)
    return res.exit_code, res.stderr, peak


def _one_clean_line(stderr: str) -> None:
    lines = stderr.splitlines()
    assert len(lines) == 1 and "Traceback" not in stderr, stderr[-500:]
    assert not CONTROL.search(lines[0]) and len(lines[0]) <= 1100 and "internal error" not in lines[0]


@pytest.mark.parametrize("name", sorted(HOSTILE))
def test_a_hostile_catalog_is_refused_in_one_line_within_a_memory_budget(name, tmp_path):
    root = copy_catalog(tmp_path / "catalog")
    HOSTILE[name](root)
    for args in COMMANDS:
        code, stderr, peak = _run(root, args)
        assert code == 2, (args, code, stderr)
        _one_clean_line(stderr)
        assert peak < PEAK_BYTES, (args, peak)
    assert not (Path.cwd() / "PWNED").exists()


@pytest.mark.slow
def test_the_pristine_copy_passes(tmp_path):
    root = copy_catalog(tmp_path / "catalog")
    for args in COMMANDS:
        code, stderr, _ = _run(root, args)
        assert code == 0 and stderr == ""


@pytest.mark.slow
@pytest.mark.parametrize("name", ["pow-tower", "100k-terms", "alias-bomb"])
def test_the_worst_mutations_in_a_real_process(name, tmp_path):
    root = copy_catalog(tmp_path / "catalog")
    HOSTILE[name](root)
    for args in COMMANDS:
        run = run_watched([*overcon_argv(), "--catalog", str(root), *args], timeout=HANG_GUARD_S)
        assert run.code == 2 and run.peak_mb < 300, (run.code, run.peak_mb)
        _one_clean_line(run.stderr.decode("utf-8"))


SYMBOLS = ["a13", "a24", "a35", "a46", "a57", "a68", "zc", "h", "R", "S24", "C24", "S46", "C46", "x"]
atom = st.one_of(
    st.sampled_from(SYMBOLS),
    st.integers(-(10**6), 10**400).map(str),
    st.floats(allow_nan=False).map(repr),
    st.sampled_from(["1e999", "0", "0.0", "1/0", "()", "''", "1j"]),
)


@st.composite
def expression(draw: st.DrawFn, depth: int = 0) -> str:
    if depth > 3 or draw(st.booleans()):
        return draw(atom)
    kind = draw(st.sampled_from(["bin", "call", "neg", "pow", "paren"]))
    if kind == "bin":
        op = draw(st.sampled_from(["+", "-", "*", "/", "%", "//", "<<", "&", "=="]))
        return f"{draw(expression(depth + 1))} {op} {draw(expression(depth + 1))}"
    if kind == "call":
        fn = draw(st.sampled_from(["sqrt", "sin", "cos", "tan", "abs", "exp", "eval", "print"]))
        args = draw(st.lists(expression(depth + 1), max_size=3))
        return f"{fn}({', '.join(args)})"
    if kind == "neg":
        return f"-{draw(expression(depth + 1))}"
    if kind == "pow":
        return f"{draw(expression(depth + 1))}**{draw(st.sampled_from(['2', '4', '5', '-1', '0.5', 'a24', '9**9']))}"
    return f"({draw(expression(depth + 1))})"


value = st.one_of(
    st.integers(-(10**30), 10**30).map(str),
    st.sampled_from(
        ["null", "true", "[]", "{}", '""', "[S, P]", "[[S]]", "1e308", ".nan", "040", "&a 1", "*a"]
    ),
    st.text(max_size=12).map(lambda t: '"' + t.replace("\\", "\\\\").replace('"', '\\"') + '"'),
)
FIELDS = [
    ("published_counts.yaml", r"count: 12(?=,)"),
    ("published_counts.yaml", r"mobility: 2(?=,)"),
    ("end_effector_chains.yaml", r"joints: 0(?=,)"),
    ("end_effector_chains.yaml", r"me: 5(?=,)"),
    ("bonding_rule.yaml", r"lambda: 5$"),
    ("bonding_rule.yaml", r"max_block: 6$"),
    ("angular_conditions.yaml", r"blocks: \[S, S\]"),
    ("structural_groups.yaml", r"column: d$"),
    ("structural_groups.yaml", r"condition: ang-1$"),
    ("structural_groups.yaml", r"number: 1$"),
    ("example_manipulators.yaml", r"mobility: 2$"),
    ("joint_conditions.yaml", r"block_kind: P$"),
    ("rrrs_families.yaml", r"dim: 1(?=\})"),
]


def _fuzzed_catalog_keeps_one_line(root: Path) -> None:
    for args in COMMANDS:
        code, stderr, peak = _run(root, args)
        assert code in (0, 2), (args, code, stderr)
        assert peak < PEAK_BYTES, (args, peak)
        if code == 2:
            _one_clean_line(stderr)
    if code == 0:  # a catalog that validates runs check-rrrs cleanly too
        good, _ = good_documents()[0]
        res = CliRunner().invoke(
            cli,
            ["--catalog", str(root), "--format", "json", "check-rrrs", "--samples", "360", "-"],
            input=good,
        )
        assert res.exit_code in (0, 1) and res.stderr == "", res.stderr


@pytest.mark.slow
@FUZZ
@given(st.sampled_from(["derived", "published", "idle_if"]), expression(), expression())
def test_random_formulas_never_cost_more_than_one_line(where, lhs, rhs):
    with tempfile.TemporaryDirectory() as tmp:
        root = copy_catalog(Path(tmp) / "catalog")
        formula(where, f"{lhs} = {rhs}")(root)
        _fuzzed_catalog_keeps_one_line(root)


@pytest.mark.slow
@FUZZ
@given(st.lists(st.tuples(st.sampled_from(FIELDS), value), min_size=1, max_size=3, unique_by=lambda c: c[0]))
def test_random_field_values_never_cost_more_than_one_line(changes):
    with tempfile.TemporaryDirectory() as tmp:
        root = copy_catalog(Path(tmp) / "catalog")
        for (name, pattern), new in changes:
            key = pattern.split(":")[0]
            edit(root, name, pattern, lambda m, key=key, new=new: f"{key}: {new}")
        _fuzzed_catalog_keeps_one_line(root)

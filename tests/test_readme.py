"""The README's claims, re-checked: Quick start, the example files, the certified counts."""

import json
import re
from pathlib import Path

import pytest
import yaml

from overcon_cli.cli import cli

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text(encoding="utf-8")


def _block(after: str, lang: str) -> str:
    start = README.index(after)
    m = re.compile(rf"```{lang}\n(.*?)```", re.S).search(README, start)
    assert m is not None
    return m.group(1)


def test_quick_start_is_two_commands_install_and_run_then_test():
    lines = _block("## Quick start", "bash").strip().splitlines()
    assert len(lines) == 2
    assert "pip install . " in lines[0] and lines[0].endswith("overcon enumerate --mobility 3")
    assert "pip install '.[test]'" in lines[1] and lines[1].endswith("&& pytest")
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    assert "pip install '.[test]'" in ci and re.search(r"^pytest$", ci, re.M)


def test_the_readme_example_is_examples_mobile_yaml():
    shown = yaml.safe_load(_block("## Checking an RRRS linkage", "yaml"))
    assert shown == yaml.safe_load((ROOT / "examples" / "mobile.yaml").read_text(encoding="utf-8"))


def test_the_example_files_get_the_verdicts_the_readme_prints(runner):
    files = [str(ROOT / "examples" / n) for n in ("mobile.yaml", "rigid.yaml")]
    res = runner.invoke(cli, ["check-rrrs", *files, "--format", "json"])
    assert res.exit_code == 1  # the rigid one is not mobile
    got = {Path(r["file"]).name: r for r in json.loads(res.stdout)}
    assert got["mobile.yaml"]["verdict"] == "mobile" and got["mobile.yaml"]["full_rotation"]
    assert got["mobile.yaml"]["families"] == ["new-asymmetric"]
    assert got["rigid.yaml"]["verdict"] == "rigid"
    shown = [f"{a:.3f}" for a in got["rigid.yaml"]["assembly_deg"]]
    assert all(a[:-1] in README for a in shown)


def test_the_readme_console_block_is_what_the_tool_prints(runner, monkeypatch):
    """The table in the README is the tool's own output on a pipe, character for character."""
    command = "$ overcon check-rrrs examples/mobile.yaml examples/rigid.yaml\n"
    block = README[README.index(command) + len(command) :]
    block = block[: block.index("```")]
    monkeypatch.chdir(ROOT)
    monkeypatch.delenv("COLUMNS", raising=False)
    res = runner.invoke(cli, ["check-rrrs", "examples/mobile.yaml", "examples/rigid.yaml"])
    assert res.exit_code == 1 and res.stdout == block


def _table_row(label: str) -> list[str]:
    row = next(x for x in README.splitlines() if x.startswith(f"| {label} |"))
    return [c.strip() for c in row.strip("|").split("|")[1:]]


@pytest.mark.parametrize(
    ("label", "cls", "key"),
    [
        ("angular (Table 7)", "angular", "bondings"),
        ("linear-angular (Table 8, not in the copy)", "linear-angular", "bondings"),
        ("end effector gets M DoF for some ground link (angular)", "angular", "ee_full"),
    ],
)
def test_the_certified_counts_are_the_computed_ones(runner, label, cls, key):
    d = json.loads(runner.invoke(cli, ["enumerate", "--conditions", cls, "--format", "json"]).stdout)
    cells = [int(c) for c in _table_row(label)]
    computed = [d["ee_full"][str(m)][key] for m in (2, 3, 4, 5)]
    assert cells == [*computed, sum(computed)]


def test_the_published_row_is_the_catalogs_reference(cat):
    cells = [int(c) for c in _table_row("published in Table 7")]
    ref = {e.mobility: e.count for e in cat.published_counts if e.table == 7}
    assert cells[:4] == [ref[m] for m in (2, 3, 4, 5)] and cells[4] == sum(cells[:4])


def _rigid_vs_mobile() -> str:
    """What examples/rigid.yaml is, computed from the two files."""
    mob, rig = (
        yaml.safe_load((ROOT / "examples" / n).read_text(encoding="utf-8"))
        for n in ("mobile.yaml", "rigid.yaml")
    )
    keys = [k for k in mob if k != "name"]
    assert set(keys) == {k for k in rig if k != "name"}
    same = [k for k in keys if rig[k] == mob[k]]
    rounded = [k for k in keys if k not in same and rig[k] == round(mob[k], 2)]
    moved = [k for k in keys if k not in same and k not in rounded]
    assert all(round(mob[k], 2) == mob[k] for k in same)  # written with two decimals already
    gaps = [abs(rig[k] - mob[k]) for k in moved]
    return (
        f"mobile.yaml with {', '.join(rounded)} rounded to two decimals and {', '.join(moved)} moved off "
        f"the family by {min(gaps):.2f} to {max(gaps):.2f}"
    )


def test_every_sentence_about_rigid_yaml_says_what_it_is():
    """rigid.yaml is not mobile.yaml rounded (a68, xc, yc, zc differ beyond rounding): each place
    that describes it uses the description computed from the two files."""
    what = _rigid_vs_mobile()
    assert (
        what
        == "mobile.yaml with a46 rounded to two decimals and a68, xc, yc, zc moved off the family by 0.03 to 0.14"
    )
    for path in ("README.md", "docs/rrrs.md", "examples/rigid.yaml"):
        text = " ".join((ROOT / path).read_text(encoding="utf-8").replace("#", " ").split())
        assert what in text, path
        assert "rounded to two decimals:" not in text.replace(what, ""), path


@pytest.mark.slow
def test_the_python_api_block_runs_as_a_doctest(monkeypatch):
    """The README's Python API section is a doctest: every output shown is what the API returns."""
    import doctest

    monkeypatch.chdir(ROOT)
    block = _block("## Python API", "python")
    test = doctest.DocTestParser().get_doctest(block, {}, "README.md (Python API)", "README.md", 0)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    runner.run(test)
    assert test.examples and runner.failures == 0


def test_the_architecture_table_names_every_module_in_its_layer():
    table = README[README.index("## Architecture") : README.index("## Development")]
    rows = {m.group(1): m.group(2) for m in re.finditer(r"^\| `([a-z_]+)/?` \| (.*?) \|", table, re.M)}

    def named(text: str) -> set[str]:
        return set(re.findall(r"`([a-z0-9_]+)/?`", text))

    pkg = ROOT / "overcon_cli"
    for layer in ("cli", "output", "design", "data", "kinematics", "model"):
        mods = {p.stem for p in (pkg / layer).glob("*.py") if p.stem != "__init__"}
        mods |= {p.name for p in (pkg / layer).iterdir() if (p / "__init__.py").exists()}
        mods = {m for m in mods if not m.endswith("_cmds")}  # the table says `*_cmds`
        assert mods <= named(rows[layer]), (layer, sorted(mods - named(rows[layer])))
    for sub in ("kinematics/rrrs", "output/mjcf", "output/atlas"):
        mods = {p.stem for p in (pkg / sub).glob("*.py") if p.stem != "__init__"}
        key = f"`{sub.split('/')[1]}/` ("
        row = next(r for r in rows.values() if key in r)
        assert mods <= named(row.split(key, 1)[1].split(")", 1)[0]), sub


@pytest.mark.slow
def test_the_actuation_figures_are_the_computed_ones(cat, catalogue):
    """The README's figures about which joints to drive (section *Which joints to drive* and the
    MuJoCo section) are what the recommended sets and their strokes give."""
    from overcon_cli.design.subjects import resolve

    text = " ".join(README.split())
    m = re.search(
        r"2 motors on the ground link in (\d+), 1 in (\d+) and none in (\d+); of all (\d+) "
        r"ground choices of the (\d+) certified bondings, (\d+) recommended sets meet",
        text,
    )
    assert m is not None
    grounds = [g for b in catalogue.listed() for g in catalogue.certifications[b.id].ground_choices]
    singular = sum(bool(g.actuation is not None and g.actuation.singular_at) for g in grounds)
    assert [int(x) for x in m.groups()[3:]] == [len(grounds), len(catalogue.listed()), singular]
    base, short, narrowest = [0, 0, 0], 0, None
    angular = [b for b in catalogue.listed() if b.group.cls == "angular"]
    for b in angular:
        s = resolve(cat, b.id)
        act = s.actuation(s.default_ground())
        base[act.base_mounted] += 1
        ranges = list(zip(act.motors, s.motor_ranges(act.motors), strict=True))
        short += any(min(-lo, hi) < 1.0 for _, (lo, hi) in ranges)
        for j, (lo, hi) in ranges:
            if narrowest is None or hi - lo < narrowest[0]:
                narrowest = (hi - lo, j, b.id, lo, hi)
    assert [int(x) for x in m.groups()[:3]] == base[::-1]
    m = re.search(rf"(\d+) of the {len(angular)} have a motor that cannot turn 1 rad", text)
    assert m is not None and int(m.group(1)) == short
    assert narrowest is not None
    _, j, ident, lo, hi = narrowest
    assert f"the narrowest is joint {j} of `{ident}`, −{-lo:.2f} … +{hi:.2f} rad" in text
    featured = resolve(cat, "sg2-M4-P4S5-e1")
    motors = featured.motors(6)
    assert f"ground 6 turns each of its motors {', '.join(map(str, motors[:-1]))} and {motors[-1]}" in text
    assert all((lo, hi) == (-1.0, 1.0) for lo, hi in featured.motor_ranges(motors))
    an = featured.actuation_analysis  # the best set on both ground joints, as the README says it
    both = max((x for x in an.sets if {6, 7} <= set(x.motors)), key=lambda x: x.min_sigma)
    best = max(x.min_sigma for x in an.sets)
    assert f"({' '.join(map(str, both.motors))}) meets an actuation singularity" in text
    assert both.min_sigma == 0.0 and f"against {best:.2f} for the best set" in text

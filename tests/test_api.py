"""The Python API (issue 18): every claim of the README's workflow, checked against the tool itself.

Counts are never written here: a selection is compared with what ``overcon enumerate`` lists with
the same filters, a bonding with its ``enumerate`` record, an export with ``overcon export``.
"""

import inspect
import json
import math
import subprocess
import sys
import typing
from pathlib import Path

import networkx as nx
import pytest
import yaml

import overcon_cli as oc
from overcon_cli.cli import cli
from overcon_cli.model.chain import is_isomorphic, loop_graph
from overcon_cli.model.errors import DomainError, InputError
from overcon_cli.model.types import CLASSES, EXPORT_FORMATS, VERDICTS

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


@pytest.fixture(scope="module")
def api_cat(catalogue):  # the session's certificates are in the session cache: this reads them
    return oc.catalogue()


def _enumerate(runner, *args):
    res = runner.invoke(cli, ["enumerate", *args, "--format", "json"])
    assert res.exit_code == 0, res.stderr
    return json.loads(res.stdout)


# ----------------------------------------------------------------------------- the namespace


def test_the_public_names_are_the_curated_list_and_all_resolve():
    assert set(oc.__all__) == set(oc._HOMES) | {"__version__"}
    assert all(getattr(oc, name) is not None for name in oc.__all__)
    assert sorted(dir(oc)) == sorted(oc.__all__)
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        _ = oc.nope


def _imported_after(code: str, prefixes: tuple[str, ...]) -> list[str]:
    """The modules starting with one of ``prefixes`` that a fresh process holds after ``code``."""
    probe = f"{code}; import sys, json; print(json.dumps(sorted(m for m in sys.modules if m.startswith({prefixes!r}))))"
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def test_importing_the_package_imports_no_layer_and_no_numerics():
    assert (
        _imported_after("import overcon_cli", ("numpy", "networkx", "yaml", "click", "rich", "layers")) == []
    )


@pytest.mark.slow
def test_the_api_runs_without_the_terminal_libraries(api_cat):  # api_cat: the cache is filled
    """The API is the core's, not the command line's: it never imports click or rich."""
    code = (
        "import overcon_cli as oc; b = oc.catalogue()['sg4-M2-P3P4-e1']; "
        "oc.export(b, 'graphml'); oc.check_rrrs(oc.synth_rrrs('new-asymmetric'))"
    )
    assert _imported_after(code, ("click", "rich")) == []
    assert "overcon_cli.design.certified" in _imported_after(code, ("overcon_cli.",))


def test_verdicts_classes_and_formats_are_literal_types():
    assert typing.get_args(oc.Verdict) == VERDICTS
    assert typing.get_args(oc.ConditionClass) == CLASSES
    assert typing.get_args(oc.ExportFormat) == EXPORT_FORMATS
    assert inspect.signature(oc.export).parameters["fmt"].annotation == "ExportFormat"


# ----------------------------------------------------------------------------- the catalogue


@pytest.mark.parametrize(
    ("filters", "flags"),
    [
        ({"mobility": 3, "conditions": "angular"}, ["--mobility", "3", "--conditions", "angular"]),
        ({"group": 2}, ["--group", "2", "--conditions", "all"]),
        ({"group": "sg-2"}, ["--group", "2", "--conditions", "all"]),
        (
            {"column": "b", "conditions": "linear-angular"},
            ["--column", "b", "--conditions", "linear-angular"],
        ),
        ({"pattern": "sg1*-M4-*"}, ["--id", "sg1*-M4-*", "--conditions", "all"]),
        ({}, ["--conditions", "all"]),
        ({"conditions": "all"}, ["--conditions", "all"]),
    ],
)
@pytest.mark.slow
def test_a_selection_is_what_enumerate_lists_with_the_same_filters(api_cat, runner, filters, flags):
    listed = [b["id"] for b in _enumerate(runner, *flags)["bondings"]]
    assert api_cat.select(**filters).ids == tuple(listed)


def test_ee_full_selects_the_bondings_whose_end_effector_gets_all_m_dof(api_cat, runner):
    d = _enumerate(runner, "--conditions", "angular")
    full = [b["id"] for b in d["bondings"] if b["ee_dof"] == b["mobility"]]
    assert api_cat.select(conditions="angular", ee_full=True).ids == tuple(full)
    assert len(full) == sum(e["ee_full"] for e in d["ee_full"].values())
    rest = api_cat.select(conditions="angular", ee_full=False).ids
    assert set(rest) | set(full) == {b["id"] for b in d["bondings"]} and not set(rest) & set(full)


@pytest.mark.slow  # --include-uncertified measures the uncovered candidates too
def test_the_catalogue_iterates_over_the_certified_and_indexes_every_candidate(api_cat, runner):
    d = _enumerate(runner, "--include-uncertified", "--conditions", "all")
    certified = [b["id"] for b in d["bondings"] if b["certified"]]
    assert [b.id for b in api_cat] == certified and len(api_cat) == len(certified)
    every = {b["id"] for b in d["bondings"]}
    assert all(i in api_cat for i in every)
    uncertified = next(b for b in d["bondings"] if not b["certified"])
    assert api_cat[uncertified["id"]].certified is False


def test_an_unknown_id_is_a_key_error_naming_the_closest_ids(api_cat):
    with pytest.raises(KeyError, match=r"no bonding 'sg2-M4-P4S5-e9' \(did you mean sg2-M4-P4S5-e[12]"):
        api_cat["sg2-M4-P4S5-e9"]
    with pytest.raises(KeyError, match=r"""no bonding 'zzz'"$"""):
        api_cat["zzz"]
    sel = api_cat.select(mobility=2)
    assert sel[0] is not None and sel[sel.ids[-1]].id == sel.ids[-1]
    with pytest.raises(KeyError, match="did you mean"):
        sel[sel.ids[0][:-1] + "9"]


def test_a_filter_outside_its_domain_names_the_parameter(api_cat):
    with pytest.raises(DomainError, match=r"^mobility must be one of 2, 3, 4, 5, got 7$"):
        api_cat.select(mobility=7)
    with pytest.raises(DomainError, match=r"^conditions must be one of angular, linear-angular"):
        api_cat.select(conditions="planar")
    with pytest.raises(DomainError, match=r"^group must be"):
        api_cat.select(group="sg-99")


def test_a_bonding_says_what_enumerate_says_about_it(api_cat, runner):
    d = _enumerate(runner, "--ground")
    for item in d["bondings"][::17]:
        b = api_cat[item["id"]]
        rec = b.to_record()
        assert {k: rec[k] for k in item} == item
        assert (b.certified, b.mobility, b.ee_dof) == (item["certified"], item["mobility"], item["ee_dof"])
        assert list(b.conditions) == item["conditions"] and b.notation == item["notation_unicode"]
        assert b.witness == rec["witness"] and b.witness["axes"]


def test_the_graph_of_a_bonding_is_its_loop_graph_with_its_attributes(api_cat):
    b = api_cat["sg2-M4-P4S5-e1"]
    g = b.graph()
    assert isinstance(g, nx.Graph) and is_isomorphic(g, loop_graph(b.bonding.loop))
    assert (g.graph["id"], g.graph["certified"], g.graph["ee_dof"]) == (b.id, b.certified, b.ee_dof)
    assert g.graph["conditions"] == list(b.conditions)
    assert b.graph(ground=3).nodes[3]["role"] == "ground"


def test_the_witness_is_the_certification_of_show(api_cat, runner):
    b = api_cat["sg4-M2-P3P4-e1"]
    res = runner.invoke(cli, ["show", b.id, "--format", "json"])
    assert res.exit_code == 0
    assert json.loads(res.stdout)["certification"]["witness"] == json.loads(json.dumps(dict(b.witness)))


# ----------------------------------------------------------------------------- RRRS


def test_check_rrrs_takes_a_mapping_a_path_or_params_alike(runner):
    path = EXAMPLES / "mobile.yaml"
    from_path = oc.check_rrrs(path)
    mapping = yaml.safe_load(path.read_text())
    from_mapping = oc.check_rrrs(mapping)
    from_params = oc.check_rrrs(from_path.params)
    cli_rec = json.loads(runner.invoke(cli, ["check-rrrs", str(path), "--format", "json"]).stdout)[0]
    for r in (from_path, from_mapping, from_params):
        assert (r.verdict, list(r.families)) == (cli_rec["verdict"], cli_rec["families"])


def test_synth_rrrs_gives_a_mapping_check_rrrs_accepts_in_either_unit():
    deg = oc.synth_rrrs("new-asymmetric", alpha46=70, s=0.5)
    rad = oc.synth_rrrs("new-asymmetric", alpha46=math.radians(70), s=0.5, unit="rad")
    assert deg["angles"] == "deg" and rad["angles"] == "rad"
    assert rad["alpha46"] == pytest.approx(math.radians(deg["alpha46"]))
    for p in (deg, rad):
        r = oc.check_rrrs(p)
        assert r.verdict == "mobile" and "new-asymmetric" in r.families


def test_unit_applies_to_a_mapping_that_does_not_say_and_its_own_angles_key_wins():
    deg = oc.synth_rrrs("bennett-spherical")
    rad = {k: v for k, v in oc.synth_rrrs("bennett-spherical", unit="rad").items() if k != "angles"}
    want = oc.check_rrrs(deg).params.alpha24
    assert oc.check_rrrs(rad, unit="rad").params.alpha24 == pytest.approx(want)
    assert oc.check_rrrs(rad).params.alpha24 == pytest.approx(math.radians(rad["alpha24"]))  # read as degrees
    assert oc.check_rrrs(deg, unit="rad").params.alpha24 == want


def test_rrrs_errors_name_the_key_not_a_flag():
    with pytest.raises(InputError, match=r"<mapping>: a24: missing required key"):
        oc.check_rrrs({"a13": 0.3})
    with pytest.raises(oc.OverconError, match=r"^zz: not a key of family new-asymmetric") as exc:
        oc.synth_rrrs("new-asymmetric", zz=1.0)
    assert "--" not in str(exc.value)
    with pytest.raises(DomainError, match=r"^unit must be one of deg, rad, got 'grad'$"):
        oc.check_rrrs({}, unit="grad")


# ----------------------------------------------------------------------------- export


@pytest.mark.parametrize("fmt", EXPORT_FORMATS)
@pytest.mark.slow
def test_export_is_what_the_export_command_writes(api_cat, runner, fmt):
    b = api_cat["sg2-M4-P4S5-e1"]
    res = runner.invoke(cli, ["export", b.id, "--to", fmt, "-o", "-"])
    assert res.exit_code == 0, res.stderr
    assert oc.export(b, fmt) == res.stdout == oc.export(b.id, fmt)


def test_a_refused_ground_or_motor_set_names_the_parameter_not_a_flag(api_cat):
    b = api_cat["sg2-M4-P4S5-e1"]
    with pytest.raises(oc.ParameterError, match=r"^ground 10: sg2-M4-P4S5-e1 has links 1\.\.9$") as exc:
        oc.export(b, "mjcf", ground=10)
    assert exc.value.param == "ground" and isinstance(exc.value, DomainError)
    with pytest.raises(oc.ParameterError, match=r"^motors 1,2: sg2-M4-P4S5-e1 has mobility 4"):
        oc.export(b, "mjcf", motors=(1, 2))
    recommended = b.subject().motors(6)
    assert oc.export(b, "mjcf", ground=6, motors=recommended) == oc.export(b, "mjcf", ground=6)
    with pytest.raises(oc.ParameterError, match=r"^motors 6,7,9,2: only a MuJoCo model has motors$"):
        oc.export(b, "graphml", motors=(6, 7, 9, 2))


def test_export_of_a_params_file_and_a_bad_format(api_cat):
    assert oc.export(EXAMPLES / "mobile.yaml", "json").startswith("{")
    with pytest.raises(DomainError, match=r"^fmt must be one of graphml, gml, json, dot, mjcf, got 'svg'$"):
        oc.export(api_cat["sg2-M4-P4S5-e1"], "svg")


# ----------------------------------------------------------------------------- reprs and notebook views


def test_every_result_has_a_short_repr_and_plain_data(api_cat):
    b = api_cat["sg2-M4-P4S5-e1"]
    r = oc.check_rrrs(EXAMPLES / "mobile.yaml")
    objects = [api_cat, api_cat.select(), b, b.certification, r, r.closure, oc.load_catalog(), b.bonding]
    for o in objects:
        assert len(repr(o)) < 300, type(o).__name__
    for o in (api_cat, api_cat.select(mobility=2), b, r):
        assert json.loads(json.dumps(o.to_record())) == o.to_record()


def test_notebook_views_are_html_tables_with_escaped_text(api_cat):
    b = api_cat["sg2-M4-P4S5-e1"]
    for o in (api_cat, api_cat.select(mobility=2), b):
        html = o._repr_html_()
        assert html.startswith("<table>") and html.endswith("</table>")
    assert b.id in b._repr_html_()
    p = {**oc.synth_rrrs("new-asymmetric"), "name": "<script>x</script>"}
    html = oc.check_rrrs(p)._repr_html_()
    assert "<script>" not in html and "mobile" in html

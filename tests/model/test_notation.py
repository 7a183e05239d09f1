import pytest

from overcon_cli.model.conditions import loop_conditions
from overcon_cli.model.errors import DomainError
from overcon_cli.model.loop import Loop
from overcon_cli.model.notation import BlockMark, Style, loop_notation


def test_paper_style_conditions_of_table_5_1(cat):
    loop = Loop(cat.group("sg-1").blocks, junction="ss-centre-distance")
    conds = tuple(loop_conditions(loop, "paper", cat.style("ascii")))
    assert conds == ("a12 = a23 = 0", "d1 = d2 = d3", "a45 = 0", "d4 = d5", "a34 = a15")


def test_unicode_overline_from_the_catalog(cat):
    s = loop_notation(Loop.of(("P", 3), ("S", 3)), cat.style("unicode"))
    assert s.count("\u0305") == 3 and s.endswith("($$$)")


def test_notation_marks_come_from_the_catalog(catalog_copy):
    from overcon_cli.data.catalog import load_catalog

    p = catalog_copy / "joint_conditions.yaml"
    p.write_text(p.read_text().replace('ascii: "[$$$]"', 'ascii: "|$$$|"'))
    st = load_catalog(catalog_copy).style("ascii")
    assert loop_notation(Loop.of(("P", 3), ("S", 3), ee_link=1), st) == "|$*$$|-($$$)"


def test_ee_mark_after_its_joint():
    st = Style.from_templates("ascii", {"P": "[$$$]", "S": "($$$)"}, ee="*", join="-")
    assert loop_notation(Loop.of(("S", 3), ("P", 4), ee_link=2), st) == "($$*$)-[$$$$]"


@pytest.mark.parametrize("bad", ["[$$]", "$a$b$", "none"])
def test_bad_templates_refused(bad):
    with pytest.raises(DomainError):
        BlockMark.parse(bad)

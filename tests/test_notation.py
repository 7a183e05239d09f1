from overcon_cli.catalog import Block
from overcon_cli.notation import loop_conditions, notation


def test_paper_style_conditions_of_table_5_1():
    blocks = (Block("S", (1, 2, 3)), Block("S", (4, 5)))
    conds = loop_conditions(blocks, "equal-length", unicode=False)
    assert conds == ["a12 = a23 = 0", "d1 = d2 = d3", "a45 = 0", "d4 = d5", "a34 = a15"]


def test_unicode_overline():
    s = notation((Block("P", (1, 2, 3)), Block("S", (4, 5, 6))), unicode=True)
    assert s.count("\u0305") == 3 and s.endswith("($$$)")

import pytest

from overcon_cli.model.conditions import dh_label, loop_conditions
from overcon_cli.model.errors import DomainError
from overcon_cli.model.loop import Loop


def test_dh_labels_follow_the_loop():
    assert [dh_label(i, 10) for i in (1, 9, 10)] == ["12", "9,10", "10,1"]


def test_s_block_interior_offsets_zero_ends_free():
    c = loop_conditions(Loop.of(("S", 3), ("S", 4), junction="ss-centre-distance"), "dh")
    assert c[:4] == ["a12 = a23 = 0", "d2 = 0", "a45 = a56 = a67 = 0", "d5 = d6 = 0"]
    assert c[4] == "a34^2 + d3^2 + d4^2 + 2*d3*d4*cos(alpha34) = a71^2 + d7^2 + d1^2 + 2*d7*d1*cos(alpha71)"


def test_sp_height_closure_in_either_order():
    a = loop_conditions(Loop.of(("P", 4), ("S", 6), junction="sp-equal-height"), "dh")[-1]
    assert a == "d10*cos(alpha10,1) + d1 + d2 + d3 + d4 + d5*cos(alpha45) = 0"


def test_relations_renumber_with_the_block_order():
    first = loop_conditions(Loop.of(("L", 3), ("S", 4), junction="s-point-on-bennett-axis4"), "dh")
    last = loop_conditions(Loop.of(("S", 4), ("L", 3), junction="s-point-on-bennett-axis4"), "dh")
    assert first[0] == "d2 = 0" and last[0] == "d6 = 0"
    assert "a34 = sqrt(a12^2 + d3^2*tan(alpha12)^2)" in first
    assert "a71 = sqrt(a56^2 + d7^2*tan(alpha56)^2)" in last


def test_paper_form_keeps_the_table5_convention():
    c = loop_conditions(Loop.of(("S", 3), ("S", 2), junction="ss-centre-distance"), "paper")
    assert c == ["a12 = a23 = 0", "d1 = d2 = d3", "a45 = 0", "d4 = d5", "a34 = a15"]


def test_no_relation_prints_the_block_conditions_only():
    c = loop_conditions(Loop.of(("L", 4), ("S", 3), junction="printed"), "dh")
    assert c[0] == "a12/S(alpha12) = a23/S(alpha23) = a34/S(alpha34)"


def test_unknown_convention():
    with pytest.raises(DomainError):
        loop_conditions(Loop.of(("P", 3), ("P", 3)), "denavit")

import pytest

from overcon_cli.data.formula import Formula


@pytest.mark.parametrize("text", ["__import__('os') = 0", "a.b = 0", "a = 1 = 2", "a < 1 = 0", "x = 0"])
def test_rejects_unsafe_or_unknown(text):
    with pytest.raises(ValueError):
        Formula.parse(text, {"a"})


def test_residual():
    f = Formula.parse("sqrt(a**2) = 2*a - 1", {"a"})
    assert f.residual({"a": 3.0}) == pytest.approx(-2.0)

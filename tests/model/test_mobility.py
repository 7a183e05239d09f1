import json

import pytest
from hypothesis import given
from hypothesis import strategies as st

from overcon_cli.cli import cli
from overcon_cli.model import mobility
from overcon_cli.model.errors import DomainError


@given(st.integers(2, 6), st.integers(1, 4))
def test_structural_group_has_zero_mobility(lam, loops):
    d = mobility.general_constraint(lam)
    j = mobility.group_joint_count(d, loops)
    assert mobility.mobility(d, loops, [1] * j) == 0


@given(st.integers(0, 5))
def test_eq33_and_eq28_agree(k):
    me = mobility.ee_chain_mobility(k, 5)
    assert mobility.manipulator_mobility(me, 5) == mobility.mobility(1, 1, [1] * (5 + k))


@pytest.mark.parametrize("bad", [1, 7, -3])
def test_lambda_out_of_range(bad):
    with pytest.raises(DomainError):
        mobility.general_constraint(bad)


def test_cli_mobility(runner):
    res = runner.invoke(cli, ["mobility", "--lambda", "5", "--loops", "1", "--format", "json"])
    data = json.loads(res.stdout)
    assert res.exit_code == 0 and data.pop("run")["tool"] == "overcon"
    assert data == {
        "lambda": 5,
        "loops": 1,
        "d": 1,
        "group_joints": 5,
    }
    res = runner.invoke(
        cli, ["--format", "json", "mobility", "--lambda", "5", "--dofs", "1,1,1,1,1,1,1", "--ee-joints", "3"]
    )
    d = json.loads(res.stdout)
    assert d["mobility"] == 2 and d["me"] == 8 and d["bonding_mobility"] == 3
    res = runner.invoke(cli, ["mobility", "--lambda", "5"])
    assert res.exit_code == 0 and "Eq. 30" in res.stdout


@pytest.mark.parametrize(
    "args",
    [
        ["--lambda", "7"],
        ["--lambda", "1"],
        ["--lambda", "5", "--loops", "-1"],
        ["--lambda", "5", "--dofs", "1,-1"],
        ["--lambda", "5", "--ee-joints", "-2"],
        ["--lambda", "5", "--dofs", "a,b"],
    ],
)
def test_cli_mobility_usage_errors(runner, args):
    res = runner.invoke(cli, ["mobility", *args])
    assert res.exit_code == 2
    assert len(res.stderr.strip().splitlines()) == 1


@pytest.mark.parametrize("dofs", [[7, 9], [1, 6], [0, 1]])
def test_a_joint_has_1_to_lambda_dofs(dofs):
    with pytest.raises(DomainError, match=r"has 1\.\.5 DoF"):
        mobility.design(5, 1, dofs)


@pytest.mark.parametrize(
    ("n", "kind"), [(7, "mechanism"), (5, "structure"), (3, "structure with 2 redundant constraints")]
)
def test_what_the_joints_make(n, kind):
    step = mobility.design(5, 1, [1] * n)
    assert step.mobility == n - 5 and step.to_record()["kind"] == kind

"""Views: what the plots of a batch receive from a closure."""

from pathlib import Path

from overcon_cli.data.params import load_params
from overcon_cli.kinematics.rrrs import solve
from overcon_cli.output.views import small_trace

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def test_small_trace_keeps_the_verdict_and_the_isolated_assemblies():
    c = solve(load_params(EXAMPLES / "rigid.yaml"))
    tr = small_trace(c, most=100)
    assert tr.verdict == "rigid" and len(tr.assemblies) == len(c.assemblies) == 2
    assert tr.assemblies[0] == tuple(c.assemblies[0]) and len(tr.alpha13) <= 2 * 100

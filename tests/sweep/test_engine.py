"""The engines: a remote cluster must run this overcon; the in-process engine streams in order."""

import pytest

from overcon_cli.design.sweep import make_spec, partitions, run_partition
from overcon_cli.design.sweep_engine import InProcess, _foreign_workers, overcon_version


class FakeClient:
    def __init__(self, answer):
        self.answer = answer

    def run(self, fn):
        if isinstance(self.answer, Exception):
            raise self.answer
        return self.answer


def test_workers_of_another_overcon_version_are_refused():
    assert _foreign_workers(FakeClient({"tcp://w:1": overcon_version()})) == ""
    why = _foreign_workers(FakeClient({"tcp://w:1": overcon_version(), "tcp://w:2": "0.0.1"}))
    assert "tcp://w:2 runs overcon 0.0.1" in why


def test_workers_without_overcon_are_refused():
    why = _foreign_workers(FakeClient(ModuleNotFoundError("No module named 'overcon_cli'")))
    assert "cannot run overcon" in why and "overcon_cli" in why


def test_the_in_process_engine_gives_each_partition_as_run_partition_does(cat):
    spec = make_spec(cat, "new-asymmetric", ["s=0:1:5"], samples=30, partition=2)
    got = list(InProcess().stream(spec, partitions(spec)))
    assert [(p.start, p.stop) for p in got] == [(0, 2), (2, 4), (4, 5)]
    assert [p.records for p in got] == [run_partition(spec, a, b).records for a, b in partitions(spec)]


@pytest.mark.parametrize("bad", ["tcp://h", "http://h:1", "tcp://h:0", "tcp://h:70000", "tcp://a b:1"])
def test_a_malformed_scheduler_address_is_refused(bad):
    from overcon_cli.design.sweep import SweepSpecError
    from overcon_cli.design.sweep_engine import check_address

    with pytest.raises(SweepSpecError, match="not tcp://HOST:PORT"):
        check_address(bad)

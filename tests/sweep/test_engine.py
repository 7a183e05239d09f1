"""The engines: a remote cluster must run this overcon; the in-process engine streams in order."""

import contextlib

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


def _dask_handler_output():
    """A stream handler on Dask's logger, as distributed installs one; its text afterwards."""
    import io
    import logging

    out = io.StringIO()
    handler = logging.StreamHandler(out)
    logging.getLogger("distributed").addHandler(handler)
    return out, handler


@pytest.mark.parametrize("interrupted", [False, True])
def test_dask_logs_are_shown_when_the_run_ends_and_dropped_when_it_is_interrupted(interrupted):
    """The scheduler's report of a worker the same SIGTERM stopped is not a second stderr line."""
    import logging

    from overcon_cli.design.sweep_engine import held_dask_logs

    out, handler = _dask_handler_output()
    try:
        stops = pytest.raises(KeyboardInterrupt) if interrupted else contextlib.nullcontext()
        with stops, held_dask_logs():
            logging.getLogger("distributed.scheduler").error("Removing worker lost data")
            assert out.getvalue() == ""  # held while the run goes on
            if interrupted:
                raise KeyboardInterrupt
        assert out.getvalue() == ("" if interrupted else "Removing worker lost data\n")
        logging.getLogger("distributed.scheduler").error("after")
        assert out.getvalue().endswith("after\n")  # the handler is as it was
    finally:
        logging.getLogger("distributed").removeHandler(handler)

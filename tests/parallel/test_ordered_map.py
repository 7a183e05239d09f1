"""The ordered, bounded pool map behind ``-j``: input order, lazy input, dead workers."""

import itertools
import os

import pytest

from overcon_cli.design.parallel import CHUNK, WINDOW_PER_JOB, ordered_map, resolve_jobs


def square_plus(context, x):
    return x * x + context


def die_on(context, x):
    if x == context:
        os._exit(9)
    return x


def slow_first(context, x):
    total = 0
    for i in range((context - x) * 500):  # early items cost more: they finish last
        total += i
    return x


@pytest.mark.slow
def test_results_come_in_input_order_whatever_finishes_first():
    assert list(ordered_map(slow_first, 64, range(64), jobs=2, chunk=1)) == list(range(64))


def test_two_jobs_give_what_one_gives():
    items = list(range(200))
    assert list(ordered_map(square_plus, 3, items, jobs=2)) == list(
        ordered_map(square_plus, 3, items, jobs=1)
    )


def test_the_input_is_read_at_most_a_window_ahead():
    pulled = itertools.count()

    def feed():
        for i in range(10**9):  # never listed: a list of it would not fit in memory
            next(pulled)
            yield i

    it = ordered_map(square_plus, 0, feed(), jobs=2)
    assert next(it) == 0
    ahead = next(pulled)
    it.close()
    assert ahead <= 2 * WINDOW_PER_JOB * CHUNK + CHUNK


def test_a_dead_worker_costs_only_the_items_in_flight():
    got = list(
        ordered_map(die_on, 37, range(100), jobs=2, on_crash=lambda x, why: ("lost", x, "died" in why))
    )
    assert len(got) == 100
    assert got[37] == ("lost", 37, True)
    lost = [i for i, g in enumerate(got) if g != i]
    assert all(got[i] == ("lost", i, True) for i in lost)  # the others are their own results
    assert len(lost) <= 2 * WINDOW_PER_JOB * CHUNK  # at most the window that was in flight


def test_without_on_crash_a_dead_worker_ends_the_map():
    from concurrent.futures.process import BrokenProcessPool

    with pytest.raises(BrokenProcessPool):
        list(ordered_map(die_on, 5, range(40), jobs=2))


def test_jobs_auto_is_the_usable_cores():
    assert resolve_jobs("auto") == len(os.sched_getaffinity(0))
    assert resolve_jobs(2) == 2
    with pytest.raises(ValueError):
        resolve_jobs("0")

"""Planning from two Python threads at once: the same results as one after the other, and the
GIL released while C++ plans."""

import threading
import time

import numpy as np

import crfrenet


def test_two_threads_plan_at_once():
    xml = crfrenet.default_scenario()
    alone = crfrenet.plan(xml)
    results = [None, None]

    def work(i: int) -> None:
        results[i] = crfrenet.plan(xml)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    # while both plan in C++, this thread still runs Python: the GIL is free
    ticks = 0
    while any(t.is_alive() for t in threads):
        ticks += 1
        time.sleep(0.001)
    for t in threads:
        t.join()
    assert ticks > 10
    for r in results:
        assert r.tr1 == alone.tr1 and r.status == alone.status
        np.testing.assert_array_equal(r.trajectory.x, alone.trajectory.x)
        np.testing.assert_array_equal(r.trajectory.steering_angle, alone.trajectory.steering_angle)


def test_one_evaluator_from_two_threads():
    ref = np.column_stack([np.linspace(0.0, 200.0, 401), np.zeros(401)])
    ev = crfrenet.Evaluator(ref, threads=2)
    grid = dict(start=[5.0, 8.0, 0.0, 0.2, 0.0, 0.0], end_times=[1.5, 2.0, 3.0],
                end_speeds=[4.0, 8.0, 12.0], end_offsets=[-1.0, 0.0, 1.0], desired_speed=10.0)
    expected = ev.evaluate(**grid)
    out = [None] * 4

    def work(i: int) -> None:
        out[i] = ev.evaluate(**grid)  # serialised inside the evaluator

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for c in out:
        np.testing.assert_array_equal(c.cost, expected.cost)
        np.testing.assert_array_equal(c.ranking, expected.ranking)

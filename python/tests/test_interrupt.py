"""Ctrl-C stops a long go() between two steps: KeyboardInterrupt, the history kept up to
that step, and Python's own SIGINT handling back in place."""
import os
import signal
import threading
import time

import numpy as np
import pytest

import arfds


def test_keyboard_interrupt_stops_go_within_a_step(orbiter):
    run = orbiter.run(steps_per_second=25, scheme="RK2")
    run.record(["h_ft"], every=0)
    # Ctrl-C once the run is under way (its commands see the time).
    sent = {}

    def ctrl_c(r):
        sent["t"] = r.time
        os.kill(os.getpid(), signal.SIGINT)  # delivered before kill() returns (POSIX)

    run.at(40.0, ctrl_c)
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        run.go(1e9)   # no stop condition: it would fly until impact and beyond
    wall = time.monotonic() - t0
    res = run.result
    assert res.summary["interrupted"] and res.summary["stop_reason"] == "interrupted"
    # The signal came during the check at t = 40 s: one more step, and the run stops at the
    # next check.
    h = 1.0 / 25.0
    assert sent["t"] == pytest.approx(40.0)
    assert res.summary["t"] == pytest.approx(40.0 + h, abs=1e-9)
    assert res.history["t"][-1] == res.summary["t"]
    assert np.all(np.diff(res.history["t"]) > 0)
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    assert wall < 60
    # The process and the model are fine afterwards.
    r2 = orbiter.run()
    r2.record(["h_ft"], every=0)
    assert len(r2.go(1.0)) == 26


def test_keyboard_interrupt_stops_run_scenario(tmp_path):
    from conftest import DATA

    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    t0 = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        arfds.run_scenario(os.path.join(DATA, "long.lua"), out=str(tmp_path / "x"))
    timer.join()
    assert time.monotonic() - t0 < 10.0   # the run alone would take minutes
    assert not (tmp_path / "x").exists()  # a failed script leaves no output
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_a_handler_of_ones_own_is_left_alone(orbiter):
    got = []
    old = signal.signal(signal.SIGINT, lambda s, f: got.append(s))
    try:
        run = orbiter.run(steps_per_second=25, scheme="RK2")
        run.at(10.0, lambda r: os.kill(os.getpid(), signal.SIGINT))
        res = run.go(20.0)
        assert res.summary["stop_reason"] == "t_max"  # not stopped
        assert got == [signal.SIGINT]                 # the user's handler ran
    finally:
        signal.signal(signal.SIGINT, old)


def test_keyboard_interrupt_from_another_thread(orbiter):
    # SIGINT at any moment of the flight (a timer thread), as a Ctrl-C at the terminal.
    run = orbiter.run(steps_per_second=25, scheme="RK2")
    run.record(["h_ft"], every=1.0)
    run.every(1.0, lambda r: time.sleep(0.001))  # at most ~1,000 s of flight per s: far from impact at 0.3 s
    sent = []
    timer = threading.Timer(0.3, lambda: (sent.append(time.monotonic()), os.kill(os.getpid(), signal.SIGINT)))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        run.go(1e9)
    caught = time.monotonic()
    timer.join()
    assert run.result.summary["stop_reason"] == "interrupted"
    assert 0.0 < run.result.summary["t"] < 1500.0
    assert caught - sent[0] < 2.0  # a step takes microseconds; this bounds scheduling noise

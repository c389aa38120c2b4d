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


def test_ctrl_c_reaches_a_run_in_another_thread(orbiter):
    # The run flies in a worker thread; the main thread waits in Python. Ctrl-C stops the run
    # between two steps (KeyboardInterrupt out of the worker's go()) and, as always, raises
    # KeyboardInterrupt in the main thread.
    from conftest import interface

    run = orbiter.run(steps_per_second=25, scheme="RK2")
    run.record(["h_ft"], every=1.0)
    interface(run)  # without the signal the run ends at the interface (~1,878 s)
    run.every(1.0, lambda r: time.sleep(0.001))  # at most ~1,000 s of flight per s
    under_way = threading.Event()
    run.at(5.0, lambda r: under_way.set())
    out = {}

    def fly():
        try:
            run.go(1e9)
        except BaseException as e:  # noqa: B036 -- the test looks at what came out
            out["exc"] = e
        out["done"] = time.monotonic()

    def ctrl_c():
        under_way.wait(30)
        out["sent"] = time.monotonic()
        os.kill(os.getpid(), signal.SIGINT)

    worker = threading.Thread(target=fly)
    sender = threading.Thread(target=ctrl_c)
    worker.start()
    sender.start()
    with pytest.raises(KeyboardInterrupt):
        for _ in range(3000):
            time.sleep(0.01)
    worker.join()
    sender.join()
    assert isinstance(out.get("exc"), KeyboardInterrupt)
    s = run.result.summary
    assert s["stop_reason"] == "interrupted" and s["interrupted"] and run.finished
    assert 5.0 < s["t"] < 1800.0
    assert out["done"] - out["sent"] < 2.0
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_ctrl_c_during_step_pauses_nothing_and_keeps_the_run(orbiter):
    # step() watches SIGINT as go() does: the run stops at the next check.
    run = orbiter.run(steps_per_second=25, scheme="RK2")
    run.record(["h_ft"], every=0)
    run.at(2.0, lambda r: os.kill(os.getpid(), signal.SIGINT))
    with pytest.raises(KeyboardInterrupt):
        run.step(1000)
    assert run.finished and run.result.summary["stop_reason"] == "interrupted"
    assert run.result.summary["t"] == pytest.approx(2.0 + 1.0 / 25.0, abs=1e-9)


def _native_threads(at_most=0):
    """Threads of this process that are not Python threads (a study's workers; a BLAS's
    pool), waiting a moment for them to be at_most (a joined thread's task may linger)."""
    for _ in range(100):
        n = len(os.listdir("/proc/self/task")) - threading.active_count()
        if n <= at_most:
            break
        time.sleep(0.01)
    return n


@pytest.mark.parametrize("where", ["main", "thread"])
def test_ctrl_c_stops_montecarlo(tmp_path, where):
    from conftest import SRC

    study = os.path.join(SRC, "scenarios", "dispersions", "entry_dispersions.lua")
    folder = tmp_path / "study"
    out = {}
    native0 = _native_threads()

    def study_run():
        t0 = time.monotonic()
        try:
            arfds.montecarlo(study, runs=2000, seed=1, jobs=2, out=str(folder))  # minutes, whole
        except BaseException as e:  # noqa: B036
            out["exc"] = e
        out["wall"] = time.monotonic() - t0
        out["done"] = time.monotonic()

    def ctrl_c():
        time.sleep(1.5)  # the study under way (its first runs journaled)
        out["sent"] = time.monotonic()
        os.kill(os.getpid(), signal.SIGINT)

    sender = threading.Thread(target=ctrl_c)
    sender.start()
    if where == "main":
        study_run()
    else:
        worker = threading.Thread(target=study_run)
        worker.start()
        with pytest.raises(KeyboardInterrupt):  # the main thread's own, as always
            for _ in range(6000):
                time.sleep(0.01)
        worker.join()
    sender.join()
    assert isinstance(out.get("exc"), KeyboardInterrupt)
    assert out["done"] - out["sent"] < 2.0  # the cases in flight stop between two steps
    assert _native_threads(native0) == native0  # the study's worker threads have ended
    # No result files; the journal holds whole rows only (a resumed study starts from them).
    assert not (folder / "runs.csv").exists() and not (folder / "summary.json").exists()
    assert not (folder / ".work").exists()
    lines = []
    for j in (folder / "journal").iterdir():
        text = j.read_text()
        assert text == "" or text.endswith("\n")
        lines += text.splitlines()
    fields = [line.split("\t") for line in lines]
    assert all(f[0] == "R" and len(f) == 5 + int(f[4]) for f in fields)
    runs = [int(f[1]) for f in fields]
    assert len(set(runs)) == len(runs) < 2000
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler

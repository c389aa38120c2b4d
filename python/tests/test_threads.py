"""go() releases the GIL: Python threads fly runs of one loaded model at once, with the
same results as one after the other."""
import threading

import numpy as np

from conftest import interface


def fly(model, t_max, bank):
    run = model.run(steps_per_second=25, scheme="RK2")
    run.record(["h_ft", "V_fps", "phase", "body.phi_deg"], every=0)
    run.at(100, lambda r: r.override("guidance.bank_cmd_deg", bank))
    interface(run)
    return run.go(t_max)


def test_threads_fly_one_model_at_once(orbiter):
    t_max = 400.0
    alone = [fly(orbiter, t_max, b) for b in (30.0, -45.0)]
    results = [None, None]
    inside = []

    def worker(i, bank):
        results[i] = fly(orbiter, t_max, bank)

    threads = [threading.Thread(target=worker, args=(i, b)) for i, b in enumerate((30.0, -45.0))]
    for th in threads:
        th.start()
    # While they fly, this thread still runs Python (the GIL is free).
    while any(th.is_alive() for th in threads):
        inside.append(1)
        threading.Event().wait(0.001)
    for th in threads:
        th.join()
    for a, b in zip(alone, results):
        assert np.array_equal(a.array.view(np.uint64), b.array.view(np.uint64))
    assert not np.array_equal(results[0].history["body.phi_deg"], results[1].history["body.phi_deg"])
    assert len(inside) > 0


def test_a_run_flying_in_another_thread_refuses_every_other_use():
    """While one thread flies a run (the GIL released), the run's lists, signals and rows
    change under it: a second thread's stop_when() crashed the process (SIGSEGV) and its
    when() broke the flight. Every use from another thread is refused while it flies; the
    flight is unharmed and the run is usable again once go() returns."""
    import os

    import pytest

    import arfds
    from conftest import DATA

    model = arfds.load(os.path.join(DATA, "growth.yaml"))
    run = model.run(steps_per_second=1000)
    run.record(["x"], every=0)
    started, done = threading.Event(), threading.Event()
    checks = [0]

    def told(r):  # a stop condition: called every step, with the GIL
        checks[0] += 1
        started.set()
        return done.is_set() and checks[0] > 200

    run.stop_when("told", told)
    flight = threading.Thread(target=lambda: run.go(1e6))
    flight.start()
    assert started.wait(30)
    uses = {
        "stop_when": lambda: run.stop_when("s", signal="x", below=-1),
        "when": lambda: run.when({"signal": "x", "below": 0.5}, lambda r: None),
        "at": lambda: run.at(1.0, lambda r: None),
        "every": lambda: run.every(1.0, lambda r: None),
        "on_change": lambda: run.on_change("x", lambda r, n, o: None),
        "record": lambda: run.record(["g"]),
        "report": lambda: run.report(["g"]),
        "set": lambda: run.set("K", -2.0),
        "get": lambda: run.get("x"),
        "override": lambda: run.override("g", 0.0),
        "release": lambda: run.release("g"),
        "log": lambda: run.log("hello"),
        "stop": lambda: run.stop("main"),
        "reset": lambda: run.reset(),
        "hold": lambda: run.hold(),
        "step": lambda: run.step(1),
        "go": lambda: run.go(1.0),
        "finish": lambda: run.finish(),
        "result": lambda: run.result,
        "time": lambda: run.time,
    }
    refused = []
    for name, use in uses.items():
        with pytest.raises(arfds.ScenarioError, match="flying"):
            use()
        refused.append(name)
    assert flight.is_alive()  # none of that ended or broke the flight
    done.set()
    flight.join(30)
    assert not flight.is_alive()
    assert len(refused) == len(uses)
    res = run.result
    assert res.summary["stop_reason"] == "told"
    # x' = -x, x(0) = 1: the recorded history is still the flight's own, untouched.
    t, x = res.history["t"], res.history["x"]
    assert len(t) == checks[0] and np.all(np.abs(x - np.exp(-t)) < 1e-6)
    assert run.time == t[-1]

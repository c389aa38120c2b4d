"""A run is resumable: go(t1), step(n), go(t2) ... fly the run one go(t2) flies, bit for bit
(history rows, commands, stop crossings), and finish() ends a paused run as a go() ending there."""
import math
import os

import numpy as np
import pytest

import arfds
from conftest import DATA, interface

GROWTH = os.path.join(DATA, "growth.yaml")
H = 0.04  # 25 steps/s


@pytest.fixture(scope="module")
def growth():
    return arfds.load(GROWTH)


def heun(n, k=-1.0):
    return (1.0 + H * k + (H * k) ** 2 / 2.0) ** n


def without_operate(events):
    # One "operate" event per go()/step() call: the only difference a pause makes.
    e = events[events.kind != "operate"].reset_index(drop=True)
    return list(zip(e.t, e.kind, e.text, [sorted(v.items()) for v in e["values"]]))


@pytest.mark.parametrize("every", [0, 0.2, None])
def test_pauses_fly_the_uninterrupted_run_bit_for_bit(growth, every):
    def fly(pauses):
        run = growth.run(steps_per_second=25, scheme="RK2")
        run.record(["x", "g"], every=every)
        seen = []
        run.every(0.1, lambda r: seen.append(("every", r.time, r["x"])))
        run.when({"signal": "x", "below": 0.6}, lambda r: seen.append(("when", r.time, r["x"])))
        run.on_change("x", lambda r, new, old: seen.append(("change", r.time, new)))
        run.stop_when("low", signal="x", below=0.3)
        for p in pauses:
            if isinstance(p, int):
                assert run.step(p) is None
            else:
                run.go(p)
            assert run.paused and not run.finished
        return run.go(10), seen, run

    ref, seen_ref, _ = fly([])
    n_cross = math.ceil(math.log(0.3) / math.log(heun(1)))  # the first step with x < 0.3
    # Pauses off the schedule, on it, at the step before the crossing (its interpolation uses
    # the state before the pause), zero-step ones, and a go() to a time already passed.
    res, seen, run = fly([7, 0.5, 0, 3, 0.1, n_cross - 1 - 7 - 13 - 3])
    assert run.finished and not run.paused
    assert ref.summary["stop_reason"] == res.summary["stop_reason"] == "low"
    assert ref.summary["interpolated"] and res.summary["t"] == ref.summary["t"]
    assert res.summary["values"] == ref.summary["values"] and res.summary["steps"] == ref.summary["steps"] == n_cross
    np.testing.assert_array_equal(res.array, ref.array)
    assert seen == seen_ref
    assert without_operate(res.events) == without_operate(ref.events)
    assert (res.events.kind == "operate").sum() == 7 and (ref.events.kind == "operate").sum() == 1
    # Independent of both: the every-step rows are Heun's x_n.
    if every == 0:
        np.testing.assert_allclose(res.history["x"][:-1], [heun(n) for n in range(n_cross)], rtol=1e-14)


def test_a_paused_result_is_the_history_so_far(growth):
    run = growth.run(steps_per_second=25, scheme="RK2")
    run.record(["x"], every=0.2)
    assert run.result is None
    run.step(7)  # t = 0.28 s: rows at 0 and 0.2 s on the schedule
    r = run.result
    assert r.summary["paused"] and r.summary["stop_reason"] == "steps" and r.summary["t"] == pytest.approx(0.28)
    # The current state's row last, as a run ending here would have it.
    np.testing.assert_allclose(r.history["t"], [0.0, 0.2, 0.28], atol=1e-12)
    assert r.history["x"][-1] == pytest.approx(heun(7), rel=1e-14)
    res = run.go(0.6)
    assert res.summary["stop_reason"] == "t_max" and res.summary["paused"]
    final = run.finish()
    assert final.summary["stop_reason"] == "t_max" and not final.summary["paused"]
    assert final.summary["table_clamps"] == []
    one = growth.run(steps_per_second=25, scheme="RK2")
    one.record(["x"], every=0.2)
    one.go(0.6)
    np.testing.assert_array_equal(one.finish().array, final.array)
    # The 0.28 s row of the paused result is not in the run's history (not on the schedule).
    assert not np.any(np.isclose(final.history["t"], 0.28))


def test_finish_writes_the_files_of_one_go(growth, tmp_path):
    def fly(name, pauses):
        run = growth.run(name=name, out=str(tmp_path / name), steps_per_second=25, scheme="RK2")
        run.record(["x", "g"], every=0)
        for p in pauses:
            run.step(p)
        run.go(0.8)
        assert not (tmp_path / name / "record.csv").exists()  # nothing committed while paused
        return run.finish()

    a = fly("a", [])
    b = fly("b", [3, 5, 1])
    assert (tmp_path / "a" / "record.csv").read_bytes() == (tmp_path / "b" / "record.csv").read_bytes()
    np.testing.assert_array_equal(a.array, b.array)
    assert a.summary["stop_reason"] == b.summary["stop_reason"] == "t_max"
    assert a.summary["t"] == b.summary["t"] == pytest.approx(0.8)


def test_resume_errors(growth):
    run = growth.run()
    with pytest.raises(arfds.ScenarioError, match="finish"):
        run.finish()  # not flown
    with pytest.raises(ValueError):
        run.step(-1)
    run.stop_when("low", signal="x", below=0.9)
    run.step(1000)  # the stop comes first
    assert run.finished and run.result.summary["stop_reason"] == "low"
    assert run.finish() is run.result
    with pytest.raises(arfds.ScenarioError, match="finished"):
        run.go(10)


def test_nominal_in_pieces_is_the_nominal(orbiter):
    names = ["h_ft", "V_fps", "body.alpha_deg", "body.phi_deg", "autopilot.dela_deg", "range_nmi"]

    def fly(pieces):
        run = orbiter.run(steps_per_second=25, scheme="RK2")
        run.record(names)
        interface(run)
        for p in pieces:
            run.go(p) if isinstance(p, float) else run.step(p)
        return run.go(3000)

    ref = fly([])
    res = fly([600.0, 250, 1200.0, 1, 1500.0])
    assert ref.summary["stop_reason"] == res.summary["stop_reason"] == "interface"
    assert res.summary["t"] == ref.summary["t"] and res.summary["values"] == ref.summary["values"]
    np.testing.assert_array_equal(res.array, ref.array)
    assert without_operate(res.events) == without_operate(ref.events)


def test_a_paused_run_freed_leaves_no_files(growth, tmp_path):
    import gc

    run = growth.run(name="left", out=str(tmp_path / "left"))
    run.record(["x"], every=0)
    run.go(1.0)
    assert not (tmp_path / "left" / "record.csv").exists()
    del run
    gc.collect()
    assert list((tmp_path / "left").iterdir()) == []  # the partial files abandoned

"""Run: record, commands, stop conditions, modes, results; checked against x' = K x, whose
RK2 (Heun) solution is x_n = (1 + hK + (hK)^2/2)^n exactly."""
import math
import os

import numpy as np
import pytest

import arfds
from conftest import DATA

GROWTH = os.path.join(DATA, "growth.yaml")


@pytest.fixture(scope="module")
def growth():
    return arfds.load(GROWTH)


def heun(n, h=0.04, k=-1.0):
    return (1.0 + h * k + (h * k) ** 2 / 2.0) ** n


def test_history_is_the_analytic_rk2_solution(growth):
    run = growth.run(steps_per_second=25, scheme="RK2")
    run.record(["x", "g"], every=0)
    res = run.go(2.0)
    assert isinstance(res, arfds.Result)
    t, x, g = res.history["t"], res.history["x"], res.history["g"]
    assert len(t) == 51 and t[-1] == pytest.approx(2.0)
    n = np.arange(51)
    np.testing.assert_allclose(x, heun(n), rtol=1e-14)
    np.testing.assert_array_equal(g, -x)
    assert res["x"] is not None and len(res) == 51
    # Views of one array: no copy.
    assert np.shares_memory(res.history["x"], res.array)
    assert res.array.dtype == np.float64 and res.array.shape == (51, 3)
    assert res.summary["stop_reason"] == "t_max"
    assert res.summary["steps"] == 50
    assert res.summary["values"]["x"] == x[-1]
    assert run.paused and not run.finished and run.result is res  # at t_max: paused
    assert run.finish().summary["stop_reason"] == "t_max" and run.finished


def test_record_every_and_schemes(growth):
    run = growth.run(steps_per_second=100, scheme="RK4", params={"K": -2.0})
    run.record(["x"], every=0.5)
    res = run.go(2.0)
    np.testing.assert_allclose(res.history["t"], [0.0, 0.5, 1.0, 1.5, 2.0], atol=1e-12)
    # RK4 multiplies x by exactly 1 + z + z^2/2 + z^3/6 + z^4/24 per step (z = hK).
    z = -2.0 / 100
    rk4 = 1 + z + z ** 2 / 2 + z ** 3 / 6 + z ** 4 / 24
    np.testing.assert_allclose(res.history["x"], rk4 ** np.array([0, 50, 100, 150, 200]), rtol=1e-13)
    np.testing.assert_allclose(res.history["x"], np.exp(-2.0 * res.history["t"]), rtol=1e-8)
    with pytest.raises(arfds.ScenarioError, match="whole number of steps"):
        r = growth.run(steps_per_second=25)
        r.record(["x"], every=0.03)
        r.go(1)


def test_to_pandas_plain_names_units(growth):
    run = growth.run()
    run.record(["x", "g.y"], every=0)
    df = run.go(1.0).to_pandas()
    assert list(df.columns) == ["t", "x", "g.y"]
    assert df.attrs["units"] == {"t": "s", "x": "-", "g.y": "-"}
    assert df["x"].iloc[0] == 1.0
    assert run.result.to_pandas(index="t").index.name == "t"


def test_stop_when_native_interpolates(growth):
    # x = 0.5 is crossed between two steps; the stop is placed by linear interpolation.
    run = growth.run(steps_per_second=25)
    run.record(["x"], every=0)
    run.stop_when("half", signal="x", below=0.5)
    res = run.go(10)
    s = res.summary
    assert s["stop_reason"] == "half" and s["interpolated"]
    n = math.ceil(math.log(0.5) / math.log(heun(1)))
    x0, x1 = heun(n - 1), heun(n)
    t_star = (n - 1) * 0.04 + 0.04 * (x0 - 0.5) / (x0 - x1)
    assert s["t"] == pytest.approx(t_star, rel=1e-12)
    assert s["values"]["x"] == pytest.approx(0.5, rel=1e-12)
    assert res.history["t"][-1] == s["t"]


def test_stop_when_function_number_and_bool(growth):
    r1 = growth.run()
    r1.stop_when("half", lambda r: r.get("x") - 0.5)
    r2 = growth.run()
    r2.stop_when("half", {"signal": "x", "below": 0.5})
    assert r1.go(10).summary["t"] == r2.go(10).summary["t"]
    r3 = growth.run()
    r3.stop_when("half", lambda r: r["x"] < 0.5)
    s = r3.go(10).summary
    assert not s["interpolated"] and s["t"] == pytest.approx(math.ceil(math.log(0.5) / math.log(heun(1))) * 0.04)


def test_at_override_release_and_events(growth):
    run = growth.run()
    run.record(["x", "g"], every=0)
    run.at(0.4, lambda r: r.override("g", 0.0))   # x holds still from t = 0.4 s
    run.at(0.8, lambda r: r.release("g"))
    run.go(1.2)
    res = run.finish()
    x = res.history["x"]
    i04, i08 = 10, 20
    assert np.all(x[i04 + 1:i08 + 1] == x[i04 + 1])
    ev = res.events
    assert list(ev.columns) == ["t", "kind", "text", "values"]
    kinds = list(ev["kind"])
    assert kinds[:2] == ["reset", "operate"]
    assert "override" in kinds and "release" in kinds and kinds[-1] == "stop"
    assert ev[ev.kind == "override"]["t"].iloc[0] == pytest.approx(0.4)


def test_when_on_change_every_log(growth):
    seen = []
    run = growth.run()
    run.when({"signal": "x", "below": 0.5}, lambda r: r.log("below half", {"x": r["x"]}))
    run.when(lambda r: r["x"] < 0.25, lambda r: r.stop("quarter"))
    run.every(0.5, lambda r: seen.append(r.time))
    changes = []
    run.on_change("x", lambda r, new, old: changes.append((new, old)))
    res = run.go(100)
    assert res.summary["stop_reason"] == "quarter"
    # h = 0.04 s: the first checks at or after 0, 0.5, 1.0 s.
    assert seen[:3] == pytest.approx([0.0, 0.52, 1.0])
    assert changes[0] == (1.0, None)
    assert all(changes[i][1] == changes[i - 1][0] for i in range(1, len(changes)))
    assert changes[-1][0] < 0.25 <= changes[-2][0]
    logs = res.events[res.events.kind == "script"]
    assert list(logs["text"]) == ["below half"]
    assert logs["values"].iloc[0]["x"] <= 0.5


def test_reset_hold_step_then_go(growth):
    run = growth.run()
    run.record(["x"], every=0)
    run.reset()
    assert run.started and run.time == 0.0
    run.hold()
    assert run.get("x") == 1.0
    run.step(10)  # ten operate steps: recorded, then paused
    assert run.paused and not run.finished
    assert run.time == pytest.approx(0.4)
    assert run["x"] == pytest.approx(heun(10), rel=1e-14)
    res = run.go(0.8)
    assert res.history["t"][0] == 0.0 and len(res) == 21
    np.testing.assert_allclose(res.history["x"], [heun(n) for n in range(21)], rtol=1e-14)
    run.finish()
    assert run.finished and not run.paused
    with pytest.raises(arfds.ScenarioError, match="finished"):
        run.step(1)
    with pytest.raises(arfds.ScenarioError, match="finished"):
        run.go(1)


def test_absurd_scheme_and_parameter_numbers_are_value_errors(growth):
    # 2**63 and 2**2000 do not fit a C long or a double: they were pybind11 cast errors
    # (RuntimeError) that named nothing.
    for bad in (2**63, -2**70, 0, 5):
        with pytest.raises(ValueError, match="scheme must be"):
            growth.run(scheme=bad)
    with pytest.raises(ValueError, match=r"params\['K'\] is too large for a double"):
        growth.run(params={"K": 2**2000})
    assert growth.run(params={"K": 2**60}).get("K") == float(2**60)


def test_set_get_and_errors(growth):
    run = growth.run()
    run.set("K", -3.0)
    assert run.get("K") == -3.0
    with pytest.raises(KeyError, match="nope"):
        run.get("nope")
    with pytest.raises(KeyError, match="nope"):
        run.record(["x", "nope"])
    with pytest.raises(KeyError, match="nope"):
        run.override("nope", 1.0)
    with pytest.raises(KeyError, match="nope"):
        run.stop_when("s", signal="nope", below=1)
    with pytest.raises(ValueError, match="finite"):
        run.set("K", float("nan"))
    with pytest.raises(ValueError, match="finite"):
        run.override("g", float("inf"))
    with pytest.raises(ValueError, match="finite"):
        run.at(float("nan"), lambda r: None)
    with pytest.raises(ValueError, match="dt"):
        run.every(0.0, lambda r: None)
    with pytest.raises(ValueError, match="every"):
        run.record(["x"], every=-1.0)
    with pytest.raises(TypeError):
        run.record("x", every="often")
    with pytest.raises(TypeError):
        run.at(1.0, "not a function")
    with pytest.raises(TypeError, match="number"):
        run.stop_when("s", signal="x", below="low")
    with pytest.raises(ValueError, match="exactly one"):
        run.stop_when("s", signal="x", below=1, above=2)
    with pytest.raises(ValueError, match="unknown key"):
        run.stop_when("s", signal="x", below=1, sclae=2)
    with pytest.raises(ValueError, match="finite"):
        run.stop_when("s", signal="x", below=float("nan"))
    run.reset()
    run.set("K", 1.0)  # read on every pass: it changes live (docs/scenarios.md, run:set)
    assert run.get("K") == 1.0


def test_python_exception_in_a_command_propagates(growth):
    run = growth.run()

    def boom(r):
        raise ZeroDivisionError("from a command")

    run.at(0.2, boom)
    with pytest.raises(ZeroDivisionError, match="from a command"):
        run.go(1)
    # The Result says how and where the run ended: at the first step at or after 0.2 s
    # (it said stop_reason '' at t = 0).
    assert run.result.summary["stop_reason"] == "error"
    assert run.result.summary["t"] == pytest.approx(0.2)
    assert run.time == pytest.approx(0.2)
    r2 = growth.run()
    r2.stop_when("s", lambda r: "not a distance")
    with pytest.raises(TypeError, match="bool or a number"):
        r2.go(1)


def test_run_fault_names_time_signal_block(growth):
    run = growth.run(params={"K": 1e300})
    run.record(["x", "g"], every=0)
    with pytest.raises(arfds.RunFault) as e:
        run.go(10)
    f = e.value
    assert isinstance(f, arfds.ScenarioError)
    assert f.signal in ("g.y", "x.y") and f.block in ("g", "x")
    assert f.t is not None and 0.0 <= f.t <= 0.12
    assert "is inf" in str(f) or "is nan" in str(f) or "is -inf" in str(f)
    # The history up to the last finite state.
    assert f.result is not None and np.all(np.isfinite(f.result.array))
    assert f.result.summary["stop_reason"] == "fault"


def test_output_folder_like_the_cli(growth, tmp_path):
    run = growth.run(name="files", out=str(tmp_path / "files"))
    run.record(["x"], every=0)
    run.go(0.2)
    assert not (tmp_path / "files" / "record.csv").exists()  # paused: nothing committed yet
    res = run.finish()
    text = (tmp_path / "files" / "record.csv").read_text().splitlines()
    assert text[0].startswith("t [s],x")
    vals = np.array([[float(v) for v in line.split(",")] for line in text[1:]])
    np.testing.assert_array_equal(vals, res.array)
    assert (tmp_path / "files" / "manifest.json").exists()


def test_two_live_runs_cannot_share_an_output_folder(growth, tmp_path):
    """Two runs with one out= wrote each other's record.csv (the second's columns under the
    first's manifest). The second is refused while the first is live; once the first has
    finished, a later run may write there (as a rerun does)."""
    out = str(tmp_path / "shared")
    a = growth.run(name="a", out=out)
    b = growth.run(name="b", out=out)
    a.record(["x"], every=0)
    b.record(["g"], every=0)
    a.step(3)
    with pytest.raises(arfds.ScenarioError, match="run 'b' cannot write into .* run 'a' is writing there"):
        b.step(5)
    res = a.finish()
    header = (tmp_path / "shared" / "record.csv").read_text().splitlines()[0]
    assert header.startswith("t [s],x") and len(res) == 4  # a's own file: t0 and three steps
    c = growth.run(name="c", out=out)
    c.record(["g"], every=0)
    c.step(2)
    c.finish()
    assert (tmp_path / "shared" / "record.csv").read_text().splitlines()[0].startswith("t [s],g")


def test_report_and_run_state(growth):
    run = growth.run(name="reported")
    assert run.name == "reported" and not run.started and not run.finished and run.result is None
    run.report(["g"])
    res = run.go(0.4)
    assert res.summary["values"]["g"] == pytest.approx(-heun(10), rel=1e-14)
    assert res.summary["run"] == "reported" and len(res) == 0  # nothing recorded
    assert run.time == pytest.approx(0.4)


def test_go_from_inside_a_command_is_refused(growth):
    run = growth.run()
    run.at(0.2, lambda r: r.go(5))
    with pytest.raises(arfds.ScenarioError, match="already flying"):
        run.go(1)

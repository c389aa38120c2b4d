"""arfds.load, Model.parameters / signals / check, DiagramError."""
import os

import pytest

import arfds
from conftest import DATA, ORBITER


def test_load_and_describe(orbiter):
    assert orbiter.name == "orbiter"
    assert os.path.samefile(orbiter.file, ORBITER)
    p = orbiter.parameters
    # The listing's run switches are parameters with a value, a unit and a meaning.
    assert p["IDELT"].value == 25.0
    assert isinstance(p["IDELT"], arfds.Parameter)
    assert all(isinstance(x.unit, str) and isinstance(x.meaning, str) for x in p.values())
    s = orbiter.signals
    assert s["h_ft"] == "ft"
    assert s["V_fps"] == "ft/s"
    assert len(s) > 500
    assert orbiter.check() == []


def test_growth_parameters():
    m = arfds.load(os.path.join(DATA, "growth.yaml"))
    assert m.parameters["K"] == arfds.Parameter(-1.0, "1/s", "growth rate")
    assert "x" in m.signals and "g.y" in m.signals


def test_diagram_error_lists_every_problem_with_file_and_line():
    bad = os.path.join(DATA, "bad.yaml")
    with pytest.raises(arfds.DiagramError) as e:
        arfds.load(bad)
    err = e.value
    assert len(err.problems) == 2
    assert [p["line"] for p in err.problems] == [3, 4]
    assert err.file.endswith("bad.yaml") and err.line == 3
    text = str(err).splitlines()
    assert len(text) == 2
    assert "bad.yaml:3:" in text[0] and "nowhere" in text[0]
    assert "bad.yaml:4:" in text[1] and "nothere" in text[1]
    assert isinstance(err, arfds.Error)


def test_missing_file_is_a_diagram_error():
    with pytest.raises(arfds.DiagramError, match="no_such.yaml"):
        arfds.load(os.path.join(DATA, "no_such.yaml"))


def test_paths_that_are_not_utf8(tmp_path):
    """A file name with a byte that is not UTF-8 loads; a missing one is a DiagramError
    whose message shows the byte as \\xff and whose file gives the path back (os.fsencode).
    The error was a UnicodeDecodeError in place of either."""
    import shutil

    raw = os.fsencode(str(tmp_path)) + b"/g\xff.yaml"
    shutil.copy(os.path.join(DATA, "growth.yaml"), raw)
    model = arfds.load(os.fsdecode(raw))
    assert model.run().go(0.1).summary["t"] == pytest.approx(0.08)  # 25 steps/s
    missing = os.fsencode(str(tmp_path)) + b"/missing\xff.yaml"
    with pytest.raises(arfds.DiagramError) as e:
        arfds.load(os.fsdecode(missing))
    assert "missing\\xff.yaml" in str(e.value) and "no such file" in str(e.value)
    assert os.fsencode(e.value.problems[0]["file"]) == missing


def test_load_wrong_type():
    with pytest.raises(TypeError):
        arfds.load(42)


def test_run_options_errors(orbiter):
    with pytest.raises(ValueError, match="scheme"):
        orbiter.run(scheme="RK3")
    with pytest.raises(TypeError, match="scheme"):
        orbiter.run(scheme=2.5)
    with pytest.raises(ValueError, match="steps_per_second"):
        orbiter.run(steps_per_second=float("nan"))
    with pytest.raises(ValueError, match="steps_per_second"):
        orbiter.run(steps_per_second=1e20)
    with pytest.raises(KeyError, match="NO_SUCH"):
        orbiter.run(params={"NO_SUCH": 1.0})
    with pytest.raises(TypeError, match="number"):
        orbiter.run(params={"IDELT": "fast"})
    with pytest.raises(ValueError, match="finite"):
        orbiter.run(params={"IDELT": float("inf")})
    with pytest.raises(ValueError, match="run name"):
        orbiter.run(name="a/b")


def test_help_shows_docstrings():
    import pydoc

    text = pydoc.render_doc(arfds.Run, renderer=pydoc.plaintext)
    for method in ("record", "stop_when", "go", "override", "release", "reset", "hold", "step", "at", "when"):
        assert method in text
    assert "Releases the GIL" in text
    assert "CNGRATE" in pydoc.render_doc(arfds.Run.record, renderer=pydoc.plaintext)
    assert "DiagramError" in arfds.load.__doc__

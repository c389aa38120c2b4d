"""examples/python run as written (small sizes), and the notebook's code cells too."""
import json
import os
import subprocess
import sys

import pytest

from conftest import SANITIZED, SRC

EX = os.path.join(SRC, "examples", "python")
pytestmark = pytest.mark.skipif(SANITIZED, reason="examples: Release build only (the API is tested under the sanitizers)")


def run(args, cwd):
    r = subprocess.run([sys.executable] + args, cwd=cwd, capture_output=True, text=True, env=os.environ)
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_nominal_plot(tmp_path):
    out = run([os.path.join(EX, "nominal_plot.py"), str(tmp_path / "n.png")], tmp_path)
    assert "stop 'interface'" in out
    assert (tmp_path / "n.png").stat().st_size > 10000


def test_gain_sweep(tmp_path):
    out = run([os.path.join(EX, "gain_sweep.py"), "2"], tmp_path)
    lines = out.splitlines()
    assert lines[0].split()[:3] == ["GCL", "stop", "t_s"]
    assert len(lines) == 3 and all("interface" in l for l in lines[1:])


def test_dispersion_histogram(tmp_path):
    run([os.path.join(EX, "dispersion_histogram.py"), "2", str(tmp_path / "h.png")], tmp_path)
    assert (tmp_path / "h.png").stat().st_size > 5000


def test_pause_and_step(tmp_path):
    lines = run([os.path.join(EX, "pause_and_step.py")], tmp_path).splitlines()
    assert lines[0].startswith("t = 400.00 s:") and lines[0].endswith("paused True")
    assert [l.split()[2] for l in lines[1:6]] == ["400.20", "400.40", "400.60", "400.80", "401.00"]
    assert lines[6].startswith("stop 'interface' at t = 1877.") and lines[6].endswith("finished True")


def test_notebook_cells_run(tmp_path):
    with open(os.path.join(EX, "nominal.ipynb")) as f:
        nb = json.load(f)
    code = "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "code")
    script = tmp_path / "nb.py"
    script.write_text("import matplotlib\nmatplotlib.use('Agg')\n" + code + "\nassert res.summary['stop_reason'] == 'interface'\n")
    run([str(script)], EX)

"""`pip install --no-build-isolation ./python` offline, into a venv with the system's site
packages: the package installs and flies from there. The module packaged is the one this build
made (ARFDS_PIP_PREBUILT, python/setup.py), so that the test builds nothing; the CMake build
that setup.py otherwise drives is the same target (docs/python.md gives its time)."""
import os
import re
import subprocess
import sys

import pytest

import arfds
from conftest import SANITIZED, SRC


@pytest.mark.skipif(SANITIZED, reason="the Release build runs it (pip under the sanitizer runtimes is slow)")
def test_pip_install_into_a_venv(tmp_path):
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", "--without-pip", str(venv)], check=True)
    py = str(venv / "bin" / "python")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["ARFDS_PIP_PREBUILT"] = arfds._arfds.__file__
    env["ARFDS_PIP_BUILD_DIR"] = str(tmp_path / "build")
    # Debian's pip (a system site package), no index: nothing can be downloaded.
    r = subprocess.run([py, "-m", "pip", "install", "--no-build-isolation", "--no-index", "--no-deps",
                        os.path.join(SRC, "python")], env=env, capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr
    # setup.py's scratch folders are in ARFDS_PIP_BUILD_DIR, not in the source tree.
    assert not os.path.exists(os.path.join(SRC, "python", "build"))
    assert not os.path.exists(os.path.join(SRC, "python", "arfds.egg-info"))
    with open(os.path.join(SRC, "CMakeLists.txt")) as f:
        version = re.search(r"project\(arfds VERSION ([0-9.]+)", f.read()).group(1)
    show = subprocess.run([py, "-m", "pip", "show", "arfds"], env=env, capture_output=True, text=True, check=True).stdout
    assert f"Version: {version}" in show and "Requires: numpy" in show
    # Imported from the venv (no PYTHONPATH), it flies x' = -x: Heun's x_n after 25 steps.
    code = (
        "import arfds, os, sys\n"
        "assert arfds.__file__.startswith(sys.prefix), arfds.__file__\n"
        f"m = arfds.load({os.path.join(os.path.dirname(__file__), 'data', 'growth.yaml')!r})\n"
        "r = m.run(steps_per_second=25, scheme='RK2'); r.record(['x'], every=0)\n"
        "print(repr(r.go(1.0).history['x'][-1]))\n"
    )
    out = subprocess.run([py, "-c", code], env=env, capture_output=True, text=True, cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    h = 0.04
    assert float(out.stdout) == pytest.approx((1 - h + h * h / 2) ** 25, rel=1e-14)

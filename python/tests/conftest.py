import os
import subprocess

import pytest

SRC = os.environ.get("ARFDS_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
ARFDS = os.environ.get("ARFDS_BINARY", os.path.join(SRC, "build", "arfds"))
WORK = os.environ.get("ARFDS_TEST_WORK", os.path.join(os.getcwd(), "python-tests"))
DATA = os.path.join(os.path.dirname(__file__), "data")
ORBITER = os.path.join(SRC, "models", "orbiter", "orbiter.yaml")
NOMINAL = os.path.join(SRC, "scenarios", "nominal_entry.lua")
SANITIZED = os.environ.get("ARFDS_SANITIZED") == "1"


@pytest.fixture(scope="session")
def orbiter():
    import arfds

    return arfds.load(ORBITER)


@pytest.fixture(scope="session")
def cli_nominal():
    """The nominal entry flown by `arfds run` (the reference for bit-for-bit checks)."""
    out = os.path.join(WORK, "cli_nominal")
    subprocess.run([ARFDS, "run", NOMINAL, "--out", out, "--quiet"], check=True)
    return os.path.join(out, "nominal")


def recorded_signals(cli_folder):
    """The signals scenarios/nominal_entry.lua records, from its manifest."""
    import json

    with open(os.path.join(cli_folder, "manifest.json")) as f:
        return json.load(f)["recorded_signals"]


def interface(run):
    """nominal_entry.lua's stop conditions: the interface (h < 70,000 ft and V < 1,500 ft/s)
    and impact."""
    run.stop_when("interface", {"all": [{"signal": "h_ft", "below": 70000},
                                        {"signal": "V_fps", "below": 1500, "scale": 47}]})
    run.stop_when("impact", signal="h_ft", below=0)

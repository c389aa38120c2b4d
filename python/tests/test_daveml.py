"""The module includes the `daveml` block type: models built from DAVE-ML files (models/brick)
load and fly from Python."""
import os
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import arfds
from conftest import SRC

BRICK = os.path.join(SRC, "models", "brick", "brick.yaml")


def dml_initial_values(path):
    """varID -> initialValue of a DAVE-ML file's variableDefs, read here with ElementTree."""
    root = ET.parse(path).getroot()
    out = {}
    for v in root.iter():
        if v.tag.split("}")[-1] == "variableDef" and v.get("initialValue") is not None:
            out[v.get("varID")] = float(v.get("initialValue"))
    return out


def test_brick_loads_with_its_dml_values():
    m = arfds.load(BRICK)
    assert "inertia.XMASS" in m.signals and "aero.CD" in m.signals
    inertia = dml_initial_values(os.path.join(SRC, "models", "brick", "brick_inertia.dml"))
    aero = dml_initial_values(os.path.join(SRC, "models", "brick", "brick_aero.dml"))
    run = m.run(params={"body.ic_height_ft": 30000.0})
    run.hold()
    for k in ("XMASS", "XIXX", "XIYY", "XIZZ"):
        assert run.get("inertia." + k) == inertia[k]
    assert run.get("aero.CD") == aero["CD"] and run.get("aero.SWING") == aero["SWING"]


def test_torque_free_brick_keeps_its_energy_and_momentum():
    # AERO = 0: no moment on the brick, so its rotational kinetic energy and the magnitude of
    # its angular momentum (diagonal inertia, rates relative to inertial space) stay constant.
    m = arfds.load(BRICK)
    run = m.run(steps_per_second=100, scheme="RK4", params={
        "AERO": 0.0, "body.ic_height_ft": 30000.0,
        "body.ic_p_deg_s": 10.0, "body.ic_q_deg_s": 20.0, "body.ic_r_deg_s": 30.0})
    w = ["body.p_rad_s", "body.q_rad_s", "body.r_rad_s"]
    run.record(w + ["inertia.XIXX", "inertia.XIYY", "inertia.XIZZ"], every=0)
    run.go(5.0)
    res = run.finish()
    p, q, r = (res.history[n] for n in w)
    I = [res.history["inertia." + k] for k in ("XIXX", "XIYY", "XIZZ")]
    energy = 0.5 * (I[0] * p ** 2 + I[1] * q ** 2 + I[2] * r ** 2)
    momentum = np.sqrt((I[0] * p) ** 2 + (I[1] * q) ** 2 + (I[2] * r) ** 2)
    assert len(res) == 501
    assert np.ptp(p) > 1e-3  # the rates do change (the brick tumbles)
    np.testing.assert_allclose(energy, energy[0], rtol=1e-9)
    np.testing.assert_allclose(momentum, momentum[0], rtol=1e-9)

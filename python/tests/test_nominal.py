"""The nominal entry flown from Python is the CLI's, bit for bit."""
import os

import numpy as np

import arfds
from conftest import NOMINAL, interface, recorded_signals


def read_csv_exact(path):
    with open(path) as f:
        header = f.readline().rstrip("\n").split(",")
        rows = [[float(x) for x in line.split(",")] for line in f if line.strip()]
    return header, np.array(rows)


# scenarios/nominal_entry.lua flies the listing profile (scenarios/regression/lib/profiles.lua).
LISTING = {"ATMOS3": 1, "PASTL0": 1}


def test_nominal_from_python_is_bit_identical_to_arfds_run(orbiter, cli_nominal, tmp_path):
    names = recorded_signals(cli_nominal)
    run = orbiter.run(name="nominal", steps_per_second=25, scheme="RK2", params=LISTING,
                      out=str(tmp_path / "nominal"))
    run.record(names)
    interface(run)
    res = run.go(3000)
    assert res.summary["stop_reason"] == "interface"
    header, ref = read_csv_exact(os.path.join(cli_nominal, "record.csv"))
    assert res.columns == ["t"] + names
    assert res.array.shape == ref.shape
    # Every bit of every value (NaN-free; compared as integers).
    assert np.array_equal(res.array.view(np.uint64), ref.view(np.uint64))
    # The record.csv Python writes is the CLI's, byte for byte.
    with open(os.path.join(cli_nominal, "record.csv"), "rb") as a, open(tmp_path / "nominal" / "record.csv", "rb") as b:
        assert a.read() == b.read()
    # Units as the CSV header gives them.
    for h, n in zip(header[1:], names):
        assert h == f"{n} [{res.units[n]}]"


def test_run_scenario_nominal_equals_cli(cli_nominal, tmp_path):
    out = tmp_path / "scen"
    res = arfds.run_scenario(NOMINAL, out=str(out))
    assert isinstance(res, arfds.ScenarioResult)
    assert list(res.runs) == ["nominal"]
    _, ref = read_csv_exact(os.path.join(cli_nominal, "record.csv"))
    assert np.array_equal(res.history["h_ft"], ref[:, 1])
    assert np.array_equal(res["nominal"].array.view(np.uint64), ref.view(np.uint64))
    with open(os.path.join(cli_nominal, "record.csv"), "rb") as a, open(out / "nominal" / "record.csv", "rb") as b:
        assert a.read() == b.read()
    assert res.summary["stop_reason"] == "interface"
    assert res.value["h_ft"] == res.summary["values"]["h_ft"]
    ev = res.events
    assert (ev.kind == "script").sum() > 10  # guidance phases and RCS jets logged by the script
    df = res.to_pandas()
    assert df.attrs["units"]["h_ft"] == "ft"
    # out=None: a temporary folder, removed.
    res2 = arfds.run_scenario(NOMINAL)
    assert res2.out_dir is None and np.array_equal(res2.history["V_fps"], res.history["V_fps"])


def test_every_step_history_to_pandas(orbiter):
    # 47,000 rows x 70 signals: the frame holds the same values as the arrays.
    names = sorted(n for n, u in orbiter.signals.items() if u != "-")[:70]
    assert len(names) == 70
    run = orbiter.run(steps_per_second=25, scheme="RK2")
    run.record(names, every=0)
    interface(run)
    res = run.go(3000)
    df = res.to_pandas()
    assert df.shape == (len(res), 71) and len(res) > 45000
    assert np.array_equal(df[names[0]].to_numpy(), res.history[names[0]])
    assert df.attrs["units"][names[0]] == orbiter.signals[names[0]]

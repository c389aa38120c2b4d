"""run_scenario's errors, and montecarlo's runs table (the CLI's runs.csv, as a DataFrame)."""
import os
import subprocess

import numpy as np
import pandas as pd
import pytest

import arfds
from conftest import ARFDS, DATA, SRC

STUDY = os.path.join(SRC, "scenarios", "dispersions", "entry_dispersions.lua")


def test_scenario_error_has_file_and_line():
    with pytest.raises(arfds.ScenarioError) as e:
        arfds.run_scenario(os.path.join(DATA, "fails.lua"))
    assert not isinstance(e.value, arfds.RunFault)
    assert "fails.lua:4" in str(e.value) and "no_such_signal" in str(e.value)


def test_scenario_fault_is_a_run_fault(tmp_path):
    with pytest.raises(arfds.RunFault) as e:
        arfds.run_scenario(os.path.join(DATA, "growth_fault.lua"), out=str(tmp_path / "f"))
    assert e.value.signal in ("g.y", "x.y") and e.value.block in ("g", "x")
    assert e.value.t is not None
    # The faulted run's files up to its last finite state are kept (as the CLI keeps them).
    assert (tmp_path / "f" / "blowup" / "record.csv").exists()


def test_run_scenario_argument_errors():
    with pytest.raises(FileNotFoundError):
        arfds.run_scenario(os.path.join(DATA, "no_such.lua"))
    with pytest.raises(TypeError):
        arfds.run_scenario(12)
    with pytest.raises(ValueError):
        arfds.run_scenario(os.path.join(DATA, "fails.lua"), time_limit=-1)


def test_montecarlo_runs_table_equals_cli(tmp_path):
    cli = tmp_path / "cli"
    subprocess.run([ARFDS, "montecarlo", STUDY, "--runs", "2", "--seed", "1", "--jobs", "2",
                    "--out", str(cli), "--quiet", "--no-plot"], check=True)
    df = arfds.montecarlo(STUDY, runs=2, seed=1, jobs=2, out=str(tmp_path / "py"))
    ref = pd.read_csv(cli / "runs.csv", float_precision="round_trip")
    assert list(df["run"]) == [0, 1]
    pd.testing.assert_frame_equal(df, ref, check_exact=True)
    with open(cli / "runs.csv", "rb") as a, open(tmp_path / "py" / "runs.csv", "rb") as b:
        assert a.read() == b.read()
    assert "summary" in df.attrs and df.attrs["out_dir"] == str(tmp_path / "py")
    # out=None: a temporary folder; the same rows.
    again = arfds.montecarlo(STUDY, runs=2, seed=1, jobs=1)
    pd.testing.assert_frame_equal(again, ref, check_exact=True)


def test_montecarlo_argument_errors():
    with pytest.raises(TypeError):
        arfds.montecarlo(STUDY, runs=2.5, seed=1)
    with pytest.raises(ValueError):
        arfds.montecarlo(STUDY, runs=2, seed=-1)
    with pytest.raises(ValueError):
        arfds.montecarlo(STUDY, runs=0, seed=1)
    with pytest.raises(ValueError):
        arfds.montecarlo(STUDY, runs=2, seed=1, only=[5])
    with pytest.raises(arfds.ScenarioError):
        arfds.montecarlo(os.path.join(DATA, "fails.lua"), runs=1, seed=1)

"""Lua scenarios and Monte Carlo dispersion studies, run by the engine with the GIL released."""
import json
import os
import re
import shutil
import tempfile

from . import _arfds
from ._errors import DiagramError, RunFault, ScenarioError
from ._results import ScenarioResult, read_run


def _fault_fields(msg):
    t = re.search(r"t = ([-+0-9.eE]+(?:inf|nan)?) s", msg)
    sig = re.search(r"signal '([^']*)'", msg)
    blk = re.search(r"block '([^']*)'", msg)
    return (float(t.group(1)) if t else None, sig.group(1) if sig else None, blk.group(1) if blk else None)


def _script(path):
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"the scenario must be a path, not {type(path).__name__}")
    if not os.path.isfile(path):
        raise FileNotFoundError(f"no scenario file '{os.fspath(path)}'")
    return os.path.abspath(path)


def run_scenario(script, out=None, quiet=True, time_limit=0.0):
    """run_scenario(script, out=None, quiet=True, time_limit=0.0) -> ScenarioResult

    Run a Lua scenario as `arfds run SCRIPT --out OUT` does (the same files, bit for bit),
    and read its runs back: each run's Result (history, to_pandas(), events, summary) and
    the script's return value. out=None: a temporary folder, removed afterwards. quiet:
    silence the script's print(). time_limit: wall-clock seconds for the script (0 = none).

    Raises ScenarioError (the script's error, file:line and traceback), RunFault (a run's
    NaN/Inf; the runs up to it are kept in out when out is given), KeyboardInterrupt on
    Ctrl-C (the run stops between two steps; nothing is written).
    """
    script = _script(script)
    tmp = None
    if out is None:
        tmp = tempfile.mkdtemp(prefix="arfds-")
        where = os.path.join(tmp, "out")
    else:
        where = os.path.abspath(out)
    try:
        d = _arfds._run_scenario(script, where, bool(quiet), float(time_limit))
        if d["interrupted"]:
            raise KeyboardInterrupt
        if d["exit_code"] != 0 and not d["partial_output"]:
            msg = d["error"] or "\n".join(d["problems"]) or "the scenario failed"
            if d["exit_code"] == 3 and "error:" in msg:
                raise DiagramError(msg)
            raise ScenarioError(msg)
        runs = {}
        for r in d["runs"]:
            summary = {k: r[k] for k in ("stop_reason", "t", "interpolated", "steps", "overruns", "values",
                                         "table_clamps")}
            summary["run"] = r["name"]
            summary["interrupted"] = False
            runs[r["name"]] = read_run(os.path.join(where, r["name"]), summary)
        if d["partial_output"]:
            t, sig, blk = _fault_fields(d["error"])
            raise RunFault(d["error"], t, sig, blk, None)
        value = json.loads(d["results_json"]) if d["results_json"] else None
        return ScenarioResult(runs, value, None if tmp else where)
    finally:
        if tmp:
            shutil.rmtree(tmp, ignore_errors=True)


def montecarlo(script, runs, seed, jobs=2, out=None, only=None, quiet=True):
    """montecarlo(script, runs, seed, jobs=2, out=None, only=None, quiet=True) -> DataFrame

    A dispersion study (docs/montecarlo.md) as `arfds montecarlo SCRIPT --runs N --seed S
    --jobs J` runs it, on `jobs` threads with the GIL released. Returns the runs table
    (runs.csv: run, ok, reason, the dispersed inputs, the metrics) as a DataFrame;
    df.attrs["summary"] is summary.json, df.attrs["out_dir"] the study folder (None when
    out=None: a temporary folder, removed). Run k's inputs come from (seed, k) alone.
    """
    script = _script(script)
    for name, v in (("runs", runs), ("seed", seed), ("jobs", jobs)):
        if isinstance(v, bool) or not isinstance(v, int):
            raise TypeError(f"montecarlo: {name} must be an int, not {type(v).__name__}")
        if v < 0 or v >= 2 ** 64:
            raise ValueError(f"montecarlo: {name} must be in 0 .. 2^64-1, not {v}")
    if jobs > 1024:
        raise ValueError(f"montecarlo: jobs must be at most 1024, not {jobs}")
    only = list(only or [])
    tmp = None
    if out is None:
        tmp = tempfile.mkdtemp(prefix="arfds-mc-")
        where = os.path.join(tmp, "study")
    else:
        where = os.path.abspath(out)
    try:
        d = _arfds._montecarlo(script, runs, seed, jobs, where, only, bool(quiet))
        if d["exit_code"] != 0:
            raise ScenarioError(d["error"] or "the study failed")
        import pandas as pd

        df = pd.read_csv(os.path.join(where, "runs.csv"), float_precision="round_trip")
        summary = os.path.join(where, "summary.json")
        if os.path.exists(summary):
            with open(summary) as f:
                df.attrs["summary"] = json.load(f)
        df.attrs["out_dir"] = None if tmp else where
        return df
    finally:
        if tmp:
            shutil.rmtree(tmp, ignore_errors=True)

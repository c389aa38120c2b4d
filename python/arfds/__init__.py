"""arfds from Python: load diagrams, fly runs and Lua scenarios, dispersion studies.

    import arfds
    m = arfds.load("models/orbiter/orbiter.yaml")
    res = arfds.run_scenario("scenarios/nominal_entry.lua")   # or m.run(...) ... .go(3000)

load(file) -> Model            Model.parameters, .signals, .check(), .run(...) -> Run
Run: record, report, set, get, override, release, at, every, when, on_change,
     stop_when, stop, log, reset, hold, step(n), go(t_max) -> Result, finish()
     (go() and step() pause at their limit; the next go() or step() carries on)
Result: history (NumPy arrays), array, to_pandas(), events, summary
run_scenario(script, out=None) -> ScenarioResult
montecarlo(script, runs, seed, jobs=2, out=None) -> pandas DataFrame (the runs table)
Ctrl-C stops go(), step(), run_scenario() and montecarlo() in any thread (KeyboardInterrupt).
Exceptions: DiagramError, ScenarioError, RunFault (and TypeError, KeyError, ValueError).
docs/python.md has the whole API.
"""
from ._errors import DiagramError, Error, RunFault, ScenarioError
from ._results import Parameter, Result, ScenarioResult
from ._arfds import Model, Run, load, version
from ._studies import montecarlo, run_scenario

__version__ = version
__all__ = ["load", "Model", "Run", "Result", "ScenarioResult", "Parameter", "run_scenario",
           "montecarlo", "DiagramError", "ScenarioError", "RunFault", "Error"]

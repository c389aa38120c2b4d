"""What a run leaves: its history as NumPy arrays, as a pandas DataFrame, its events and summary."""
import collections

import numpy as np

Parameter = collections.namedtuple("Parameter", ["value", "unit", "meaning"])
Parameter.__doc__ = "A run parameter: its value (the diagram's default), unit and meaning."


class Result:
    """The result of one run (Run.go, or one run of run_scenario).

    history   dict signal name -> 1-D float64 NumPy array, "t" (s) first; views into one
              2-D array (`array`), no copy of the recorder's memory
    array     the 2-D float64 array, one row per recorded step: t, then the signals
    columns   ["t", signal names...] (plain names, as given to record())
    units     dict name -> unit ("s" for t; "-" for a signal without one, as record.csv)
    events    the event log as a DataFrame: t, kind, text, values (dict)
    summary   dict: run, stop_reason, paused, t (s), interpolated, steps, overruns, values
              (the recorded, reported and stop signals at the stop), table_clamps (None
              while paused), interrupted
    """

    def __init__(self, array, columns, units, events, summary):
        self.array = array
        self.columns = list(columns)
        self.units = dict(zip(self.columns, units))
        self._events = events
        self.summary = summary
        self.history = {c: array[:, i] for i, c in enumerate(self.columns)}

    def __getitem__(self, name):
        """result[name]: that signal's history (a NumPy array)."""
        return self.history[name]

    def __len__(self):
        return self.array.shape[0]

    @property
    def events(self):
        import pandas as pd

        return pd.DataFrame(self._events, columns=["t", "kind", "text", "values"])

    def to_pandas(self, index=None):
        """The history as a DataFrame: plain signal names as columns ("t" among them, or the
        index when index="t"), units in df.attrs["units"] (name -> unit)."""
        import pandas as pd

        df = pd.DataFrame(self.array, columns=self.columns, copy=False)
        if index is not None:
            df = df.set_index(index)
        df.attrs["units"] = dict(self.units)
        df.attrs["run"] = self.summary.get("run")
        return df

    def __repr__(self):
        s = self.summary
        return (f"<arfds.Result run '{s.get('run')}': {len(self)} rows x {len(self.columns) - 1} signals, "
                f"stop '{s.get('stop_reason')}' at t = {s.get('t')} s>")


class ScenarioResult:
    """What run_scenario leaves: each run's Result (`runs`, by run name, in the order the
    script made them), the script's return value (`value`), and the output folder
    (`out_dir`, None when it was a temporary one). history, to_pandas(), events and summary
    are the last run's (the only one, in most scenarios)."""

    def __init__(self, runs, value, out_dir):
        self.runs = runs
        self.value = value
        self.out_dir = out_dir

    def __getitem__(self, name):
        return self.runs[name]

    def _last(self):
        if not self.runs:
            raise KeyError("the scenario made no run")
        return list(self.runs.values())[-1]

    @property
    def history(self):
        return self._last().history

    @property
    def events(self):
        return self._last().events

    @property
    def summary(self):
        return self._last().summary

    def to_pandas(self, index=None):
        return self._last().to_pandas(index)

    def __repr__(self):
        return f"<arfds.ScenarioResult runs {list(self.runs)}>"


def _split_header(h):
    """'name [unit]' -> (name, unit); a header without a unit (record columns=) -> (header, '-')."""
    if h.endswith("]") and " [" in h:
        i = h.rindex(" [")
        return h[:i], h[i + 2:-1]
    return h, "-"


def read_run(folder, summary):
    """A Result from a run's folder (record.csv, events.jsonl), as `arfds run` wrote it. The
    CSV's %.17g values are read back exactly (each is the shortest text of its double)."""
    import json
    import os

    rec = os.path.join(folder, "record.csv")
    if os.path.exists(rec):
        with open(rec) as f:
            header = f.readline().rstrip("\n").split(",")
            rows = [[float(x) for x in line.split(",")] for line in f if line.strip()]
        names, units = zip(*[_split_header(h) for h in header])
        names = ["t"] + list(names[1:])
        arr = np.array(rows, dtype=np.float64).reshape(len(rows), len(header))
    else:
        names, units, arr = ["t"], ["s"], np.zeros((0, 1))
    events = []
    ev = os.path.join(folder, "events.jsonl")
    if os.path.exists(ev):
        with open(ev) as f:
            for line in f:
                if line.strip():
                    e = json.loads(line)
                    events.append((e.get("t"), e.get("kind"), e.get("text"), e.get("values", {})))
    return Result(arr, names, units, events, summary)

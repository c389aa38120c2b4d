"""The exceptions arfds raises (besides TypeError, KeyError and ValueError for a wrong type,
an unknown name, or a NaN or out-of-range value)."""


class Error(Exception):
    """Base class of arfds's own exceptions."""


class DiagramError(Error):
    """A diagram (or a table or vehicle file it reads) is wrong.

    str(e) lists every problem found, one per line, each as ``file:line:column: error: ...``.
    ``e.problems`` is a list of dicts with keys file, line, column, block, message, text;
    ``e.file`` and ``e.line`` are the first problem's.
    """

    def __init__(self, message, problems=None):
        super().__init__(message)
        self.problems = list(problems or [])
        first = self.problems[0] if self.problems else {}
        self.file = first.get("file")
        self.line = first.get("line")


class ScenarioError(Error):
    """A run or a scenario cannot go on: a misuse of a run (a parameter set after reset, a
    record that is not a whole number of steps), a Lua scenario's error (``file:line:`` and
    a traceback), a stop condition that gave NaN."""


class RunFault(ScenarioError):
    """A signal or state became NaN or infinite during a run.

    ``e.t`` (s), ``e.signal`` and ``e.block`` (the block that produced it, the culprit) are
    taken from the engine's message (None where it has none); ``e.result`` is the run's
    Result up to its last finite state (None from run_scenario).
    """

    def __init__(self, message, t=None, signal=None, block=None, result=None):
        super().__init__(message)
        self.t = t
        self.signal = signal
        self.block = block
        self.result = result

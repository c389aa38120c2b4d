#!/usr/bin/python3
"""Where the CPU time of a whole `arfds run` of the nominal entry goes (docs/verification.md,
"Loading and the whole process"). Runs, as separate processes, the nominal scenario and
variants of it with one more part taken away each time, and prints each one's CPU time
(user + system of the process) in milliseconds, with the differences:

  bench/whole_process.py ARFDS SOURCE_DIR [--runs 8] [--json]

  version          `arfds --version`: a process that loads nothing
  load             a scenario that only loads the orbiter
  stops            the nominal's run with its two stop conditions, nothing recorded
  + events         the event log (on_change, when) added
  + record.csv     the print list added (run:record)
  + steps.f64      the run report's channels added (run:report): the nominal as written

Every scenario is run with `--no-plot --quiet`. The variants are cut from
scenarios/nominal_entry.lua itself (so they follow it) and written into a copy of the
scenarios folder beside a link to the models; a part that cannot be found is an error.
Each variant's output is checked (the files it must and must not write), and every run
must exit 0. Pin it for steadier figures: `taskset -c 1 bench/whole_process.py ...`.
"""
import argparse
import json
import os
import shutil
import statistics
import sys
import tempfile


# What a variant may take away: each of these belongs to one part.
RUN_CALLS = ["run:record", "run:report", "run:on_change", "run:when", "run:stop_when", "run:go"]


def cut(text, start, end, what, through_end=False, allow=()):
    """text without the part from `start` to the next `end` (and `end` too if through_end).
    The part must hold no run call but its own (`start`'s, or those in `allow`), so a
    changed layout of the scenario is an error here rather than a variant that lost more
    than its name says."""
    a = text.find(start)
    if a < 0:
        sys.exit(f"whole_process: nominal_entry.lua has no {what} (looked for {start!r})")
    b = text.find(end, a + len(start))
    if b < 0:
        sys.exit(f"whole_process: nominal_entry.lua: the end of the {what} not found ({end!r})")
    b += len(end) if through_end else 0
    calls = [c for c in RUN_CALLS if c in text[a:b] and not start.startswith(c) and c not in allow]
    if calls:
        sys.exit(f"whole_process: nominal_entry.lua: the {what} also holds {', '.join(calls)}")
    return text[:a] + text[b:]


def variants(nominal):
    """(name, scenario text or None for --version, files it writes, files it must not)."""
    # The summary line reads recorded signals; the variants end with the result alone.
    bare = cut(nominal, "print(string.format(", "return result", "summary print")
    no_report = cut(bare, "run:report{", "\n}\n", "run:report call", through_end=True)
    no_record = cut(no_report, "run:record{", "\n", "run:record call")
    stops = cut(no_record, "-- Event log", "-- Stop at the interface", "event log section",
                allow=("run:on_change", "run:when"))
    model_line = nominal.find("local model = arfds.load(")
    if model_line < 0:
        sys.exit("whole_process: nominal_entry.lua does not load a model with arfds.load")
    load = nominal[:nominal.index("\n", model_line) + 1]
    run_files = ["manifest.json", "events.jsonl"]
    no_files = ["nominal/record.csv", "nominal/steps.f64"]
    return [
        ("version", None, [], []),
        ("load", load, [], ["nominal/manifest.json"]),
        ("stops", stops, ["nominal/" + f for f in run_files], no_files),
        ("+ events", no_record, ["nominal/" + f for f in run_files], no_files),
        ("+ record.csv", no_report, ["nominal/record.csv"], ["nominal/steps.f64"]),
        ("+ steps.f64", nominal, ["nominal/record.csv", "nominal/steps.f64"], []),
    ]


def cpu_ms(cmd, err_file):
    """The CPU time of one run of cmd: posix_spawn (no copy of this Python process to
    account for) and wait4, which gives the child's own resource use."""
    actions = [(os.POSIX_SPAWN_OPEN, 1, os.devnull, os.O_WRONLY, 0),
               (os.POSIX_SPAWN_OPEN, 2, err_file, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)]
    pid = os.posix_spawn(cmd[0], cmd, os.environ, file_actions=actions)
    _, status, ru = os.wait4(pid, 0)
    if os.waitstatus_to_exitcode(status) != 0:
        with open(err_file) as f:
            sys.exit(f"whole_process: {' '.join(cmd)} exited {os.waitstatus_to_exitcode(status)}:\n{f.read()}")
    return (ru.ru_utime + ru.ru_stime) * 1e3


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("arfds")
    ap.add_argument("src")
    ap.add_argument("--runs", type=int, default=8, help="runs of each variant, 1 to 1000")
    ap.add_argument("--json", action="store_true", help="print JSON instead of a table")
    a = ap.parse_args()
    if not 1 <= a.runs <= 1000:
        ap.error(f"--runs must be 1 to 1000, got {a.runs}")
    arfds = os.path.abspath(a.arfds)
    src = os.path.abspath(a.src)
    if not os.access(arfds, os.X_OK) or not os.path.isfile(arfds):
        sys.exit(f"whole_process: {a.arfds}: not an executable file")
    try:
        with open(os.path.join(src, "scenarios", "nominal_entry.lua")) as f:
            nominal = f.read()
    except OSError as e:
        sys.exit(f"whole_process: {a.src} is not an arfds source folder: {e}")
    rows = []
    with tempfile.TemporaryDirectory(prefix="arfds-whole-") as tmp:
        scen = os.path.join(tmp, "scenarios")
        shutil.copytree(os.path.join(src, "scenarios"), scen,
                        ignore=shutil.ignore_patterns("expected", "*.csv"))
        os.symlink(os.path.join(src, "models"), os.path.join(tmp, "models"))
        for i, (name, text, must, must_not) in enumerate(variants(nominal)):
            out = os.path.join(tmp, f"out{i}")
            if text is None:
                cmd = [arfds, "--version"]
            else:
                path = os.path.join(scen, f"whole_process_{i}.lua")
                with open(path, "w") as f:
                    f.write(text)
                cmd = [arfds, "run", path, "--no-plot", "--quiet", "--out", out]
            ms = [cpu_ms(cmd, os.path.join(tmp, "stderr.txt")) for _ in range(a.runs)]
            for p in must:
                if not os.path.isfile(os.path.join(out, p)):
                    sys.exit(f"whole_process: variant '{name}' wrote no {p}")
            for p in must_not:
                if os.path.exists(os.path.join(out, p)):
                    sys.exit(f"whole_process: variant '{name}' wrote {p}, which it should not")
            rows.append({"variant": name, "median_ms": statistics.median(ms),
                         "min_ms": min(ms), "max_ms": max(ms)})
    for prev, row in zip([None] + rows[:-1], rows):
        row["added_ms"] = row["median_ms"] - prev["median_ms"] if prev else row["median_ms"]
    if a.json:
        print(json.dumps({"runs": a.runs, "rows": rows}, indent=1))
        return
    print(f"CPU time (user + system), {a.runs} runs each, ms")
    print(f"{'':14} {'median':>8} {'min':>8} {'max':>8} {'added':>8}")
    for r in rows:
        print(f"{r['variant']:14} {r['median_ms']:8.1f} {r['min_ms']:8.1f} {r['max_ms']:8.1f} "
              f"{r['added_ms']:8.1f}")


if __name__ == "__main__":
    main()

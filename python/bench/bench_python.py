"""Benchmarks of the Python module (figures in docs/python.md, "Speed"):

1. the nominal entry flown through Python as bench/bench_nominal.cpp flies it (25 steps/s,
   RK2, ten signals recorded at 1 Hz into memory, to the interface): the median of the
   CPU times (time.thread_time: go() runs on the calling thread) and wall times of go(), to
   compare with bench_nominal's BM_NominalEntry (its "CPU" and "Time" columns);
2. to_pandas() of an every-step nominal history (about 47,000 rows x 70 signals).

    PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_python.py [repeats]
"""
import os
import statistics
import sys
import time

import arfds

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
NAMES = ["h_ft", "V_fps", "phase", "range_nmi", "qbar_psf", "body.alpha_deg", "body.phi_deg",
         "body.beta_deg", "guidance.alpha_cmd_deg", "guidance.bank_cmd_deg"]


def nominal(model, names, every):
    run = model.run(steps_per_second=25, scheme="RK2")
    run.record(names, every=every)
    run.stop_when("interface", {"all": [{"signal": "h_ft", "below": 70000},
                                        {"signal": "V_fps", "below": 1500}]})
    run.stop_when("impact", signal="h_ft", below=0)
    return run


def main(repeats=15):
    model = arfds.load(os.path.join(ROOT, "models", "orbiter", "orbiter.yaml"))
    times, cpu = [], []
    for _ in range(repeats):
        run = nominal(model, NAMES, 1.0)
        c0, t0 = time.thread_time(), time.perf_counter()
        res = run.go(3000)
        times.append(time.perf_counter() - t0)
        cpu.append(time.thread_time() - c0)
    steps = res.summary["steps"]
    print(f"nominal via Python go(): CPU median {statistics.median(cpu) * 1e3:.1f} ms (min "
          f"{min(cpu) * 1e3:.1f}), wall median {statistics.median(times) * 1e3:.1f} ms, over {repeats} "
          f"runs ({steps} steps, {len(res)} rows)")

    t0 = time.perf_counter()
    import pandas  # noqa: F401  (once per process; not part of to_pandas())

    print(f"import pandas: {(time.perf_counter() - t0) * 1e3:.0f} ms (once)")
    names = sorted(n for n, u in model.signals.items() if u != "-")[:70]
    res = nominal(model, names, 0).go(3000)
    pt = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        df = res.to_pandas()
        pt.append(time.perf_counter() - t0)
    print(f"to_pandas() of {df.shape[0]} rows x {df.shape[1] - 1} signals: median "
          f"{statistics.median(pt) * 1e3:.2f} ms, max {max(pt) * 1e3:.2f} ms")
    t0 = time.perf_counter()
    df.sum()
    print(f"(df.sum() after it: {(time.perf_counter() - t0) * 1e3:.2f} ms)")


if __name__ == "__main__":
    main(*[int(a) for a in sys.argv[1:2]])

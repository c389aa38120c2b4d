"""A gain sweep as a DataFrame: the nominal entry flown with the lift-coefficient gain GCL
from 0.9 to 1.1, two runs at a time on Python threads (go() releases the GIL), one row per
run: the interface time, range to go, peak dynamic pressure and RCS fuel.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/gain_sweep.py [n_values]
"""
import os
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pandas as pd

import arfds

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def fly(model, gcl):
    run = model.run(steps_per_second=25, scheme="RK2", params={"GCL": gcl})
    run.record(["qbar_psf", "range_nmi", "rcs.FUELUSE"], every=0)
    run.stop_when("interface", {"all": [{"signal": "h_ft", "below": 70000},
                                        {"signal": "V_fps", "below": 1500, "scale": 47}]})
    run.stop_when("impact", signal="h_ft", below=0)
    res = run.go(3000)
    h = res.history
    return {"GCL": gcl, "stop": res.summary["stop_reason"], "t_s": res.summary["t"],
            "range_nmi": h["range_nmi"][-1], "qbar_peak_psf": float(np.max(h["qbar_psf"])),
            "fuel_lb": h["rcs.FUELUSE"][-1]}


def main(n=5):
    model = arfds.load(os.path.join(ROOT, "models", "orbiter", "orbiter.yaml"))
    gains = np.linspace(0.9, 1.1, int(n))
    with ThreadPoolExecutor(max_workers=2) as pool:
        rows = list(pool.map(lambda g: fly(model, float(g)), gains))
    df = pd.DataFrame(rows)
    print(df.to_string(index=False))
    return df


if __name__ == "__main__":
    main(*sys.argv[1:2])

"""A dispersion study (scenarios/dispersions/entry_dispersions.lua) from Python: the runs
table as a DataFrame and a histogram of the range to go at the interface.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/dispersion_histogram.py [runs] [out.png]
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import arfds

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def main(runs=100, out="dispersion_range.png"):
    df = arfds.montecarlo(os.path.join(ROOT, "scenarios", "dispersions", "entry_dispersions.lua"),
                          runs=int(runs), seed=1, jobs=2)
    ok = df[df["status"] == "ok"]
    col = "range_nmi"  # at the interface (the study's final metrics)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.hist(ok[col], bins=20)
    ax.set_xlabel(col)
    ax.set_ylabel("runs")
    ax.set_title(f"{len(ok)} of {len(df)} runs reached the interface (seed 1)")
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    print(df[["GCL", "GCD", "WEIGHT", col, "peak:qbar_psf"]].describe().to_string())
    return df


if __name__ == "__main__":
    main(*sys.argv[1:3])

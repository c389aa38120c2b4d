"""The nominal entry (scenarios/nominal_entry.lua) flown from Python and plotted with
matplotlib: altitude against velocity, angle of attack and bank against time.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/nominal_plot.py [nominal.png]
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files, no display needed
import matplotlib.pyplot as plt

import arfds

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def main(out="nominal.png"):
    res = arfds.run_scenario(os.path.join(ROOT, "scenarios", "nominal_entry.lua"))
    df = res.to_pandas()
    u = df.attrs["units"]
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.5))
    ax[0].plot(df["V_fps"], df["h_ft"] / 1000.0)
    ax[0].set_xlabel(f"V [{u['V_fps']}]")
    ax[0].set_ylabel("h [kft]")
    ax[0].set_title("altitude-velocity")
    ax[1].plot(df["t"], df["body.alpha_deg"], label="alpha")
    ax[1].plot(df["t"], df["guidance.alpha_cmd_deg"], "--", label="alpha command")
    ax[1].set_xlabel("t [s]")
    ax[1].set_ylabel(f"[{u['body.alpha_deg']}]")
    ax[1].legend()
    ax[2].plot(df["t"], df["body.phi_deg"], label="bank")
    ax[2].plot(df["t"], df["guidance.bank_cmd_deg"], "--", label="bank command")
    ax[2].set_xlabel("t [s]")
    ax[2].legend()
    s = res.summary
    fig.suptitle(f"nominal entry: {s['stop_reason']} at t = {s['t']:.1f} s, "
                 f"range to go {s['values']['range_nmi']:.1f} nmi")
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    print(f"{out}: {len(df)} rows, stop '{s['stop_reason']}' at t = {s['t']:.2f} s")
    return res


if __name__ == "__main__":
    main(*sys.argv[1:2])

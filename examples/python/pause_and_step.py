"""Fly the nominal entry in pieces, as at a console: go to 400 s, look at the state, step
through a second of flight, then go on to the terminal-area interface. Each piece carries on
the same trajectory (a run pauses at go()'s t_max; go() and step() continue it): the result is
the one of a single go(3000), bit for bit (python/tests/test_resume.py).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/pause_and_step.py
"""
import os

import arfds

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))

model = arfds.load(os.path.join(ROOT, "models", "orbiter", "orbiter.yaml"))
run = model.run(steps_per_second=25, scheme="RK2")
run.record(["h_ft", "V_fps", "body.alpha_deg", "body.phi_deg"])
run.stop_when("interface", {"all": [{"signal": "h_ft", "below": 70000},
                                    {"signal": "V_fps", "below": 1500, "scale": 47}]})
run.stop_when("impact", signal="h_ft", below=0)

run.go(400.0)  # paused at t = 400 s
print(f"t = {run.time:.2f} s: h = {run['h_ft']:.0f} ft, V = {run['V_fps']:.0f} ft/s, paused {run.paused}")
for _ in range(5):
    run.step(5)  # five steps (0.2 s) at a time
    print(f"t = {run.time:.2f} s: bank {run['body.phi_deg']:.3f} deg")
res = run.go(3000)  # on to the interface (the stop condition ends the run)
s = res.summary
print(f"stop '{s['stop_reason']}' at t = {s['t']:.2f} s, {len(res)} rows, finished {run.finished}")

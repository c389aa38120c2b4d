#!/usr/bin/python3
"""Command latency of `arfds console` at x1 (docs/console.md, "Speed"): posts N overrides
of the commanded bank during the nominal entry and, for each, compares the step the run
had published just before the POST with the step the override was applied at (from the
change log), and the wall-clock time until the frame that reports it.

  bench/console_latency.py ARFDS SOURCE_DIR [N]
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time
import urllib.request

arfds, src = sys.argv[1], sys.argv[2]
count = int(sys.argv[3]) if len(sys.argv) > 3 else 20
work = tempfile.mkdtemp(prefix="arfds_console_latency_")
server = subprocess.Popen([arfds, "console", os.path.join(src, "scenarios/nominal_entry.lua"), "--out",
                           os.path.join(work, "takes")], stdout=subprocess.PIPE, text=True)
url = None
while not url:
    line = server.stdout.readline()
    if "token=" in line:
        url = line.split()[-1]
base, token = url.split("/?token=")
hello = json.loads(urllib.request.urlopen(base + "/api/hello?token=" + token).read())
client = hello["client"]
latest = {"step": -1}
applied = {}  # override value -> (step, wall time the frame arrived)


def reader():
    with urllib.request.urlopen(base + "/api/stream?token=%s&client=%s" % (token, client)) as r:
        for raw in r:
            line = raw.decode().strip()
            if not line.startswith("data: "):
                continue
            f = json.loads(line[6:])
            latest["step"] = f.get("step", -1)
            for e in f.get("log", []):
                if e["kind"] == "override":
                    applied[e["new"]] = (e["step"], time.time())


threading.Thread(target=reader, daemon=True).start()


def post(cmd):
    req = urllib.request.Request(base + "/api/cmd?token=%s&client=%s" % (token, client), json.dumps(cmd).encode())
    return json.loads(urllib.request.urlopen(req).read())


time.sleep(0.5)
post({"cmd": "operate"})
time.sleep(1.0)
steps, walls = [], []
for k in range(count):
    value = -20.0 - k
    before, t0 = latest["step"], time.time()
    post({"cmd": "override", "name": "guidance.bank_cmd_deg", "value": value})
    while value not in applied and time.time() - t0 < 5:
        time.sleep(0.001)
    step, t1 = applied[value]
    steps.append(step - before)
    walls.append(t1 - t0)
    post({"cmd": "release", "name": "guidance.bank_cmd_deg"})
    time.sleep(0.137)  # not a multiple of the step
server.send_signal(2)
server.wait(20)
shutil.rmtree(work, ignore_errors=True)
print(json.dumps({"commands": count, "steps_after_last_published_step": {"min": min(steps), "max": max(steps)},
                  "wall_to_reported_ms": {"min": round(1000 * min(walls), 1), "median": round(1000 * sorted(walls)[len(walls) // 2], 1),
                                          "max": round(1000 * max(walls), 1)}}, indent=1))

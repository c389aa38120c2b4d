#!/usr/bin/python3
"""Benchmark of `arfds console` with the page open in headless chromium (docs/console.md,
"Speed"). Flies the nominal entry from the page at one speed and prints JSON:

  bench/console_bench.py ARFDS SOURCE_DIR --speed 1            # x1: overruns, server CPU
  bench/console_bench.py ARFDS SOURCE_DIR --speed max --refresh 20   # as fast as possible

server_cpu_s is the console process's user+system CPU over the whole session (load,
reset, the run, the server and its telemetry); sim_cpu_s is `arfds run` of the same
scenario (the simulation itself, with its files); the overhead is their difference over
the wall-clock time of the flight. browser_cpu_s is chromium's (the page), for reference.
"""
import argparse
import json
import os
import resource
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request

import websocket

ap = argparse.ArgumentParser()
ap.add_argument("arfds")
ap.add_argument("src")
ap.add_argument("--speed", default="1")
ap.add_argument("--refresh", default="25")
ap.add_argument("--seconds", type=float, default=0, help="stop (HOLD) after this much wall time; 0 = the whole entry")
ap.add_argument("--rt", type=int, default=0,
                help="run the console server (not the browser) at this SCHED_FIFO priority (chrt -f); 0 = normal")
args = ap.parse_args()
tick = os.sysconf("SC_CLK_TCK")
work = tempfile.mkdtemp(prefix="arfds_console_bench_")
scenario = os.path.join(args.src, "scenarios/nominal_entry.lua")


def cpu_of(pid):
    with open("/proc/%d/stat" % pid) as f:
        v = f.read().rsplit(")", 1)[1].split()
    return (int(v[11]) + int(v[12])) / tick  # utime + stime


def tree(pid):
    kids = {}
    for p in os.listdir("/proc"):
        if p.isdigit():
            try:
                with open("/proc/%s/stat" % p) as f:
                    kids.setdefault(int(f.read().rsplit(")", 1)[1].split()[1]), []).append(int(p))
            except OSError:
                pass
    out, todo = [], [pid]
    while todo:
        p = todo.pop()
        out.append(p)
        todo += kids.get(p, [])
    return out


def tree_cpu(pid):
    t = 0.0
    for p in tree(pid):
        try:
            t += cpu_of(p)
        except OSError:
            pass
    return t


# The simulation itself.
r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
subprocess.run([args.arfds, "run", scenario, "--out", os.path.join(work, "plain"), "--no-plot", "--quiet"], check=True)
r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
sim_cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)

rt_prefix = ["chrt", "-f", str(args.rt)] if args.rt > 0 else []
load0 = os.getloadavg()
server = subprocess.Popen(rt_prefix + [args.arfds, "console", scenario, "--out", os.path.join(work, "takes"),
                           "--refresh", args.refresh], stdout=subprocess.PIPE, text=True)
url = None
while not url:
    line = server.stdout.readline()
    if "token=" in line:
        url = line.split()[-1]
s = socket.socket()
s.bind(("127.0.0.1", 0))
dport = s.getsockname()[1]
s.close()
profile = tempfile.mkdtemp(prefix="arfds_console_bench_chromium_")
# The browser always at normal priority (SCHED_OTHER), even when the bench itself runs under
# chrt: a browser at a real-time priority that takes the CPUs makes the kernel's real-time
# throttling (sched_rt_runtime_us, 95 %) stop every real-time task, the server's run thread
# too, for the last 50 ms of each second: overruns, once a second (docs/console.md, "Speed").
browser = subprocess.Popen(["chrt", "-o", "0", "chromium", "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                            "--disable-background-networking", "--disable-component-update", "--disable-sync",
                            "--user-data-dir=" + profile, "--remote-debugging-port=%d" % dport,
                            "--window-size=1500,1250", url], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
ws = None
while not ws:
    try:
        pages = [t for t in json.loads(urllib.request.urlopen("http://127.0.0.1:%d/json/list" % dport).read())
                 if t.get("type") == "page" and t["url"].startswith(url.split("/?")[0])]
        if pages:
            ws = websocket.create_connection(pages[0]["webSocketDebuggerUrl"], suppress_origin=True)
    except OSError:
        pass
    time.sleep(0.1)
n = [0]


def js(expr):
    n[0] += 1
    ws.send(json.dumps({"id": n[0], "method": "Runtime.evaluate",
                        "params": {"expression": expr, "returnByValue": True, "awaitPromise": True}}))
    while True:
        m = json.loads(ws.recv())
        if m.get("id") == n[0]:
            return m["result"]["result"].get("value")


while not js("window.arfdsConsole && window.arfdsConsole.ready && window.arfdsConsole.frames > 2"):
    time.sleep(0.1)
speed = "max" if args.speed == "max" else str(int(float(args.speed)))
js("(() => { const e = document.getElementById('speed'); "
   "if (![...e.options].some(o => o.value === '%s')) e.add(new Option('%s', '%s')); "
   "e.value = '%s'; e.dispatchEvent(new Event('change')); })()" % (speed, speed, speed, speed))
time.sleep(0.5)
server_cpu0, browser_cpu0 = cpu_of(server.pid), tree_cpu(browser.pid)
frames0, draws0 = js("window.arfdsConsole.frames"), js("window.arfdsConsole.stripDraws")
wall0 = time.time()
js("document.getElementById('btn-operate').click()")
while js("window.arfdsConsole.mode") != "ENDED":
    if args.seconds and time.time() - wall0 >= args.seconds:
        js("document.getElementById('btn-hold').click()")
        time.sleep(0.3)
        break
    time.sleep(0.05 if speed == "max" else 1.0)
wall = time.time() - wall0
frames = js("window.arfdsConsole.frames") - frames0
server_cpu, browser_cpu = cpu_of(server.pid) - server_cpu0, tree_cpu(browser.pid) - browser_cpu0
state = js("(() => { const s = window.arfdsConsole; return {t: s.lastT, op: s.last.operate_s, "
           "op_cpu: s.last.operate_cpu_s, overruns: s.last.overruns, late: s.last.late, strip_draws: s.stripDraws}; })()")
status = js("document.getElementById('status').textContent")
ws.close()
browser.terminate()
browser.wait(10)
server.send_signal(2)
server.wait(20)
shutil.rmtree(profile, ignore_errors=True)
shutil.rmtree(work, ignore_errors=True)
out = {
    "speed": speed, "refresh_hz": float(args.refresh), "status": status,
    "sim_time_s": state["t"], "wall_s": round(wall, 3),
    # The server's own account: sim time over its wall-clock and its run thread's CPU in OPERATE.
    "operate_wall_s": state["op"], "x_real_time": round(state["t"] / state["op"], 1),
    "operate_run_thread_cpu_s": state["op_cpu"], "x_real_time_per_cpu": round(state["t"] / state["op_cpu"], 1),
    "strip_draws_per_s": round((state["strip_draws"] - draws0) / wall, 1),
    "overruns": state["overruns"], "late_steps_over_1ms": state["late"], "frames_per_s": round(frames / wall, 1),
    "server_cpu_s": round(server_cpu, 3), "sim_cpu_s": round(sim_cpu, 3),
    "server_overhead_pct_of_core": round(100.0 * max(server_cpu - sim_cpu, 0.0) / wall, 3),
    "browser_cpu_s": round(browser_cpu, 2),
    "server_sched_fifo_priority": args.rt,
    "load_average_start": [round(x, 2) for x in load0], "load_average_end": [round(x, 2) for x in os.getloadavg()],
}
print(json.dumps(out, indent=1))

#!/usr/bin/python3
"""End-to-end test of `arfds console` in Debian's headless chromium, driven through the
DevTools protocol (python3-websocket). Nothing is downloaded.

  browser_test.py ARFDS SOURCE_DIR WORK_DIR [--screenshot PNG]

Flies the nominal entry from the page: RESET; GCNB changed (in RESET, and live in HOLD; a
parameter that cannot change live refused with the reason); a bad value refused (the page
shows the error, the parameter is unchanged); RECORD; OPERATE at x200; HOLD (the clock
stops); a bank override shown on the display, five single steps, released; OPERATE to the
interface; the guidance phase lights 61-65 lit in order; the strip chart drew (its points
and its canvas pixels); the take's replay.lua, run with `arfds run`, gives its record.csv
bit for bit. Timing is not asserted here (bench/console_bench.py measures it). Also: no token or a
wrong token gets 403; a client that never opens its stream holds no control; a second page is
read-only; Ctrl-C ends the server cleanly.
Exit 77 (skipped) when chromium or python3-websocket is missing.
"""
import base64
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request

try:
    import websocket  # python3-websocket
except ImportError:
    print("SKIP: python3-websocket is not installed")
    sys.exit(77)

CHROMIUM = shutil.which("chromium")
if not CHROMIUM:
    print("SKIP: chromium is not installed")
    sys.exit(77)

arfds, src, work = sys.argv[1], sys.argv[2], sys.argv[3]
screenshot = sys.argv[sys.argv.index("--screenshot") + 1] if "--screenshot" in sys.argv else None
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what, flush=True)
    if not cond:
        failures.append(what)
    return cond


def http(url, data=None):
    req = urllib.request.Request(url, data=data.encode() if data else None,
                                 headers={"Content-Type": "application/json"} if data else {})
    try:
        with urllib.request.urlopen(req, timeout=10) as r:
            return r.status, r.read().decode()
    except urllib.error.HTTPError as e:
        return e.code, e.read().decode()


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    p = s.getsockname()[1]
    s.close()
    return p


# ---- the server ----------------------------------------------------------------------
server = subprocess.Popen([arfds, "console", os.path.join(src, "scenarios/nominal_entry.lua"),
                           "--out", os.path.join(work, "takes")],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
url = None
for _ in range(100):
    line = server.stdout.readline()
    if "token=" in line:
        url = line.split()[-1]
        break
if not url:
    print("FAIL: the console printed no URL:", server.stderr.read())
    server.kill()
    sys.exit(1)
base, token = url.split("/?token=")
print("console at", base)

code, _ = http(base + "/")
check(code == 403, "no token: 403 (got %d)" % code)
code, _ = http(base + "/?token=" + "0" * 32)
check(code == 403, "wrong token: 403 (got %d)" % code)
code, _ = http(base + "/api/stream?token=bad")
check(code == 403, "telemetry stream with a wrong token: 403 (got %d)" % code)
code, _ = http(base + "/api/cmd?token=bad", '{"cmd":"operate"}')
check(code == 403, "command with a wrong token: 403 (got %d)" % code)
# A client that says hello and never opens its stream (a page closed at once) holds no
# control: it used to keep it for good, and the browser's page below was read-only.
stray = json.loads(http(base + "/api/hello?token=" + token)[1])
code, _ = http(base + "/api/cmd?token=%s&client=%s" % (token, stray["client"]), '{"cmd":"reset"}')
check(code == 403, "a client with no stream open cannot command (got %d)" % code)

# ---- the browser -----------------------------------------------------------------------
profile = tempfile.mkdtemp(prefix="arfds_console_chromium_")
dport = free_port()
browser = subprocess.Popen([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                            "--no-first-run", "--disable-background-networking", "--disable-component-update",
                            "--disable-sync", "--user-data-dir=" + profile, "--remote-debugging-port=%d" % dport,
                            "--window-size=1500,1250", url],
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
ws = None
try:
    for _ in range(200):
        try:
            targets = json.loads(urllib.request.urlopen("http://127.0.0.1:%d/json/list" % dport, timeout=2).read())
            pages = [t for t in targets if t.get("type") == "page" and t["url"].startswith(base)]
            if pages:
                ws = websocket.create_connection(pages[0]["webSocketDebuggerUrl"], timeout=30,
                                                 suppress_origin=True)
                break
        except (OSError, ValueError):
            pass
        time.sleep(0.1)
    if not ws:
        raise RuntimeError("chromium's DevTools did not answer")
    msg_id = [0]

    def cdp(method, **params):
        msg_id[0] += 1
        ws.send(json.dumps({"id": msg_id[0], "method": method, "params": params}))
        while True:
            m = json.loads(ws.recv())
            if m.get("id") == msg_id[0]:
                if "error" in m:
                    raise RuntimeError("%s: %s" % (method, m["error"]))
                return m["result"]

    def js(expr):
        r = cdp("Runtime.evaluate", expression=expr, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in r:
            raise RuntimeError("page script failed: %s\n%s" % (expr, r["exceptionDetails"]))
        return r["result"].get("value")

    def wait(expr, timeout=20.0, what=None):
        end = time.time() + timeout
        while time.time() < end:
            v = js(expr)
            if v:
                return v
            time.sleep(0.05)
        check(False, "timed out waiting for: " + (what or expr))
        return None

    S = "window.arfdsConsole"
    wait(S + " && " + S + ".ready && " + S + ".frames > 2", what="the page connected and streams")
    check(js("document.getElementById('control-state').textContent") == "CONTROL",
          "the first page to open its stream has control (after a client that never opened one)")

    # A second page is read-only.
    hello = json.loads(http(base + "/api/hello?token=" + token)[1])
    check(hello["controlling"] is False, "a second page is read-only")
    code, body = http(base + "/api/cmd?token=%s&client=%s" % (token, hello["client"]), '{"cmd":"operate"}')
    check(code == 403 and "read-only" in body, "a read-only page's command is refused (%d %s)" % (code, body))

    def click(id_):
        js("document.getElementById('%s').click()" % id_)

    def set_input(id_, value, event="input"):
        js("(() => { const e = document.getElementById('%s'); e.value = %s; "
           "e.dispatchEvent(new Event('%s')); })()" % (id_, json.dumps(value), event))

    click("btn-reset")
    wait(S + ".mode === 'RESET' && " + S + ".lastT === 0", what="RESET")
    set_input("param-search", "GCNB")
    check("gain on Cn_beta" in js("document.getElementById('param-info').textContent"),
          "the parameter panel shows GCNB's meaning")
    set_input("param-value", "1.1")
    click("param-set")
    wait("document.getElementById('log').textContent.includes('SET GCNB  1 -> 1.1')", what="GCNB change typed out")
    check(js(S + ".values.GCNB") == 1.1, "GCNB is 1.1")

    # A bad value: the error is shown and nothing changes.
    log_before = js("document.getElementById('log').textContent")
    for bad in ["abc", "1e20"]:
        set_input("param-value", bad)
        click("param-set")
        err = wait("document.getElementById('error').textContent", what="an error for " + bad)
        check(bool(err), "a bad value (%s) shows an error: %s" % (bad, err))
    time.sleep(0.3)
    check(js("document.getElementById('log').textContent") == log_before, "a bad value changes nothing (no log line)")
    check(js(S + ".values.GCNB") == 1.1, "GCNB is still 1.1 after the bad values")

    click("btn-record")
    wait(S + ".mode === 'RESET' && document.getElementById('btn-record').classList.contains('active')",
         what="RECORD armed")
    set_input("speed", "200", "change")
    time.sleep(0.2)

    click("btn-operate")
    wait(S + ".mode === 'OPERATE'", what="OPERATE")
    # HOLD in phase 1 (t >= 40 s): the clock stops. A bank override for five single steps,
    # then released, so the entry keeps the nominal's phases whatever the wall-clock timing.
    wait(S + ".lastT >= 40", what="t >= 40 s")
    click("btn-hold")
    wait(S + ".mode === 'HOLD'", what="HOLD")
    t1 = js(S + ".lastT")
    time.sleep(0.6)
    held = check(js(S + ".lastT") == t1 and js(S + ".mode") == "HOLD", "HOLD: the clock stopped at t = %s s" % t1)
    js("document.querySelector('#ovr-1 input').value = '-20'")
    js("document.querySelectorAll('#ovr-1 button')[0].click()")
    overridden = wait("document.getElementById('log').textContent.includes('OVERRIDE guidance.bank_cmd_deg')",
                      what="the override typed out")
    shown = wait("document.querySelector('#display td.v[data-signal=\"guidance.bank_cmd_deg\"]').textContent === '-20.0000'",
                 what="the display shows the overridden bank command")
    check(bool(shown), "the digital display shows the overridden bank command, -20")
    # A parameter changed live in HOLD (typed out), and one that cannot change live (the
    # initial altitude, an initial condition): the page shows the engine's reason.
    set_input("param-search", "GCNB")
    set_input("param-value", "1.05")
    click("param-set")
    live = wait("document.getElementById('log').textContent.includes('SET GCNB  1.1 -> 1.05')",
                what="the live GCNB change typed out")
    check(bool(live) and js(S + ".values.GCNB") == 1.05, "GCNB changed live in HOLD to 1.05")
    set_input("param-search", "HAIC")
    set_input("param-value", "300000")
    click("param-set")
    refused = wait("document.getElementById('error').textContent.includes('HAIC')", what="HAIC refused")
    check(bool(refused) and "change it in RESET" in js("document.getElementById('error').textContent"),
          "a parameter that cannot change live is refused on the page: %s" % js("document.getElementById('error').textContent"))
    step0 = js("+document.getElementById('steps').textContent")
    for k in range(5):
        click("btn-step")
        wait("+document.getElementById('steps').textContent === %d" % (step0 + k + 1), what="single step %d" % (k + 1))
    check(js("+document.getElementById('steps').textContent") == step0 + 5, "five single steps in HOLD")
    js("document.querySelectorAll('#ovr-1 button')[1].click()")
    released = wait("document.getElementById('log').textContent.includes('RELEASE guidance.bank_cmd_deg')",
                    what="the release typed out")
    click("btn-operate")
    if screenshot:
        wait(S + ".lastT >= 1200", timeout=40, what="t >= 1200 s")
        click("btn-hold")
        wait(S + ".mode === 'HOLD'", what="HOLD")
        time.sleep(0.5)
        with open(screenshot, "wb") as f:
            f.write(base64.b64decode(cdp("Page.captureScreenshot", format="png")["data"]))
        print("screenshot:", screenshot)
        click("btn-operate")
    wait(S + ".mode === 'ENDED'", timeout=60, what="the end of the run")
    check(js(S + ".mode") == "ENDED", "the run reached its end (status: %s)" %
          js("document.getElementById('status').textContent"))
    first_on = js(S + ".firstLit")  # the page notes when each light first lit, frame by frame
    order = sorted((t, n) for n, t in first_on.items() if n in ("61", "62", "63", "64", "65"))
    check([n for _, n in order] == ["61", "62", "63", "64", "65"],
          "phase lights 61-65 lit in order: %s" % order)
    check("111" in first_on and "112" in first_on, "interface lights 111 and 112 lit")
    check("113" not in first_on, "impact light 113 stayed off")
    check(overridden and released and held, "override, release and HOLD were exercised")

    # The strip chart drew: points in every channel, and its line's pixels on the canvas.
    pts = js(S + ".strip.map(c => c.data.length)")
    check(pts and min(pts) > 50, "every strip-chart channel has points: %s" % pts)
    blue = js("""(() => { let n = 0;
        for (const cv of window.arfdsConsole.strip[0].el.querySelectorAll('canvas')) {
          const d = cv.getContext('2d').getImageData(0, 0, cv.width, cv.height).data;
          for (let i = 0; i < d.length; i += 4) if (d[i+3] > 0 && d[i+2] > 120 && d[i] < 90) n++;
        } return n; })()""")
    check(blue > 200, "the strip chart's trace is drawn (%d trace pixels)" % blue)
    check(js("document.getElementById('log').textContent.includes('recorded')"), "the take was recorded")
finally:
    if ws:
        ws.close()
    browser.terminate()
    try:
        browser.wait(10)
    except subprocess.TimeoutExpired:
        browser.kill()
    shutil.rmtree(profile, ignore_errors=True)

# ---- the recorded take, replayed -----------------------------------------------------------
take = os.path.join(work, "takes", "take-001")
for f in ["record.csv", "events.jsonl", "manifest.json", "report.html"]:
    check(os.path.exists(os.path.join(take, "nominal", f)), "the take has nominal/" + f)
r = subprocess.run([arfds, "run", os.path.join(take, "replay.lua"), "--out", os.path.join(work, "replay"),
                    "--no-plot", "--quiet"], capture_output=True, text=True)
check(r.returncode == 0, "arfds run replay.lua: exit %d %s" % (r.returncode, r.stderr.strip()))
try:
    a = open(os.path.join(take, "nominal", "record.csv"), "rb").read()
    b = open(os.path.join(work, "replay", "nominal", "record.csv"), "rb").read()
    check(len(a) > 10000 and a == b, "the replayed record.csv equals the console's, bit for bit (%d bytes)" % len(a))
    m = json.load(open(os.path.join(take, "nominal", "manifest.json")))
    kinds = [c["kind"] for c in m["console"]["changes"]]
    ch = m["console"]["changes"]
    check(kinds == ["override", "set", "release"] and ch[0]["step"] == ch[1]["step"] and ch[2]["step"] - ch[0]["step"] == 5,
          "the manifest's change log: %s" % kinds)
    check(m["console"]["params"] == [{"name": "GCNB", "value": 1.1}], "the manifest's console parameters")
except OSError as e:
    check(False, str(e))

# ---- Ctrl-C ---------------------------------------------------------------------------------
server.send_signal(signal.SIGINT)
try:
    rc = server.wait(15)
    check(rc == 0, "Ctrl-C: the server exits 0 (got %d)" % rc)
except subprocess.TimeoutExpired:
    server.kill()
    check(False, "Ctrl-C: the server did not stop within 15 s")
left = [e for e in os.listdir(os.path.join(work, "takes")) if e.startswith(".scratch")]
check(not left, "no scratch folder left behind")

print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)

#!/usr/bin/env python3
"""episode.html in a real browser: records an episode with `edi run --record`, opens the
player from disk in headless Chromium (Debian's `chromium`), and drives it over the DevTools
protocol (python3-websocket) as a user would, with real mouse input.

It fails on any console error, uncaught exception or failed load; checks that a click on
the slider changes the frame and the time shown, that a click on an event goes to that
moment, and takes a screenshot of the player to check that it is drawn (python3-pil).

usage: viewer_browser_test.py EDI LEVEL WORKDIR
"""
import base64
import io
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.request

import websocket
from PIL import Image, ImageStat


def fail(msg):
    print(f"FAIL: {msg}")
    sys.exit(1)


def find_chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    fail("no chromium on PATH; `make test` installs Debian's chromium")


class Page:
    """One tab over the DevTools protocol: commands, and the events they leave behind."""

    def __init__(self, ws_url):
        self.ws = websocket.create_connection(ws_url, timeout=30, suppress_origin=True)
        self.next_id = 0
        self.events = []

    def send(self, method, **params):
        self.next_id += 1
        me = self.next_id
        self.ws.send(json.dumps({"id": me, "method": method, "params": params}))
        while True:
            msg = json.loads(self.ws.recv())
            if msg.get("id") == me:
                if "error" in msg:
                    fail(f"{method}: {msg['error']}")
                return msg.get("result", {})
            self.events.append(msg)

    def js(self, expression):
        r = self.send("Runtime.evaluate", expression=expression, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in r:
            fail(f"evaluating {expression!r}: {r['exceptionDetails']}")
        return r["result"].get("value")

    def wait_for(self, expression, what, timeout_s=20):
        end = time.time() + timeout_s
        while time.time() < end:
            if self.js(expression):
                return
            time.sleep(0.05)
        fail(f"timed out waiting for {what} ({expression})")

    def click(self, x, y):
        for kind in ("mousePressed", "mouseReleased"):
            self.send("Input.dispatchMouseEvent", type=kind, x=x, y=y, button="left", clickCount=1)

    def errors(self):
        """Console errors, uncaught exceptions and failed loads seen so far."""
        self.send("Runtime.evaluate", expression="0")  # collects pending events
        out = []
        for e in self.events:
            m, p = e.get("method"), e.get("params", {})
            if m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                out.append("console." + p["type"] + ": " + " ".join(str(a.get("value", a.get("description")))
                                                                    for a in p.get("args", [])))
            elif m == "Runtime.exceptionThrown":
                out.append("exception: " + json.dumps(p.get("exceptionDetails", {}))[:400])
            elif m == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
                out.append("log: " + p["entry"].get("text", "") + " " + p["entry"].get("url", ""))
            elif m == "Network.loadingFailed":
                out.append("load failed: " + p.get("errorText", ""))
        return out


def rect(page, selector):
    return page.js(f"(() => {{ const r = document.querySelector({json.dumps(selector)}).getBoundingClientRect();"
                   " return [r.left, r.top, r.width, r.height]; })()")


def main():
    if len(sys.argv) != 4:
        print(__doc__)
        sys.exit(2)
    edi, level, work = sys.argv[1:]
    os.makedirs(work, exist_ok=True)
    rec = os.path.join(work, "recording")
    shutil.rmtree(rec, ignore_errors=True)
    run = subprocess.run([edi, "run", level, "--record", rec, "--fps", "2", "--quiet"], capture_output=True, text=True)
    if run.returncode > 1:
        fail(f"edi run exited {run.returncode}: {run.stderr}")
    html = os.path.join(rec, "episode.html")
    if not os.path.exists(html):
        fail(f"no {html}")
    n_frames = len(os.listdir(os.path.join(rec, "frames")))

    profile = tempfile.mkdtemp(prefix="edi-chromium-")
    browser = subprocess.Popen(
        [find_chromium(), "--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run",
         "--no-default-browser-check", "--disable-extensions", "--disable-background-networking",
         f"--user-data-dir={profile}", "--remote-debugging-port=0", "--window-size=1500,1000", "about:blank"],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        port_file = os.path.join(profile, "DevToolsActivePort")
        end = time.time() + 60
        while not os.path.exists(port_file) or not open(port_file).read().strip():
            if time.time() > end or browser.poll() is not None:
                fail("chromium did not start its DevTools endpoint")
            time.sleep(0.1)
        port = int(open(port_file).read().split()[0])
        targets = json.load(urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=10))
        page = Page(next(t for t in targets if t["type"] == "page")["webSocketDebuggerUrl"])
        for domain in ("Runtime", "Log", "Network", "Page"):
            page.send(domain + ".enable")
        page.send("Page.navigate", url="file://" + os.path.abspath(html))
        page.wait_for("window.ediViewerReady === true", "the player to start")
        page.wait_for("document.getElementById('frame').complete && "
                      "document.getElementById('frame').naturalWidth > 0", "the first frame")

        shown = page.js("[document.getElementById('frame').src, document.getElementById('time').textContent,"
                        " Number(document.getElementById('slider').max)]")
        src0, time0, slider_max = shown
        if slider_max != n_frames - 1:
            fail(f"the slider spans {slider_max + 1} frames, the recording has {n_frames}")
        if not src0.endswith("frames/frame_00000.png") or time0 != "t = 0.0 s":
            fail(f"the player opens on {src0} at '{time0}', expected frame 0 at t = 0.0 s")

        # A real click three quarters along the slider moves it there.
        x, y, w, h = rect(page, "#slider")
        page.click(x + 0.75 * w, y + h / 2)
        page.wait_for("document.getElementById('frame').src.indexOf('frame_00000') < 0", "the frame to change")
        page.wait_for("document.getElementById('frame').complete && "
                      "document.getElementById('frame').naturalWidth > 0", "the new frame to load")
        src1, time1, k = page.js("[document.getElementById('frame').src, document.getElementById('time').textContent,"
                                 " Number(document.getElementById('slider').value)]")
        if not (0.6 * slider_max <= k <= 0.9 * slider_max):
            fail(f"a click at 75% of the slider went to frame {k} of {slider_max}")
        if time1 == time0 or src1 == src0:
            fail(f"moving the slider left the time at '{time1}' and the frame at {src1}")
        t1 = float(time1.split()[2])
        if abs(t1 - k / 2.0) > 0.6:
            fail(f"frame {k} at 2 fps shows '{time1}'")

        # A click on the last event goes to its moment.
        events = page.js("JSON.parse(document.getElementById('episode-data').textContent).episode.events")
        if events:
            x, y, w, h = rect(page, "#events li:last-child")
            page.click(x + 10, y + h / 2)
            t_event = events[-1]["t"]
            page.wait_for(f"Math.abs(parseFloat(document.getElementById('time').textContent.slice(4)) - {t_event})"
                          " <= 0.51", f"the player to go to the event at {t_event} s")

        # The player, as the browser draws it, is a picture and not a blank.
        x, y, w, h = rect(page, "#player")
        shot = page.send("Page.captureScreenshot", format="png",
                         clip={"x": x, "y": y, "width": w, "height": h, "scale": 1})
        img = Image.open(io.BytesIO(base64.b64decode(shot["data"]))).convert("RGB")
        img.save(os.path.join(work, "viewer_screenshot.png"))
        colors = img.getcolors(maxcolors=1 << 20) or []
        spread = max(ImageStat.Stat(img).stddev)
        if img.size[0] < 400 or len(colors) < 50 or spread < 10:
            fail(f"the player's screenshot ({img.size}, {len(colors)} colours, spread {spread:.1f}) looks blank")

        errors = page.errors()
        if errors:
            fail("the page logged errors:\n  " + "\n  ".join(errors))
        print(f"ok: {n_frames} frames; slider to frame {k} shows '{time1}'; "
              f"screenshot {img.size[0]}x{img.size[1]} with {len(colors)} colours")
    finally:
        browser.terminate()
        try:
            browser.wait(timeout=10)
        except subprocess.TimeoutExpired:
            browser.kill()
        shutil.rmtree(profile, ignore_errors=True)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Opens a report.html in headless Chromium from file:// and checks what a reader would see:
every image loaded, every inline SVG figure drawn with its text inside its canvas (measured by
the browser with the font it used), no console error, no failed load; and takes a screenshot
of the whole page.

Talks to Chromium over the DevTools protocol through --remote-debugging-pipe (fd 3 and 4,
NUL-separated JSON), so that it needs nothing but Python's standard library and the browser.
Exit status 0: passed; 1: failed (what failed on stderr); 77: no Chromium here (CTest skips).
"""
import argparse
import base64
import fcntl
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

CHECK_PAGE = r"""
(() => {
  const images = [...document.images].map(img => ({
    file: img.dataset.file || img.alt, ok: img.complete && img.naturalWidth > 0,
    width: img.naturalWidth}));
  const figures = [...document.querySelectorAll('svg')].map(svg => {
    const box = svg.viewBox.baseVal;
    const clipped = [];
    for (const t of svg.querySelectorAll('text')) {
      const b = t.getBBox();
      // getBBox is in the user space of the text's own transform: map its corners.
      const m = t.getCTM(), s = svg.getCTM().inverse();
      const pts = [[b.x, b.y], [b.x + b.width, b.y], [b.x, b.y + b.height],
                   [b.x + b.width, b.y + b.height]].map(([x, y]) => {
        const p = new DOMPoint(x, y).matrixTransform(m).matrixTransform(s);
        return [p.x, p.y];
      });
      const xs = pts.map(p => p[0]), ys = pts.map(p => p[1]);
      if (Math.min(...xs) < box.x - 0.5 || Math.min(...ys) < box.y - 0.5 ||
          Math.max(...xs) > box.x + box.width + 0.5 || Math.max(...ys) > box.y + box.height + 0.5)
        clipped.push(t.textContent + ' [' + xs.map(Math.round) + '] [' + ys.map(Math.round) +
                     '] in ' + box.width + 'x' + box.height);
    }
    const r = svg.getBoundingClientRect();
    return {file: svg.parentElement.dataset.file || '', drawn: r.width > 0 && r.height > 0,
            texts: svg.querySelectorAll('text').length, clipped};
  });
  return JSON.stringify({images, figures, title: document.title,
                         tables: document.querySelectorAll('table').length});
})()
"""


class Browser:
    def __init__(self, chromium, profile):
        to_browser_r, self._to_browser = os.pipe()
        self._from_browser, from_browser_w = os.pipe()
        # The browser reads fd 3 and writes fd 4. Its ends are first moved above both, so that
        # placing one cannot overwrite the other; 3 and 4 are then kept open through exec.
        low = (to_browser_r, from_browser_w)
        to_browser_r = fcntl.fcntl(low[0], fcntl.F_DUPFD, 10)
        from_browser_w = fcntl.fcntl(low[1], fcntl.F_DUPFD, 10)
        for fd in low:
            os.close(fd)
        def child_fds():
            os.dup2(to_browser_r, 3)
            os.dup2(from_browser_w, 4)
        args = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
                "--disable-dev-shm-usage", "--no-first-run", "--no-default-browser-check",
                "--remote-debugging-pipe", "--user-data-dir=" + profile, "about:blank"]
        self.proc = subprocess.Popen(args, pass_fds=(3, 4),
                                     preexec_fn=child_fds, stdout=subprocess.DEVNULL,
                                     stderr=subprocess.DEVNULL)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self._buffer = b""
        self._next_id = 0
        self.events = []

    def _read_message(self, deadline):
        while b"\0" not in self._buffer:
            if time.time() > deadline:
                raise TimeoutError("Chromium did not answer in time")
            chunk = os.read(self._from_browser, 1 << 16)
            if not chunk:
                raise RuntimeError("Chromium closed the DevTools pipe")
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, params=None, cdp_session=None, timeout=60):
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params or {}}
        if cdp_session:
            message["sessionId"] = cdp_session
        os.write(self._to_browser, json.dumps(message).encode() + b"\0")
        deadline = time.time() + timeout
        while True:
            reply = self._read_message(deadline)
            if reply.get("id") == self._next_id:
                if "error" in reply:
                    raise RuntimeError(method + ": " + json.dumps(reply["error"]))
                return reply.get("result", {})
            self.events.append(reply)

    def wait_for(self, method, timeout=60):
        deadline = time.time() + timeout
        for e in self.events:
            if e.get("method") == method:
                return e
        while True:
            e = self._read_message(deadline)
            self.events.append(e)
            if e.get("method") == method:
                return e

    def close(self):
        try:
            self.call("Browser.close", timeout=10)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()


def problems_in(browser, result, args):
    problems = []
    for e in browser.events:
        method, p = e.get("method"), e.get("params", {})
        if method == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
            problems.append("console error: " + json.dumps(p.get("args")))
        elif method == "Runtime.exceptionThrown":
            problems.append("exception: " + json.dumps(p.get("exceptionDetails", {}).get("text")))
        elif method == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
            problems.append("log error: " + p["entry"].get("text", "") + " " + p["entry"].get("url", ""))
        elif method == "Network.loadingFailed":
            problems.append("load failed: " + p.get("errorText", ""))
    images, figures = result["images"], result["figures"]
    if len(images) < args.min_images:
        problems.append("%d images, expected at least %d" % (len(images), args.min_images))
    for img in images:
        if not img["ok"]:
            problems.append("image did not load: " + img["file"])
    if len(figures) < args.min_figures:
        problems.append("%d figures, expected at least %d" % (len(figures), args.min_figures))
    for fig in figures:
        if not fig["drawn"]:
            problems.append("figure not drawn: " + fig["file"])
        for c in fig["clipped"]:
            problems.append("text outside its figure %s: %s" % (fig["file"], c))
    if result["tables"] < args.min_tables:
        problems.append("%d tables, expected at least %d" % (result["tables"], args.min_tables))
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("html")
    ap.add_argument("--screenshot", required=True)
    ap.add_argument("--min-images", type=int, default=0)
    ap.add_argument("--min-figures", type=int, default=0)
    ap.add_argument("--min-tables", type=int, default=1)
    args = ap.parse_args()

    chromium = next((shutil.which(n) for n in ("chromium", "chromium-browser", "google-chrome")
                     if shutil.which(n)), None)
    if not chromium:
        print("SKIP: no Chromium here (Debian: apt-get install chromium, listed in "
              "scripts/packages.txt); report.html was not opened in a browser")
        return 77
    url = "file://" + os.path.abspath(args.html)
    with tempfile.TemporaryDirectory(prefix="isotrace-chromium-") as profile:
        browser = Browser(chromium, profile)
        try:
            target = browser.call("Target.createTarget", {"url": "about:blank"})["targetId"]
            cdp_session = browser.call("Target.attachToTarget",
                                   {"targetId": target, "flatten": True})["sessionId"]
            for domain in ("Runtime", "Log", "Page", "Network"):
                browser.call(domain + ".enable", cdp_session=cdp_session)
            browser.call("Emulation.setDeviceMetricsOverride",
                         {"width": 1280, "height": 900, "deviceScaleFactor": 1, "mobile": False},
                         cdp_session=cdp_session)
            browser.call("Page.navigate", {"url": url}, cdp_session=cdp_session)
            browser.wait_for("Page.loadEventFired")
            result = json.loads(browser.call("Runtime.evaluate",
                                             {"expression": CHECK_PAGE, "returnByValue": True},
                                             cdp_session=cdp_session)["result"]["value"])
            size = browser.call("Page.getLayoutMetrics", cdp_session=cdp_session)["cssContentSize"]
            shot = browser.call("Page.captureScreenshot",
                                {"format": "png", "captureBeyondViewport": True,
                                 "clip": {"x": 0, "y": 0, "width": size["width"],
                                          "height": size["height"], "scale": 1}},
                                cdp_session=cdp_session)["data"]
            with open(args.screenshot, "wb") as f:
                f.write(base64.b64decode(shot))
            problems = problems_in(browser, result, args)
        finally:
            browser.close()
    print("%s: %d images, %d figures, %d tables; page %dx%d; screenshot %s" % (
        args.html, len(result["images"]), len(result["figures"]), result["tables"],
        size["width"], size["height"], args.screenshot))
    if os.path.getsize(args.screenshot) < 10000:
        problems.append("the screenshot is nearly empty")
    for p in problems:
        print("FAIL: " + p, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

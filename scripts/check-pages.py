#!/usr/bin/env python3
"""Opens replan's HTML pages in headless Chromium (through chromedriver's WebDriver protocol) and
checks what a reader would: the page loads without console errors, every link and image points at a
file that exists, every image decodes, and a video element plays. Optionally saves a screenshot.

    check-pages.py PAGE.html [PAGE.html ...] [--screenshot-dir DIR]

Exit 0 when every page passes, 1 when one fails (each problem is printed), 77 when Chromium or
chromedriver is not installed (Debian packages chromium and chromium-driver).
"""
import argparse
import base64
import json
import os
import shutil
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.parse
import urllib.request

CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")
CHROMEDRIVER = os.environ.get("CHROMEDRIVER", "/usr/bin/chromedriver")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class WebDriver:
    def __init__(self, port):
        self.base = f"http://127.0.0.1:{port}"
        self.session = None

    def call(self, method, path, body=None, timeout=60):
        data = json.dumps(body).encode() if body is not None else None
        req = urllib.request.Request(self.base + path, data=data, method=method,
                                     headers={"Content-Type": "application/json"})
        try:
            with urllib.request.urlopen(req, timeout=timeout) as r:
                return json.loads(r.read() or b"{}").get("value")
        except urllib.error.HTTPError as e:
            detail = e.read().decode(errors="replace")[:500]
            raise RuntimeError(f"WebDriver {method} {path}: HTTP {e.code}: {detail}") from None

    def start(self, width, height):
        caps = {"capabilities": {"alwaysMatch": {
            "browserName": "chrome",
            "goog:chromeOptions": {
                "binary": CHROMIUM,
                "args": ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                         "--autoplay-policy=no-user-gesture-required", "--allow-file-access-from-files",
                         f"--window-size={width},{height}"],
            },
            "goog:loggingPrefs": {"browser": "ALL"},
        }}}
        self.session = self.call("POST", "/session", caps, timeout=120)["sessionId"]

    def s(self, path):
        return f"/session/{self.session}{path}"

    def stop(self):
        if self.session:
            try:
                self.call("DELETE", self.s(""), timeout=20)
            except Exception:
                pass


LINKS_JS = """
return Array.from(document.querySelectorAll('a[href], img[src], video[src], source[src]')).map(e => ({
  tag: e.tagName.toLowerCase(), url: e.href || e.src,
  decoded: e.tagName === 'IMG' ? (e.complete && e.naturalWidth > 0) : null}));
"""

VIDEO_JS = """
const done = arguments[arguments.length - 1];
const v = document.querySelector('video');
if (!v) { done({present: false}); return; }
v.muted = true;
const report = (extra) => done(Object.assign({present: true, time: v.currentTime, ready: v.readyState,
  error: v.error ? v.error.code : null, duration: v.duration}, extra));
v.play().then(() => setTimeout(() => report({}), 1500)).catch(e => report({playError: String(e)}));
"""


def check_page(wd, page, screenshot_dir):
    problems = []
    url = "file://" + urllib.parse.quote(os.path.abspath(page))
    wd.call("POST", wd.s("/url"), {"url": url})
    for link in wd.call("POST", wd.s("/execute/sync"), {"script": LINKS_JS, "args": []}):
        parsed = urllib.parse.urlparse(link["url"])
        if parsed.scheme != "file":
            problems.append(f"{link['tag']} points off the machine: {link['url']}")
            continue
        path = urllib.parse.unquote(parsed.path)
        if not os.path.exists(path):
            problems.append(f"{link['tag']} points at a missing file: {path}")
        elif link["decoded"] is False:
            problems.append(f"image does not decode: {path}")
    video = wd.call("POST", wd.s("/execute/async"), {"script": VIDEO_JS, "args": []}, timeout=60)
    if video.get("present"):
        if video.get("playError") or video.get("error") or not video.get("time", 0) > 0:
            problems.append(f"the video does not play: {json.dumps(video)}")
    for entry in wd.call("POST", wd.s("/se/log"), {"type": "browser"}) or []:
        if entry.get("level") == "SEVERE":
            problems.append(f"console: {entry.get('message')}")
    if screenshot_dir:
        os.makedirs(screenshot_dir, exist_ok=True)
        name = os.path.basename(os.path.dirname(os.path.abspath(page))) + "-" + \
            os.path.splitext(os.path.basename(page))[0] + ".png"
        with open(os.path.join(screenshot_dir, name), "wb") as f:
            f.write(base64.b64decode(wd.call("GET", wd.s("/screenshot"))))
    return problems, video


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("pages", nargs="+")
    ap.add_argument("--screenshot-dir")
    ap.add_argument("--width", type=int, default=1280)
    ap.add_argument("--height", type=int, default=1600)
    args = ap.parse_args()
    for tool in (CHROMIUM, CHROMEDRIVER):
        if not (os.path.exists(tool) or shutil.which(tool)):
            print(f"skipped: {tool} is not installed (Debian packages chromium, chromium-driver)")
            return 77
    for page in args.pages:
        if not os.path.isfile(page):
            print(f"{page}: no such page")
            return 1
    port = free_port()
    driver = subprocess.Popen([CHROMEDRIVER, f"--port={port}"], stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL)
    wd = WebDriver(port)
    failed = False
    try:
        deadline = time.time() + 30
        while True:
            try:
                wd.call("GET", "/status", timeout=2)
                break
            except Exception:
                if time.time() > deadline or driver.poll() is not None:
                    print("chromedriver did not start")
                    return 1
                time.sleep(0.2)
        wd.start(args.width, args.height)
        for page in args.pages:
            problems, video = check_page(wd, page, args.screenshot_dir)
            played = f", video played to {video['time']:.1f} s" if video.get("present") and not problems else ""
            print(f"{page}: {'ok' + played if not problems else 'FAILED'}")
            for p in problems:
                print(f"  {p}")
            failed |= bool(problems)
    finally:
        wd.stop()
        driver.terminate()
        try:
            driver.wait(10)
        except subprocess.TimeoutExpired:
            driver.kill()
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

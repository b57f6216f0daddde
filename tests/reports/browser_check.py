#!/usr/bin/env python3
"""Checks a zmpkit report in headless Chromium through chromedriver's WebDriver HTTP protocol.

Usage: browser_check.py REPORT_DIR SCREENSHOT_DIR

Loads index.html, every trial page and cross.html; fails on any console error (or an alert: a
trial name run as script would open one); clicks column headers and checks the table sorts
(numbers ascending then descending, undefined values last); checks every link and image of every
page resolves to an existing file; checks the script-named trial shows as text; saves screenshots
of the index, one trial page and the cross-trial page. Python's standard library only.
"""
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

SCRIPT_NAME = "<script>alert(1)</script>"


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Driver:
    def __init__(self, chromedriver, chromium):
        self.port = free_port()
        self.proc = subprocess.Popen([chromedriver, f"--port={self.port}"], stdout=subprocess.DEVNULL,
                                     stderr=subprocess.DEVNULL)
        self.base = f"http://127.0.0.1:{self.port}"
        for _ in range(100):
            try:
                self.call("GET", "/status")
                break
            except (urllib.error.URLError, ConnectionError):
                time.sleep(0.1)
        caps = {"capabilities": {"alwaysMatch": {
            "browserName": "chrome",
            "goog:chromeOptions": {"binary": chromium,
                                   "args": ["--headless=new", "--no-sandbox", "--disable-gpu",
                                            "--disable-dev-shm-usage", "--window-size=1400,1000",
                                            "--allow-file-access-from-files"]},
            "goog:loggingPrefs": {"browser": "ALL"},
            "unhandledPromptBehavior": "ignore"}}}
        self.session = self.call("POST", "/session", caps)["sessionId"]

    def call(self, method, path, body=None):
        data = json.dumps(body).encode() if body is not None else None
        request = urllib.request.Request(self.base + path, data=data, method=method,
                                         headers={"Content-Type": "application/json"})
        try:
            with urllib.request.urlopen(request, timeout=60) as response:
                return json.loads(response.read())["value"]
        except urllib.error.HTTPError as error:
            raise RuntimeError(f"{method} {path}: {error.read().decode(errors='replace')}") from None

    def s(self, method, path, body=None):
        return self.call(method, f"/session/{self.session}{path}", body)

    def open(self, url):
        self.s("POST", "/url", {"url": url})

    def js(self, script, *args):
        return self.s("POST", "/execute/sync", {"script": script, "args": list(args)})

    def console_errors(self):
        entries = self.s("POST", "/se/log", {"type": "browser"})
        return [e["message"] for e in entries if e.get("level") == "SEVERE"]

    def alert_open(self):
        try:
            self.s("GET", "/alert/text")
            return True
        except RuntimeError:
            return False

    def screenshot(self, path):
        with open(path, "wb") as f:
            f.write(base64.b64decode(self.s("GET", "/screenshot")))

    def quit(self):
        try:
            self.s("DELETE", "")
        finally:
            self.proc.terminate()
            self.proc.wait(timeout=10)


LINKS_JS = """
var out = [];
document.querySelectorAll('a[href]').forEach(function (a) { out.push(a.href); });
document.querySelectorAll('img[src]').forEach(function (i) { out.push(i.src); });
return out;"""


def check_links(driver, page, failures):
    for url in driver.js(LINKS_JS):
        parsed = urllib.parse.urlparse(url)
        if parsed.scheme == "data":
            continue  # inline, offline by nature
        if parsed.scheme != "file":
            failures.append(f"{page}: a link leaves the report (no network allowed): {url}")
            continue
        target = urllib.parse.unquote(parsed.path)
        if not os.path.isfile(target):
            failures.append(f"{page}: link does not resolve: {url}")


def column_values(driver, col):
    return driver.js("""
var rows = document.getElementById('trials').tBodies[0].rows, out = [];
for (var i = 0; i < rows.length; i++) out.push(rows[i].cells[arguments[0]].getAttribute('data-v'));
return out;""", col)


def check_sorted(values, ascending):
    numbers = [float(v) for v in values if v not in (None, "")]
    undefined_tail = all(v in (None, "") for v in values[len(numbers):])
    expected = sorted(numbers, reverse=not ascending)
    return numbers == expected and undefined_tail


def main():
    report, shots = sys.argv[1], sys.argv[2]
    os.makedirs(shots, exist_ok=True)
    chromedriver = shutil.which("chromedriver")
    chromium = shutil.which("chromium")
    if not chromedriver or not chromium:
        print("SKIP: chromium or chromedriver is not installed (Debian packages chromium, chromium-driver)")
        return 77
    # chromedriver reaches Chromium's DevTools at ws://localhost:PORT: without a name for localhost
    # (a bare chroot with no /etc/hosts, as debootstrap makes it) no session can start.
    try:
        socket.getaddrinfo("localhost", None)
    except socket.gaierror:
        print("SKIP: the name 'localhost' does not resolve (no /etc/hosts?): chromedriver needs it to reach Chromium")
        return 77
    failures = []
    driver = Driver(chromedriver, chromium)
    try:
        index = "file://" + os.path.abspath(os.path.join(report, "index.html"))
        driver.open(index)
        rows = driver.js("return document.getElementById('trials').tBodies[0].rows.length;")
        print(f"index: {rows} rows")
        if driver.alert_open():
            failures.append("index: an alert opened (a name was run as script)")
        errors = driver.console_errors()
        if errors:
            failures.append(f"index: console errors: {errors}")
        names = driver.js("return Array.prototype.map.call(document.querySelectorAll('#trials tbody td:first-child'),"
                          " function (c) { return c.textContent; });")
        if SCRIPT_NAME not in names:
            failures.append(f"index: no trial shows the literal text {SCRIPT_NAME!r}")
        if driver.js("return document.querySelectorAll('#trials script').length;") != 0:
            failures.append("index: a script element inside the table")
        check_links(driver, "index.html", failures)
        driver.screenshot(os.path.join(shots, "index.png"))
        # Sort by each numeric column twice (ascending, then descending), clicking its header.
        heads = driver.js("return Array.prototype.map.call(document.querySelectorAll('#trials thead th'),"
                          " function (h) { return h.getAttribute('data-type'); });")
        for col, kind in enumerate(heads):
            for ascending in (True, False):
                element = driver.s("POST", "/element", {"using": "css selector",
                                                         "value": f"#trials thead th:nth-child({col + 1})"})
                element_id = list(element.values())[0]
                driver.s("POST", f"/element/{element_id}/click", {})
                state = driver.js("return document.querySelectorAll('#trials thead th')[arguments[0]]"
                                  ".getAttribute('aria-sort');", col)
                if state != ("ascending" if ascending else "descending"):
                    failures.append(f"column {col}: aria-sort is {state} after a click")
                if kind == "number":
                    values = column_values(driver, col)
                    if not check_sorted(values, ascending):
                        failures.append(f"column {col}: not sorted {'up' if ascending else 'down'}: {values}")
                else:
                    ok = driver.js("""var rows = document.getElementById('trials').tBodies[0].rows, t = [];
for (var i = 0; i < rows.length; i++) {
  var c = rows[i].cells[arguments[0]], v = c.getAttribute('data-v');
  t.push((v === null ? c.textContent : v).toLowerCase());
}
var s = t.slice().sort(function (a, b) { return a.localeCompare(b); });
if (!arguments[1]) s.reverse();
return JSON.stringify(s) === JSON.stringify(t);""", col, ascending)
                    if not ok:
                        failures.append(f"column {col}: text not sorted {'up' if ascending else 'down'}")
        print(f"sorted {len(heads)} columns both ways")
        driver.screenshot(os.path.join(shots, "index_sorted.png"))
        # Every trial page, then the cross-trial page.
        pages = driver.js("return Array.prototype.map.call(document.querySelectorAll('#trials tbody a'),"
                          " function (a) { return a.href; });")
        shot_taken = False
        for url in sorted(set(pages)):
            driver.open(url)
            if driver.alert_open():
                failures.append(f"{url}: an alert opened")
                continue
            errors = driver.console_errors()
            if errors:
                failures.append(f"{url}: console errors: {errors}")
            check_links(driver, url, failures)
            if not shot_taken and driver.js("return document.images.length;") > 3:
                driver.screenshot(os.path.join(shots, "trial.png"))
                shot_taken = True
            title = driver.js("return document.querySelector('h1').textContent;")
            if title == SCRIPT_NAME:
                print(f"script-named trial page shows its name as text: {url}")
        print(f"checked {len(set(pages))} trial pages")
        driver.open("file://" + os.path.abspath(os.path.join(report, "cross.html")))
        errors = driver.console_errors()
        if errors:
            failures.append(f"cross.html: console errors: {errors}")
        check_links(driver, "cross.html", failures)
        broken = driver.js("return Array.prototype.filter.call(document.images,"
                           " function (i) { return !(i.complete && i.naturalWidth > 0); }).length;")
        if broken:
            failures.append(f"cross.html: {broken} images did not load")
        driver.screenshot(os.path.join(shots, "cross.png"))
    finally:
        driver.quit()
    for failure in failures:
        print("FAIL:", failure)
    print("screenshots in", shots)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""The web page in a real browser (issue 19, docs/web.md): headless Chromium driven by Selenium against a real
fsdynd with two users. Checks, each against what the API says:
  1. GET / serves the page without a token, with a script-src 'self' Content-Security-Policy; a browser's
     Accept-Encoding (gzip, deflate, br) is answered with gzip (brotli at quality 11 took seconds).
  2. Sign-in with alice's token; bob's run (created over HTTP) is not in alice's runs list.
  3. Submit slosh/broken_dam_80x20 from the Submit page; while it runs, the plot's sample count grows (the
     SSE stream); it ends SUCCEEDED (GetRun agrees) with every stored sample of the plotted channel in the
     plot, and the canvas is drawn: more than 300 pixels in the first series' colour (#1f6fd1), not just axes.
     A wheel zoom on the plot re-reads the zoomed range (ReadTimeHistory with t0, t1).
  4. A bad spec (pendulum length -1) shows the server's violation `rig.pendulum.length` beside its line.
Screenshots of each page go to OUT_DIR (paths printed).
Usage: web_test.py FSDYND OUT_DIR. Exit 0 pass, 1 fail, 77 skip (no chromium/chromedriver/selenium).
"""
import os
import shutil
import sys
import tempfile
import time
import urllib.error
import urllib.request

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python_client"))
from fsdynd_server import Fsdynd  # noqa: E402

SKIP = 77
fsdynd_bin, out_dir = sys.argv[1], sys.argv[2]
try:
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import WebDriverWait
except ImportError:
    print("skip: python3-selenium not installed")
    sys.exit(SKIP)
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
DRIVER = shutil.which("chromedriver") or "/usr/bin/chromedriver"
if not CHROMIUM or not os.path.exists(DRIVER):
    print("skip: chromium or chromedriver not installed")
    sys.exit(SKIP)

failures = []


def check(cond, what):
    print(("ok:   " if cond else "FAIL: ") + what, flush=True)
    if not cond:
        failures.append(what)


def browser(profile):
    o = webdriver.ChromeOptions()
    o.binary_location = CHROMIUM
    # Root in a container, no GPU, and no calls home: this closed network refuses them (docs/web.md).
    for flag in ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--disable-dev-shm-usage", "--window-size=1400,1000", f"--user-data-dir={profile}"]:
        o.add_argument(flag)
    return webdriver.Chrome(service=Service(DRIVER), options=o)


def shot(d, name):
    path = os.path.join(out_dir, f"web_{name}.png")
    d.save_screenshot(path)
    print("screenshot:", path, flush=True)


def main():
    os.makedirs(out_dir, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix="fsdyn_web_")
    server = Fsdynd(fsdynd_bin, tmp, tokens={"alice-token-0123456789": ("alice", "user"), "bob-token-0123456789": ("bob", "user")})
    server.start()
    d = None
    try:
        status, body = server.http("GET", "/")
        check(status == 200 and b"/web/app.js" in body, "GET / serves the page without a token")
        with urllib.request.urlopen(server.url + "/web/app.js") as r:
            csp, etag, ctype = r.headers.get("Content-Security-Policy", ""), r.headers.get("ETag"), r.headers.get("Content-Type")
        check("script-src 'self'" in csp and ctype.startswith("text/javascript"),
              f"the bundle is text/javascript with a script-src 'self' CSP ({csp[:60]}...)")
        try:
            urllib.request.urlopen(urllib.request.Request(server.url + "/web/app.js", headers={"If-None-Match": etag}))
            revalidated = 200
        except urllib.error.HTTPError as e:
            revalidated = e.code
        check(revalidated == 304, f"a browser's revalidation with the ETag gets 304 ({revalidated})")
        # Browsers ask for brotli; the gateway answers gzip (server/http_compression.h: brotli took 2.9 s).
        req = urllib.request.Request(server.url + "/v1/examples", headers={"Accept-Encoding": "gzip, deflate, br"})
        req.add_header("Authorization", "Bearer alice-token-0123456789")
        with urllib.request.urlopen(req) as r:
            encoding = r.headers.get("Content-Encoding")
        check(encoding == "gzip", f"a browser's Accept-Encoding gets gzip, not brotli ({encoding})")
        status, bob_run = server.http("POST", "/v1/runs", {"example": "rig/seed_nominal", "labels": {"owner": "bob"}},
                                      token="bob-token-0123456789")
        check(status == 200, f"bob creates a run over HTTP ({status})")

        d = browser(os.path.join(tmp, "chromium-profile"))
        wait = WebDriverWait(d, 30)
        d.get(server.url + "/")
        wait.until(lambda d: d.find_elements(By.ID, "token"))
        shot(d, "sign_in")
        d.find_element(By.ID, "token").send_keys("alice-token-0123456789")
        d.find_element(By.ID, "sign-in").click()
        wait.until(lambda d: d.find_elements(By.ID, "runs-table"))

        # Submit from the page: the seed's dam break (about 8 s of CPU), to watch it run.
        d.get(server.url + "/#/submit?example=slosh/broken_dam_80x20")
        wait.until(lambda d: len(d.find_element(By.ID, "spec-editor").get_attribute("value")) > 100)
        d.find_element(By.ID, "labels").send_keys("campaign=web-test")
        d.find_element(By.ID, "submit").click()
        wait.until(lambda d: "#/run/" in d.current_url)
        run_id = d.current_url.split("#/run/")[1].split("?")[0]

        def live_samples():
            """(state, samples in the plot) as the page shows them."""
            state = d.find_element(By.CSS_SELECTOR, ".run-header .badge").text
            note = d.find_element(By.ID, "plot-note").text
            return state, int(note.split(" ")[0].replace(",", "")) if note[:1].isdigit() else 0

        WebDriverWait(d, 90).until(lambda d: live_samples()[0] == "RUNNING" and live_samples()[1] > 0)
        first = live_samples()
        time.sleep(2)
        second = live_samples()
        check(second[0] != "RUNNING" or second[1] > first[1],
              f"the plot grows while the run streams ({first} -> {second})")
        WebDriverWait(d, 120).until(lambda d: d.find_elements(By.CSS_SELECTOR, ".run-header .state-succeeded"))
        status, run = server.http("GET", f"/v1/runs/{run_id}", token="alice-token-0123456789")
        check(run.get("state") == "SUCCEEDED" and run.get("owner") == "alice",
              f"the page's run {run_id} is SUCCEEDED and alice's over the API")
        stored = next(int(c["samples"]) for c in run["channels"] if c["name"] == "kinetic_energy")
        WebDriverWait(d, 10).until(lambda d: live_samples()[1] >= stored)
        check(live_samples()[1] == stored, f"the plot holds every stored sample of kinetic_energy "
                                           f"({live_samples()[1]} of {stored})")
        # The plot: pixels of the first series' colour on uPlot's canvas.
        blue = 0
        for _ in range(40):
            blue = d.execute_script("""
              const c = document.querySelector('#plot canvas'); if (!c) return 0;
              const p = c.getContext('2d').getImageData(0, 0, c.width, c.height).data; let n = 0;
              for (let i = 0; i < p.length; i += 4)
                if (p[i+3] > 128 && Math.abs(p[i]-0x1f) < 40 && Math.abs(p[i+1]-0x6f) < 40 && Math.abs(p[i+2]-0xd1) < 40) n++;
              return n;""")
            if blue > 300:
                break
            time.sleep(0.25)
        check(blue > 300, f"the plot canvas is drawn ({blue} pixels of the first series' colour)")
        # Zoom with the wheel: the zoomed range is re-read from the server (ReadTimeHistory t0/t1).
        d.execute_script("""const o = document.querySelector('#plot .u-over'); const r = o.getBoundingClientRect();
          for (let k = 0; k < 3; ++k) o.dispatchEvent(new WheelEvent('wheel', {deltaY: -100, clientX: r.left + r.width / 2,
            clientY: r.top + r.height / 2, bubbles: true, cancelable: true}));""")
        reads = []
        for _ in range(40):
            reads = d.execute_script("return performance.getEntriesByType('resource').map(e => e.name)"
                                     ".filter(n => n.includes('/history?') && n.includes('t0='))")
            if reads:
                break
            time.sleep(0.1)
        check(len(reads) > 0, f"a wheel zoom re-reads its range from the server ({reads[:1]})")
        time.sleep(0.5)
        shot(d, "run")

        # The runs list: alice's run, not bob's.
        d.get(server.url + "/#/runs")
        wait.until(lambda d: d.find_elements(By.CSS_SELECTOR, "tr.run-row"))
        ids = [r.get_attribute("data-id") for r in d.find_elements(By.CSS_SELECTOR, "tr.run-row")]
        check(run_id in ids, "alice's run is listed")
        check(bob_run.get("id") not in ids and len(ids) == 1, f"bob's run is not listed (listed: {ids})")
        shot(d, "runs")

        # A bad spec: the violation beside its line.
        d.get(server.url + "/#/submit?example=rig/seed_nominal")
        wait.until(lambda d: len(d.find_element(By.ID, "spec-editor").get_attribute("value")) > 100)
        d.execute_script("""
          const e = document.getElementById('spec-editor'); const s = JSON.parse(e.value);
          s.rig.pendulum.length = -1; e.value = JSON.stringify(s, null, 2);
          e.dispatchEvent(new Event('input'));""")
        wait.until(lambda d: d.find_elements(By.CSS_SELECTOR, "#spec-errors .violation"))
        marks = [(m.get_attribute("title"), m.text) for m in d.find_elements(By.CSS_SELECTOR, "#spec-errors .violation")]
        check(any(f == "rig.pendulum.length" for f, _ in marks), f"the field error is shown beside the field: {marks}")
        shot(d, "submit_errors")
        status, listed = server.http("GET", "/v1/runs", token="alice-token-0123456789")
        check(len(listed.get("runs", [])) == 1, "the bad spec queued nothing")
    finally:
        if d:
            d.quit()
        server.stop()
    if failures:
        print(f"{len(failures)} failure(s); fsdynd log: {tmp}/fsdynd.log")
        return 1
    shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""bench/web: the web page's two speed figures, in headless Chromium against a real fsdynd (docs/web.md
"Speed"), each printed with its ratio to the goal:
  1. time to first paint of the runs list with 10,000 runs in the store: from navigation start to the frame
     after the first page of rows is in the table (median of 5 full page loads; goal 1000 ms);
  2. time to draw 1 million samples: a rig run of 2500 s at 100 Hz (250,001 samples per channel), four
     channels plotted = 1.0 million samples; from the run page's first GetRun to uPlot's first draw, through
     ReadTimeHistory max_points (median of 5 loads; goal 1000 ms). Also the same read without decimation
     (every sample over HTTP/JSON) for the ratio decimation buys.
Wall-clock times in the browser: this machine is shared, so run it on a quiet machine and repeat.
Usage: web_bench.py FSDYND [RUNS]
"""
import concurrent.futures
import os
import shutil
import statistics
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "python_client"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "web"))
from fsdynd_server import Fsdynd  # noqa: E402

GOAL_MS = 1000.0


def browser(profile):
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    o = webdriver.ChromeOptions()
    for f in ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
              "--disable-background-networking", "--disable-component-update", "--disable-sync",
              "--disable-dev-shm-usage", "--window-size=1400,1000", f"--user-data-dir={profile}"]:
        o.add_argument(f)
    return webdriver.Chrome(service=Service(shutil.which("chromedriver") or "/usr/bin/chromedriver"), options=o)


def timed_load(d, url, flag, reps=5):
    """Median ms (from navigation start) at which the page sets window[flag]."""
    out = []
    for _ in range(reps):
        d.get("about:blank")
        d.get(url)
        for _ in range(600):
            v = d.execute_script(f"return window.{flag} || null")
            if v:
                out.append(v)
                break
            time.sleep(0.05)
    return statistics.median(out), out


def wait_idle(server):
    """Until no run is queued or running, so that the workers do not share the CPU with the browser."""
    while True:
        _, r = server.http("GET", "/v1/runs?page_size=1&filter=" + "state%20%3D%20QUEUED%20AND%20state%20%3D%20RUNNING")
        if not r.get("totalSize"):
            return
        time.sleep(0.5)


def main():
    fsdynd = sys.argv[1]
    n_runs = int(sys.argv[2]) if len(sys.argv) > 2 else 10000
    tmp = tempfile.mkdtemp(prefix="fsdyn_webbench_")
    server = Fsdynd(fsdynd, tmp, workers=2, extra=["--max-queued", str(n_runs + 100)]).start()
    try:
        _, ex = server.http("GET", "/v1/examples")
        spec = next(e["spec"] for e in ex["examples"] if e["name"] == "rig/seed_nominal")
        tiny = dict(spec, rig=dict(spec["rig"], endTime=0.01), title="bench run")
        t0 = time.time()

        def create(k):
            s, r = server.http("POST", "/v1/runs", {"spec": dict(tiny, title=f"bench run {k}"),
                                                    "labels": {"batch": str(k % 10)}})
            assert s == 200, r
        with concurrent.futures.ThreadPoolExecutor(8) as pool:
            list(pool.map(create, range(n_runs)))
        print(f"created {n_runs} runs in {time.time() - t0:.1f} s", flush=True)
        wait_idle(server)

        big = dict(spec, rig=dict(spec["rig"], endTime=2500.0, sampleRate=100), title="1 million samples")
        t0 = time.time()
        _, run = server.http("POST", "/v1/runs", {"spec": big, "priority": 10})
        while True:
            _, run = server.http("POST", f"/v1/runs/{run['id']}:wait", {"timeout": "60s"})
            if run["state"] in ("SUCCEEDED", "FAILED", "CANCELLED"):
                break
        channels = ["lambda1", "lambda2", "beta", "psi_rate"]
        samples = sum(int(c["samples"]) for c in run["channels"] if c["name"] in channels)
        wait_idle(server)
        print(f"1M-sample run {run['id']} {run['state']} in {time.time() - t0:.1f} s: {samples} samples in {channels}")

        d = browser(os.path.join(tmp, "profile"))
        try:
            first, all_first = timed_load(d, server.url + "/#/runs", "__fsdyn_first_rows")
            print(f"web runs list first paint ({n_runs} runs): {first:.0f} ms median of {[round(x) for x in all_first]}"
                  f"; ratio to the {GOAL_MS:.0f} ms goal {first / GOAL_MS:.2f}")
            url = server.url + f"/#/run/{run['id']}?channels={','.join(channels)}"
            draw, all_draw = timed_load(d, url, "__fsdyn_plot_ms")
            drawn = d.execute_script("return window.__fsdyn_plot_points")
            parts = d.execute_script("return window.__fsdyn_plot_timing")
            print(f"web plot of {samples} samples (decimated to {drawn} points): {draw:.0f} ms median of "
                  f"{[round(x) for x in all_draw]}; ratio to the {GOAL_MS:.0f} ms goal {draw / GOAL_MS:.2f}")
            print("  the last load's parts: " + ", ".join(f"{k} {v:.0f} ms" for k, v in parts.items()))
            t0 = time.time()
            server.http("GET", f"/v1/runs/{run['id']}/history?channels={','.join(channels)}")
            full = (time.time() - t0) * 1000
            print(f"the same channels without decimation over HTTP/JSON (fetch only, no drawing): {full:.0f} ms;"
                  f" decimated page is {full / draw:.1f}x faster")
        finally:
            d.quit()
    finally:
        server.stop()
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()

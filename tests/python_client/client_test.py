#!/usr/bin/env python3
"""The Python client (clients/python, docs/python.md) installed the way a user installs it, offline, and used
against a real fsdynd with two users:
  - `pip install --no-build-isolation --no-index ./clients/python` into a fresh venv (system site packages:
    Debian's python3-grpcio, python3-protobuf, python3-numpy), which generates the stubs from proto/;
  - submit(example=) + wait() ends SUCCEEDED; history() equals the HTTP/JSON ReadTimeHistory of the same run
    sample by sample (the other transport is the reference; exact, both print 17 digits);
  - an invalid spec raises InvalidSpec carrying the violation `rig.pendulum.length`;
  - list(labels=) finds the run; another user's run is absent from list() and get() raises RunNotFound;
  - cancel() of a long run ends CANCELLED;
  - stream() of a live run survives a server restart (SIGKILL, then a new fsdynd on the same ports and
    database): the iterator resumes by itself and ends with the run SUCCEEDED, and the samples it delivered
    (after its restart marker) equal the stored history exactly;
  - docs/examples/sweep_stability_map.py runs and writes its PNG, and the unstable points it counted equal the
    sweep's own summary (unstable_points, of points).
Usage: client_test.py FSDYND REPO_ROOT WORK_DIR. Exit 0 pass, 1 fail, 77 skip (no venv/pip).
"""
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SKIP = 77
ALICE, BOB = "alice-token-0123456789", "bob-token-0123456789"


def install(repo, work):
    """A venv with the client installed from the repository, offline; returns its python."""
    venv = os.path.join(work, "venv")
    shutil.rmtree(venv, ignore_errors=True)
    if subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", venv]).returncode != 0:
        print("skip: python3 -m venv failed (Debian: python3-venv)")
        sys.exit(SKIP)
    py = os.path.join(venv, "bin", "python")
    # A copy, so that the build's generated files stay out of the source tree.
    src = os.path.join(work, "src")
    shutil.rmtree(src, ignore_errors=True)
    shutil.copytree(os.path.join(repo, "clients", "python"), os.path.join(src, "clients", "python"),
                    ignore=shutil.ignore_patterns("build", "*.egg-info", "_proto"))
    env = dict(os.environ, FSDYN_PROTO_DIR=os.path.join(repo, "proto"), PIP_NO_INDEX="1", PIP_FIND_LINKS="")
    subprocess.run([py, "-m", "pip", "install", "-q", "--no-build-isolation", "--no-index",
                    os.path.join(src, "clients", "python")], check=True, env=env, cwd=work)
    return py


def checks(fsdynd, repo):
    global REPO
    REPO = repo
    sys.path.insert(0, HERE)
    import numpy as np
    import fsdyn
    from fsdynd_server import Fsdynd

    failures = []

    def check(cond, what):
        print(("ok:   " if cond else "FAIL: ") + what, flush=True)
        if not cond:
            failures.append(what)

    tmp = tempfile.mkdtemp(prefix="fsdyn_py_")
    server = Fsdynd(fsdynd, tmp, tokens={ALICE: ("alice", "user"), BOB: ("bob", "user")}).start()
    try:
        alice = fsdyn.Client(server.grpc_addr, token=ALICE)
        bob = fsdyn.Client(server.grpc_addr, token=BOB)

        run = alice.submit(example="rig/seed_nominal", labels={"campaign": "py"})
        run.wait(timeout=60)
        check(run.state == "SUCCEEDED", f"submit(example=) + wait(): {run.state}")
        h = run.history(["lambda1", "beta"], as_frame=False)
        _, ref = server.http("GET", f"/v1/runs/{run.id}/history?channels=lambda1,beta", token=ALICE)
        ref = {s["channel"]: s for s in ref["series"]}
        check(set(h) == {"t", "lambda1", "beta"} and isinstance(h["t"], np.ndarray), f"history() keys {sorted(h)}")
        check(np.array_equal(h["t"], np.array(ref["lambda1"]["t"])) and
              np.array_equal(h["lambda1"], np.array(ref["lambda1"]["values"])) and
              np.array_equal(h["beta"], np.array(ref["beta"]["values"])),
              f"history() equals HTTP ReadTimeHistory sample by sample ({len(h['t'])} samples)")

        spec = alice.examples()["rig/seed_nominal"]
        spec["rig"]["pendulum"]["length"] = -1
        try:
            alice.submit(spec)
            check(False, "an invalid spec raises InvalidSpec")
        except fsdyn.InvalidSpec as e:
            fields = [v.field for v in e.violations]
            check("rig.pendulum.length" in fields, f"InvalidSpec carries the field violation ({fields})")

        listed = [r.id for r in alice.list(labels={"campaign": "py"})]
        check(listed == [run.id], f"list(labels=) finds the run ({listed})")
        bobs = bob.submit(example="rig/seed_nominal")
        check(bobs.id not in [r.id for r in alice.list()], "another user's run is not listed")
        try:
            alice.get(bobs.id)
            check(False, "another user's run is not found")
        except fsdyn.RunNotFound:
            check(True, "another user's run raises RunNotFound")

        long_spec = dict(spec)
        long_spec["rig"] = dict(spec["rig"], end_time=3000.0)
        long_spec["rig"]["pendulum"] = dict(spec["rig"]["pendulum"], length=0.1625)
        long_run = alice.submit(long_spec)
        long_run.cancel()
        long_run.wait(timeout=60)
        check(long_run.state == "CANCELLED", f"cancel(): {long_run.state}")

        # Resume across a server restart.
        live_spec = dict(long_spec)
        live_spec["rig"] = dict(long_spec["rig"], end_time=150.0)
        live = alice.submit(live_spec)
        got_t, got_v, chunks, restarted = [], [], 0, False
        for c in live.stream(["lambda1"]):
            if c.restarted:
                got_t, got_v, restarted = [], [], True
            got_t.append(c.t)
            got_v.append(c.values)
            chunks += 1
            if chunks == 2:
                server.stop(kill=True)
                server.start()
        check(live.proto.attempt == 2, f"the run was restarted by the new server (attempt {live.proto.attempt})")
        check(live.state == "SUCCEEDED", f"stream() ended with the run {live.state} after the restart "
                                         f"(attempt {live.proto.attempt}, restart marker {restarted})")
        stored = live.history(["lambda1"], as_frame=False)
        t, v = np.concatenate(got_t), np.concatenate(got_v)
        check(np.array_equal(t, stored["t"]) and np.array_equal(v, stored["lambda1"]),
              f"the resumed stream delivered the stored history exactly ({len(t)} vs {len(stored['t'])} samples)")

        # The docs' example (docs/python.md) end to end, when matplotlib is installed.
        try:
            import matplotlib  # noqa: F401
        except ImportError:
            print("note: no matplotlib (python3-matplotlib); the docs' example is not run")
        else:
            png = os.path.join(tmp, "stability_map.png")
            example = os.path.join(REPO, "docs", "examples", "sweep_stability_map.py")
            r = subprocess.run([sys.executable, example, png], env=dict(os.environ, FSDYN_ADDR=server.grpc_addr,
                                                                        FSDYN_TOKEN=ALICE), capture_output=True, text=True)
            print(r.stdout.strip())
            # The script's count of unstable points (its verdict == 2 cells) against the sweep's own summary.
            made = next(iter(alice.list(labels={"notebook": "stability-map"})), None)
            want = f"{int(made.summary['unstable_points'])} of {int(made.summary['points'])} points unstable" if made else "?"
            check(r.returncode == 0 and os.path.getsize(png) > 10000 and want in r.stdout,
                  f"docs/examples/sweep_stability_map.py writes its map (rc {r.returncode}{' ' + r.stderr[-300:] if r.returncode else ''})")
    finally:
        server.stop()
    if failures:
        print(f"{len(failures)} failure(s); fsdynd log {tmp}/fsdynd.log")
        return 1
    shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    if sys.argv[1] == "--checks":
        sys.exit(checks(sys.argv[2], sys.argv[3]))
    fsdynd_bin, repo, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    python = install(repo, work)
    sys.exit(subprocess.run([python, os.path.abspath(__file__), "--checks", os.path.abspath(fsdynd_bin),
                             os.path.abspath(repo)],
                            cwd=work).returncode)

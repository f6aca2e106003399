"""A real fsdynd for the Python-driven tests (tests/python_client, tests/web): started on loopback with a
temporary database and a token file, stopped (SIGTERM, then SIGKILL) at the end; restartable on the same
ports and database to test resumes."""
import os
import re
import signal
import subprocess
import time
import urllib.request
import json


class Fsdynd:
    def __init__(self, binary, workdir, tokens=None, workers=2, extra=()):
        """tokens: {token: (user, role)}; none means no authentication."""
        self.binary, self.workdir, self.workers, self.extra = binary, workdir, workers, list(extra)
        self.db = os.path.join(workdir, "fsdyn.db")
        self.token_file = None
        if tokens:
            self.token_file = os.path.join(workdir, "tokens.txt")
            with open(self.token_file, "w") as f:
                for tok, (user, role) in tokens.items():
                    f.write(f"{tok} {user} {role}\n")
        self.grpc_port = self.http_port = 0
        self.proc = None

    def start(self):
        args = [self.binary, "--db", self.db, "--host", "127.0.0.1", "--grpc-port", str(self.grpc_port),
                "--http-port", str(self.http_port), "--workers", str(self.workers)] + self.extra
        if self.token_file:
            args += ["--token-file", self.token_file]
        log = open(os.path.join(self.workdir, "fsdynd.log"), "a")
        self.proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=log, text=True)
        deadline = time.time() + 30
        while time.time() < deadline:
            line = self.proc.stdout.readline()
            if not line:
                break
            m = re.search(r"fsdynd ready grpc_port=(\d+) http_port=(\d+)", line)
            if m:
                self.grpc_port, self.http_port = int(m.group(1)), int(m.group(2))
                return self
        self.proc.kill()
        raise RuntimeError("fsdynd did not start; see " + log.name)

    def stop(self, kill=False):
        if not self.proc or self.proc.poll() is not None:
            return
        self.proc.send_signal(signal.SIGKILL if kill else signal.SIGTERM)
        try:
            self.proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()

    @property
    def grpc_addr(self):
        return f"127.0.0.1:{self.grpc_port}"

    @property
    def url(self):
        return f"http://127.0.0.1:{self.http_port}"

    def http(self, method, path, body=None, token=None):
        """One HTTP/JSON call: (status, parsed JSON or raw bytes)."""
        req = urllib.request.Request(self.url + path, method=method,
                                     data=None if body is None else json.dumps(body).encode())
        if body is not None:
            req.add_header("Content-Type", "application/json")
        if token:
            req.add_header("Authorization", "Bearer " + token)
        try:
            with urllib.request.urlopen(req, timeout=60) as r:
                data, status, ctype = r.read(), r.status, r.headers.get("Content-Type", "")
        except urllib.error.HTTPError as e:
            data, status, ctype = e.read(), e.code, e.headers.get("Content-Type", "")
        return status, (json.loads(data) if ctype.startswith("application/json") else data)

#!/usr/bin/env python3
"""An independent client: Python stubs generated from proto/ at build time (protoc --python_out --grpc_out
with grpc_python_plugin) drive a real fsdynd that this script starts on ephemeral loopback ports with a
temporary database. Checks the Runs service end to end (create with request_id twice, wait, get, list with
filter and pages, stream vs ReadTimeHistory sample by sample, resume by after_seq, cancel, delete), the
error details of an invalid spec (google.rpc.Status in grpc-status-details-bin, BadRequest violations),
the health service (raw bytes, no generated stub), and that SIGTERM exits 0.

Usage: python_client_test.py FSDYND STUB_DIR. Exit 0 pass, 1 fail, 77 skip (no rig kind in this build).
"""
import os
import re
import signal
import subprocess
import sys
import tempfile
import time

fsdynd, stub_dir = sys.argv[1], sys.argv[2]
sys.path.insert(0, stub_dir)

import grpc  # noqa: E402
from google.protobuf import json_format  # noqa: E402
from google.rpc import error_details_pb2, status_pb2  # noqa: E402
from fsdyn.v1 import runs_pb2, runs_pb2_grpc  # noqa: E402

SKIP = 77
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what, flush=True)


def start_server(tmp):
    log = open(os.path.join(tmp, "fsdynd.log"), "w")
    proc = subprocess.Popen([fsdynd, "--db", os.path.join(tmp, "py.db"), "--grpc-port", "0", "--http-port", "0",
                             "--workers", "2", "--host", "127.0.0.1"],
                            stdout=subprocess.PIPE, stderr=log, text=True)
    deadline = time.time() + 30
    while time.time() < deadline:
        line = proc.stdout.readline()
        if not line:
            break
        m = re.search(r"fsdynd ready grpc_port=(\d+) http_port=(-?\d+)", line)
        if m:
            return proc, int(m.group(1))
    proc.kill()
    sys.exit("fsdynd did not print its ready line; see " + log.name)


def details_of(err):
    """google.rpc.Status from the grpc-status-details-bin trailer, or None."""
    for key, value in err.trailing_metadata() or ():
        if key == "grpc-status-details-bin":
            st = status_pb2.Status()
            st.ParseFromString(value)
            return st
    return None


def stretch(spec, factor):
    """The spec with its simulated end time times `factor`, and that field's path ("rig.end_time")."""
    out = runs_pb2.RunSpec()
    out.CopyFrom(spec)
    kind = out.WhichOneof("kind")
    msg, path = getattr(out, kind), kind
    for _ in range(2):
        for name in ("end_time", "t_end", "duration"):
            f = msg.DESCRIPTOR.fields_by_name.get(name)
            if f is not None and f.type == f.TYPE_DOUBLE and f.label != f.LABEL_REPEATED:
                setattr(msg, name, getattr(msg, name) * factor)
                return out, path + "." + name
        if "base" not in msg.DESCRIPTOR.fields_by_name:
            break
        msg, path = msg.base, path + ".base"
    return out, None


def wait_terminal(stub, run_id, seconds=120):
    deadline = time.time() + seconds
    while time.time() < deadline:
        run = stub.WaitRun(runs_pb2.WaitRunRequest(id=run_id, timeout={"seconds": 5}), timeout=15)
        if run.state in (runs_pb2.Run.SUCCEEDED, runs_pb2.Run.FAILED, runs_pb2.Run.CANCELLED):
            return run
    raise AssertionError("run %s not terminal" % run_id)


def main():
    tmp = tempfile.mkdtemp(prefix="fsdyn_py_")
    proc, port = start_server(tmp)
    try:
        channel = grpc.insecure_channel("127.0.0.1:%d" % port)
        grpc.channel_ready_future(channel).result(timeout=10)
        stub = runs_pb2_grpc.RunsStub(channel)

        # Health, by raw bytes: HealthCheckRequest{} is empty; the answer is field 1 = 1 (SERVING).
        health = channel.unary_unary("/grpc.health.v1.Health/Check", request_serializer=lambda b: b,
                                     response_deserializer=lambda b: b)
        check(health(b"", timeout=5) == b"\x08\x01", "health Check answers SERVING")

        examples = stub.ListExamples(runs_pb2.ListExamplesRequest(), timeout=10).examples
        rig = [e for e in examples if e.kind == "rig"]
        if not rig:
            print("SKIP: no rig example on this server (rig kind not built)")
            return SKIP
        ex = next((e for e in rig if e.name == "rig/seed_nominal"), rig[0])
        try:  # examples are embedded whatever the build; validate_only tells whether the kind runs here
            stub.CreateRun(runs_pb2.CreateRunRequest(example=ex.name, validate_only=True), timeout=10)
        except grpc.RpcError as err:
            print("SKIP: %s does not validate on this server: %s" % (ex.name, err.details()))
            return SKIP

        # Idempotent create.
        req = runs_pb2.CreateRunRequest(spec=ex.spec, request_id="0b9a3c1e-5f2d-4e8a-b6c7-d8e9f0a1b2c3",
                                        labels={"client": "python"})
        a = stub.CreateRun(req, timeout=10)
        b = stub.CreateRun(req, timeout=10)
        check(a.id == b.id, "same request_id gives the same run")
        done = wait_terminal(stub, a.id)
        check(done.state == runs_pb2.Run.SUCCEEDED, "run succeeds (state %s)" % runs_pb2.Run.State.Name(done.state))
        check(stub.GetRun(runs_pb2.GetRunRequest(id="runs/" + a.id), timeout=10).id == a.id, "GetRun runs/ID")

        # Stream vs ReadTimeHistory, sample by sample.
        chunks = list(stub.StreamRunResults(runs_pb2.StreamRunResultsRequest(id=a.id), timeout=60))
        check(chunks and chunks[-1].HasField("run") and chunks[-1].run.state == runs_pb2.Run.SUCCEEDED,
              "stream ends with the terminal run")
        streamed = {}
        seqs = []
        for c in chunks:
            if c.channel:
                streamed.setdefault(c.channel, ([], []))
                streamed[c.channel][0].extend(c.t)
                streamed[c.channel][1].extend(c.values)
                seqs.append(c.seq)
        check(seqs == sorted(set(seqs)), "seq strictly increasing")
        hist = stub.ReadTimeHistory(runs_pb2.ReadTimeHistoryRequest(id=a.id), timeout=30)
        for s in hist.series:
            t, v = streamed.get(s.channel, ([], []))
            check(list(s.t) == t and list(s.values) == v, "stream equals history for " + s.channel)
        if len(seqs) >= 2:
            mid = seqs[len(seqs) // 2]
            rest = [c.seq for c in stub.StreamRunResults(runs_pb2.StreamRunResultsRequest(id=a.id, after_seq=mid),
                                                         timeout=60) if c.channel]
            check(rest == [s for s in seqs if s > mid], "after_seq resumes after the given seq")

        # List with a filter, paged.
        for _ in range(2):
            stub.CreateRun(runs_pb2.CreateRunRequest(example=ex.name, labels={"client": "python"}), timeout=10)
        ids, token, pages = set(), "", 0
        while True:
            page = stub.ListRuns(runs_pb2.ListRunsRequest(filter='labels.client = "python"', page_size=1,
                                                          page_token=token), timeout=10)
            ids.update(r.id for r in page.runs)
            pages += 1
            token = page.next_page_token
            if not token or pages > 10:
                break
        check(len(ids) == 3 and pages == 3, "three runs over three pages (got %d over %d)" % (len(ids), pages))

        # Invalid spec: INVALID_ARGUMENT with BadRequest field violations in the details trailer.
        bad, time_field = stretch(ex.spec, -1.0)
        try:
            stub.CreateRun(runs_pb2.CreateRunRequest(spec=bad), timeout=10)
            check(False, "negative end_time refused")
        except grpc.RpcError as err:
            check(err.code() == grpc.StatusCode.INVALID_ARGUMENT, "INVALID_ARGUMENT for a bad spec")
            st = details_of(err)
            check(st is not None, "grpc-status-details-bin present")
            fields = []
            for d in (st.details if st else []):
                if d.Is(error_details_pb2.BadRequest.DESCRIPTOR):
                    br = error_details_pb2.BadRequest()
                    d.Unpack(br)
                    fields += [v.field for v in br.field_violations]
            check(time_field in fields, "violation names %s (got %s)" % (time_field, fields))

        # Not found.
        try:
            stub.GetRun(runs_pb2.GetRunRequest(id="nope"), timeout=10)
            check(False, "unknown id refused")
        except grpc.RpcError as err:
            check(err.code() == grpc.StatusCode.NOT_FOUND, "NOT_FOUND for an unknown id")

        # Cancel a long run, then delete it.
        long_spec, _ = stretch(ex.spec, 2000.0)
        lr = stub.CreateRun(runs_pb2.CreateRunRequest(spec=long_spec), timeout=10)
        stub.CancelRun(runs_pb2.CancelRunRequest(id=lr.id), timeout=10)
        check(wait_terminal(stub, lr.id, 30).state == runs_pb2.Run.CANCELLED, "cancelled run ends CANCELLED")
        stub.DeleteRun(runs_pb2.DeleteRunRequest(id=lr.id), timeout=10)
        try:
            stub.GetRun(runs_pb2.GetRunRequest(id=lr.id), timeout=10)
            check(False, "deleted run is gone")
        except grpc.RpcError as err:
            check(err.code() == grpc.StatusCode.NOT_FOUND, "deleted run is NOT_FOUND")

        # JSON mapping round trip of a Run (lowerCamelCase field names).
        js = json_format.MessageToJson(done)
        check('"lastSeq"' in js, "JSON mapping uses lowerCamelCase")
        channel.close()
    finally:
        proc.send_signal(signal.SIGTERM)
        try:
            code = proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            proc.kill()
            code = None
        check(code == 0, "SIGTERM exits 0 (got %s)" % code)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

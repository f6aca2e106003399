"""Client and Run: the fsdyn Runs API (proto/fsdyn/v1/runs.proto, docs/api.md) for scripts and notebooks.

    import fsdyn
    c = fsdyn.Client("127.0.0.1:7450", token="...")       # token: also $FSDYN_TOKEN
    run = c.submit(example="rig/sweep_s3_iyy")             # or c.submit(spec_dict) / c.submit("case.json")
    run.wait()
    h = run.history(["param1", "max_real_part"])          # dict of numpy arrays, or a pandas DataFrame

A Client is safe to share between threads (one gRPC channel). Calls raise FsdynError (errors.py) with the
field violations the server named. docs/python.md.
"""
import json
import os
import time
import uuid
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, Iterator, List, Optional, Sequence, Union

import grpc
import numpy as np
from google.protobuf import json_format

from ._proto.fsdyn.v1 import runs_pb2, runs_pb2_grpc
from .errors import FsdynError, from_rpc_error

TERMINAL = ("SUCCEEDED", "FAILED", "CANCELLED")
# Codes after which a stream or a wait is retried: the server is restarting, draining or unreachable.
_RETRY = (grpc.StatusCode.UNAVAILABLE, grpc.StatusCode.DEADLINE_EXCEEDED)


@dataclass
class Chunk:
    """One message of a result stream: a stored chunk of one channel (`seq`, `channel`, `unit`, `t`,
    `values` as numpy arrays), or a heartbeat (`channel` empty, `fraction` and `sim_time` set).
    `restarted` is set on the first chunk after the server restarted the run from the beginning (a run found
    RUNNING at a server's start is requeued, attempt + 1, and its stored samples are written again): what was
    received before it is void."""
    seq: int
    channel: str
    unit: str
    t: np.ndarray
    values: np.ndarray
    fraction: float
    sim_time: float
    restarted: bool = False


class Client:
    def __init__(self, addr: Optional[str] = None, token: Optional[str] = None, *,
                 root_certificates: Optional[bytes] = None, timeout: float = 30.0):
        """addr: "host:port" of fsdynd's gRPC port (default $FSDYN_ADDR or 127.0.0.1:7450); token: bearer
        token (default $FSDYN_TOKEN); root_certificates: PEM bytes for TLS (default plaintext)."""
        self.addr = addr or os.environ.get("FSDYN_ADDR", "127.0.0.1:7450")
        token = token if token is not None else os.environ.get("FSDYN_TOKEN", "")
        self._metadata = (("authorization", f"Bearer {token}"),) if token else ()
        self.timeout = timeout
        if root_certificates is not None:
            self._channel = grpc.secure_channel(self.addr, grpc.ssl_channel_credentials(root_certificates))
        else:
            self._channel = grpc.insecure_channel(self.addr)
        self._stub = runs_pb2_grpc.RunsStub(self._channel)

    def close(self):
        self._channel.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _call(self, method, request, timeout=None, retry_unavailable=False):
        deadline = time.monotonic() + (timeout or self.timeout)
        while True:
            try:
                return getattr(self._stub, method)(request, metadata=self._metadata, timeout=timeout or self.timeout)
            except grpc.RpcError as e:
                if not (retry_unavailable and e.code() in _RETRY and time.monotonic() < deadline):
                    raise from_rpc_error(e) from None
                time.sleep(0.5)

    # Runs ---------------------------------------------------------------------------------------------

    def submit(self, spec: Union[dict, str, Path, None] = None, *, example: str = "", title: str = "",
               labels: Optional[Dict[str, str]] = None, priority: int = 0, request_id: Optional[str] = None,
               validate_only: bool = False) -> "Run":
        """Queues a run of `spec` (a RunSpec as a dict, a JSON text, or a case file's path) or of a built-in
        `example` ("rig/seed_nominal"). A request_id (default: a new UUID) makes a retry return the first
        run. Raises InvalidSpec with every field violation."""
        req = runs_pb2.CreateRunRequest(request_id=request_id or str(uuid.uuid4()), validate_only=validate_only,
                                        priority=priority, labels=labels or {})
        if example:
            if spec is not None:
                raise ValueError("submit: give a spec or an example, not both")
            req.example = example
        elif spec is None:
            raise ValueError("submit: give a spec (dict, JSON text or case-file path) or example=NAME")
        else:
            if isinstance(spec, Path) or (isinstance(spec, str) and not spec.lstrip().startswith("{")):
                spec = Path(spec).read_text()
            text = spec if isinstance(spec, str) else json.dumps(spec)
            try:
                json_format.Parse(text, req.spec)
            except json_format.ParseError as e:
                raise FsdynError(grpc.StatusCode.INVALID_ARGUMENT, f"spec is not a valid RunSpec: {e}") from None
        if title:
            req.spec.title = title
        return Run(self, self._call("CreateRun", req, retry_unavailable=True))

    def get(self, run_id: str) -> "Run":
        return Run(self, self._call("GetRun", runs_pb2.GetRunRequest(id=run_id)))

    def list(self, filter: str = "", *, kind: str = "", state: Union[str, Sequence[str]] = (),
             labels: Optional[Dict[str, str]] = None, order_by: str = "", page_size: int = 200,
             limit: Optional[int] = None) -> Iterator["Run"]:
        """Runs matching an AIP-160 `filter` (docs/api.md "Filters"), and/or the shorthands kind=, state=
        (one or several), labels= (all must match); newest first unless order_by. Pages are fetched as the
        iterator advances; `limit` stops after that many runs."""
        terms = [filter] if filter else []
        if kind:
            terms.append(f'kind = "{kind}"')
        for s in [state] if isinstance(state, str) else state:
            terms.append(f"state = {s}")
        for k, v in (labels or {}).items():
            terms.append(f'labels.{k} = "{v}"')
        req = runs_pb2.ListRunsRequest(filter=" AND ".join(terms), order_by=order_by, page_size=page_size)
        n = 0
        while True:
            page = self._call("ListRuns", req)
            for r in page.runs:
                if limit is not None and n >= limit:
                    return
                n += 1
                yield Run(self, r)
            if not page.next_page_token:
                return
            req.page_token = page.next_page_token

    def cancel(self, run_id: str) -> "Run":
        return Run(self, self._call("CancelRun", runs_pb2.CancelRunRequest(id=run_id)))

    def delete(self, run_id: str) -> None:
        self._call("DeleteRun", runs_pb2.DeleteRunRequest(id=run_id))

    def examples(self) -> Dict[str, dict]:
        """The built-in case files: name -> RunSpec as a dict."""
        r = self._call("ListExamples", runs_pb2.ListExamplesRequest())
        return {e.name: json_format.MessageToDict(e.spec, preserving_proto_field_name=True) for e in r.examples}


class Run:
    """A run as last read from the server (`proto`: the fsdyn.v1.Run message). Methods that talk to the
    server refresh it."""

    def __init__(self, client: Client, proto):
        self._client = client
        self.proto = proto

    def __repr__(self):
        return f"<fsdyn.Run {self.id} {self.kind} {self.state}>"

    id = property(lambda self: self.proto.id)
    kind = property(lambda self: self.proto.kind)
    title = property(lambda self: self.proto.spec.title)
    labels = property(lambda self: dict(self.proto.labels))
    state = property(lambda self: runs_pb2.Run.State.Name(self.proto.state))
    done = property(lambda self: self.state in TERMINAL)
    channels = property(lambda self: {c.name: c.unit for c in self.proto.channels})
    progress = property(lambda self: self.proto.progress.fraction)

    @property
    def summary(self) -> Dict[str, Union[float, str]]:
        return {e.key: (e.text if e.text else e.number) for e in self.proto.summary}

    @property
    def spec(self) -> dict:
        return json_format.MessageToDict(self.proto.spec, preserving_proto_field_name=True)

    @property
    def error(self) -> str:
        return self.proto.error.message

    def refresh(self) -> "Run":
        self.proto = self._client._call("GetRun", runs_pb2.GetRunRequest(id=self.id), retry_unavailable=True)
        return self

    def wait(self, timeout: Optional[float] = None, *, check: bool = False) -> "Run":
        """Blocks until the run has ended (or `timeout` seconds passed), surviving server restarts; returns
        self. With check=True a FAILED or CANCELLED run raises FsdynError with the run's error."""
        deadline = None if timeout is None else time.monotonic() + timeout
        while not self.done:
            left = 60.0 if deadline is None else max(0.0, min(60.0, deadline - time.monotonic()))
            if deadline is not None and left <= 0:
                break
            req = runs_pb2.WaitRunRequest(id=self.id)
            req.timeout.FromMilliseconds(int(left * 1000))
            try:
                self.proto = self._client._stub.WaitRun(req, metadata=self._client._metadata, timeout=left + 10)
            except grpc.RpcError as e:
                if e.code() not in _RETRY:
                    raise from_rpc_error(e) from None
                time.sleep(0.5)
        if check and self.state in ("FAILED", "CANCELLED"):
            raise FsdynError(grpc.StatusCode.ABORTED, f"run {self.id} {self.state}: {self.error}", reason=self.state)
        return self

    def stream(self, channels: Sequence[str] = (), after_seq: int = 0, *, heartbeats: bool = False,
               reconnect_timeout: float = 120.0) -> Iterator[Chunk]:
        """Yields the run's result chunks after `after_seq` as they are stored, until the run has ended.
        A dropped stream (server restart, drain, network) is resumed after the last seq received, for up to
        `reconnect_timeout` seconds of failed attempts; the iterator ends only on the stream's final message
        (docs/api.md "Result streams"), after which the Run is refreshed to the terminal state."""
        last = after_seq
        last_t: Dict[str, float] = {}  # per channel, to see a restarted run's samples begin again
        failing_since = None
        while True:
            req = runs_pb2.StreamRunResultsRequest(id=self.id, after_seq=last, channels=list(channels))
            try:
                for m in self._client._stub.StreamRunResults(req, metadata=self._client._metadata):
                    failing_since = None
                    if m.HasField("run"):
                        self.proto = m.run
                        return
                    last = max(last, m.seq)
                    restarted = bool(m.channel and m.t and m.channel in last_t and m.t[0] <= last_t[m.channel])
                    if restarted:
                        last_t.clear()
                    if m.channel and m.t:
                        last_t[m.channel] = m.t[-1]
                    if m.channel or heartbeats:
                        yield Chunk(m.seq, m.channel, m.unit, np.asarray(m.t), np.asarray(m.values),
                                    m.progress.fraction, m.progress.sim_time, restarted)
            except grpc.RpcError as e:
                if e.code() not in _RETRY:
                    raise from_rpc_error(e) from None
            # Ended without the final message: resume after `last`.
            failing_since = failing_since or time.monotonic()
            if time.monotonic() - failing_since > reconnect_timeout:
                raise FsdynError(grpc.StatusCode.UNAVAILABLE,
                                 f"stream of run {self.id}: no server for {reconnect_timeout:.0f} s (last seq {last})")
            time.sleep(0.5)

    def history(self, channels: Sequence[str] = (), *, t0: Optional[float] = None, t1: Optional[float] = None,
                max_points: int = 0, as_frame: Optional[bool] = None):
        """Stored samples of `channels` (all when empty), optionally in [t0, t1] and min-max decimated to
        max_points per channel. Returns a dict of numpy arrays: "t" and one array per channel when the
        channels share their time axis, else per channel "NAME" and "NAME.t". With pandas installed (or
        as_frame=True) a DataFrame indexed by t (outer-joined when the axes differ)."""
        req = runs_pb2.ReadTimeHistoryRequest(id=self.id, channels=list(channels), max_points=max_points)
        if t0 is not None:
            req.t0 = t0
        if t1 is not None:
            req.t1 = t1
        h = self._client._call("ReadTimeHistory", req, timeout=max(self._client.timeout, 120))
        series = [(s.channel, np.asarray(s.t), np.asarray(s.values)) for s in h.series]
        if as_frame is None:
            try:
                import pandas  # noqa: F401
                as_frame = True
            except ImportError:
                as_frame = False
        if as_frame:
            import pandas as pd
            cols = [pd.Series(v, index=pd.Index(t, name="t"), name=name) for name, t, v in series]
            return pd.concat(cols, axis=1) if cols else pd.DataFrame()
        shared = len(series) > 0 and all(np.array_equal(t, series[0][1]) for _, t, _ in series)
        if shared:
            out = {"t": series[0][1]}
            out.update({name: v for name, _, v in series})
            return out
        out = {}
        for name, t, v in series:
            out[name], out[name + ".t"] = v, t
        return out

    def cancel(self) -> "Run":
        self.proto = self._client.cancel(self.id).proto
        return self

    def delete(self) -> None:
        self._client.delete(self.id)

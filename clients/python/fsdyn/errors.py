"""Errors of the fsdyn API as Python exceptions: the gRPC status code, the server's message, and the
google.rpc details it sent (docs/api.md "Errors"): every field violation of an invalid spec (BadRequest),
the reason (ErrorInfo) and the limit (QuotaFailure)."""
from dataclasses import dataclass, field
from typing import List, Optional

import grpc


@dataclass(frozen=True)
class FieldViolation:
    field: str          # path in the spec, proto names: "rig.pendulum.length"
    description: str    # the rule: "must be > 0"

    def __str__(self):
        return f"{self.field}: {self.description}"


class FsdynError(Exception):
    """A refused or failed call. `code` is a grpc.StatusCode, `reason` the ErrorInfo reason (INVALID_SPEC,
    RUN_NOT_FOUND, LIMIT_EXCEEDED, ...), `violations` every FieldViolation, `quota` the limits named."""

    def __init__(self, code, message, reason="", violations=None, quota=None):
        self.code = code
        self.message = message
        self.reason = reason
        self.violations: List[FieldViolation] = list(violations or [])
        self.quota: List[str] = list(quota or [])
        text = f"{code.name if code else 'ERROR'}: {message}"
        if self.violations:
            text += "\n" + "\n".join(f"  {v}" for v in self.violations)
        super().__init__(text)


class InvalidSpec(FsdynError):
    """INVALID_ARGUMENT: the spec (or a parameter) broke the rules listed in `violations`."""


class RunNotFound(FsdynError):
    """NOT_FOUND: no such run for this caller (another user's run looks the same)."""


class LimitExceeded(FsdynError):
    """RESOURCE_EXHAUSTED: a size, queue or stream limit (named in `quota`)."""


_CLASSES = {
    grpc.StatusCode.INVALID_ARGUMENT: InvalidSpec,
    grpc.StatusCode.NOT_FOUND: RunNotFound,
    grpc.StatusCode.RESOURCE_EXHAUSTED: LimitExceeded,
}


def from_rpc_error(err: grpc.RpcError) -> FsdynError:
    """The FsdynError of a failed call, with the details decoded from grpc-status-details-bin."""
    from ._proto.google.rpc import error_details_pb2, status_pb2

    code: Optional[grpc.StatusCode] = err.code() if hasattr(err, "code") else None
    message = err.details() if hasattr(err, "details") else str(err)
    reason, violations, quota = "", [], []
    for key, value in (err.trailing_metadata() or ()) if hasattr(err, "trailing_metadata") else ():
        if key != "grpc-status-details-bin":
            continue
        status = status_pb2.Status()
        status.ParseFromString(value)
        for any_ in status.details:
            if any_.Is(error_details_pb2.BadRequest.DESCRIPTOR):
                br = error_details_pb2.BadRequest()
                any_.Unpack(br)
                violations += [FieldViolation(v.field, v.description) for v in br.field_violations]
            elif any_.Is(error_details_pb2.ErrorInfo.DESCRIPTOR):
                info = error_details_pb2.ErrorInfo()
                any_.Unpack(info)
                reason = info.reason
            elif any_.Is(error_details_pb2.QuotaFailure.DESCRIPTOR):
                qf = error_details_pb2.QuotaFailure()
                any_.Unpack(qf)
                quota += [f"{v.subject}: {v.description}" for v in qf.violations]
    return _CLASSES.get(code, FsdynError)(code, message, reason, violations, quota)

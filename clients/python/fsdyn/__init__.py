"""fsdyn: the Python client of the fsdyn simulation service (docs/python.md)."""
from .client import Chunk, Client, Run, TERMINAL
from .errors import FieldViolation, FsdynError, InvalidSpec, LimitExceeded, RunNotFound

__all__ = ["Client", "Run", "Chunk", "TERMINAL", "FsdynError", "InvalidSpec", "RunNotFound", "LimitExceeded",
           "FieldViolation"]

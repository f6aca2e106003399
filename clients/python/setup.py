"""Builds the fsdyn client: generates the gRPC stubs of the API from the repository's proto/ at build time
(grpc_tools when installed, else `protoc` + `grpc_python_plugin` from Debian's protobuf-compiler-grpc), into
the private package fsdyn._proto, with the generated imports rewritten to point there (so the stubs do not
claim the top-level `google` or `fsdyn.v1` names). docs/python.md "Installing".

The proto directory is ../../proto (pip builds a local directory in place), or $FSDYN_PROTO_DIR.
"""
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import setup

HERE = Path(__file__).resolve().parent
OUT = HERE / "fsdyn" / "_proto"
PROTO_PACKAGES = ["fsdyn/v1", "google/rpc"]


def proto_dir():
    d = Path(os.environ.get("FSDYN_PROTO_DIR", HERE.parent.parent / "proto"))
    if not (d / "fsdyn" / "v1" / "runs.proto").is_file():
        sys.exit(f"fsdyn client: no proto/fsdyn/v1/runs.proto under {d}; install from the repository "
                 "(pip install --no-build-isolation ./clients/python) or set FSDYN_PROTO_DIR")
    return d


def protoc_command(src):
    try:
        import grpc_tools  # noqa: F401
        from grpc_tools import protoc  # noqa: F401
        return [sys.executable, "-m", "grpc_tools.protoc", f"-I{src}"]
    except ImportError:
        pass
    protoc, plugin = shutil.which("protoc"), shutil.which("grpc_python_plugin")
    if not protoc or not plugin:
        sys.exit("fsdyn client: needs grpc_tools, or protoc and grpc_python_plugin "
                 "(Debian: apt-get install protobuf-compiler protobuf-compiler-grpc)")
    return [protoc, f"-I{src}", f"--plugin=protoc-gen-grpc_python={plugin}"]


def generate_stubs():
    src = proto_dir()
    files = sorted(str(p.relative_to(src)) for pkg in PROTO_PACKAGES for p in (src / pkg).glob("*.proto"))
    if OUT.exists():
        shutil.rmtree(OUT)
    OUT.mkdir(parents=True)
    subprocess.run(protoc_command(src) + [f"--python_out={OUT}", f"--grpc_python_out={OUT}"] + files, check=True)
    # Packages for every generated folder, and imports rewritten into fsdyn._proto.
    for d in [OUT] + [p for p in OUT.rglob("*") if p.is_dir()]:
        (d / "__init__.py").touch()
    for f in OUT.rglob("*_pb2*.py"):
        text = f.read_text()
        text = re.sub(r"^from (fsdyn\.v1|google\.rpc) import", r"from fsdyn._proto.\1 import", text, flags=re.M)
        text = re.sub(r"^import (fsdyn\.v1|google\.rpc)\.", r"import fsdyn._proto.\1.", text, flags=re.M)
        f.write_text(text)


def stub_packages():
    return ["fsdyn._proto"] + ["fsdyn._proto." + p.replace("/", ".") for p in ["fsdyn", "google"] + PROTO_PACKAGES]


# Every setuptools step (metadata, build, sdist) lists the stub packages, so they are generated first, each
# time setup.py runs (protoc takes a fraction of a second); an sdist carries them already generated.
if not (OUT / "fsdyn" / "v1" / "runs_pb2.py").is_file() or (HERE.parent.parent / "proto").is_dir():
    generate_stubs()
setup(packages=["fsdyn"] + stub_packages())

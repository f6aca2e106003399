#!/usr/bin/env python3
"""The committed bundle is built from the committed sources (docs/web.md "Building the page"): the SHA-256 of
every input that `make web` recorded in server/web/dist/sources.sha256 equals the file's now, and no source
file is missing from the record. Fails when server/web/src/ changed without `make web`. No Node needed.
Usage: bundle_test.py REPO_ROOT"""
import hashlib
import os
import sys

web = os.path.join(sys.argv[1], "server", "web")
recorded = {}
with open(os.path.join(web, "dist", "sources.sha256")) as f:
    for line in f:
        digest, name = line.rstrip("\n").split("  ", 1)
        recorded[name] = digest
inputs = ["build.mjs", "index.html", "package-lock.json"] + sorted("src/" + n for n in os.listdir(os.path.join(web, "src")))
stale = [n for n in inputs
         if recorded.get(n) != hashlib.sha256(open(os.path.join(web, n), "rb").read()).hexdigest()]
gone = sorted(set(recorded) - set(inputs))
if stale or gone:
    print("server/web/dist/ is not built from these sources; run `make web` and commit dist/")
    print("  changed or new since the last build:", stale)
    print("  recorded but gone:", gone)
    sys.exit(1)
print(f"ok: dist/ was built from the {len(inputs)} current inputs")

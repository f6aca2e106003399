#!/usr/bin/env python3
"""Fails when a tracked file refers to a path outside the repository (README.md: the repository stands alone).

Offenders, each printed as file:line: text:
  - the sibling folder of the project's source material (SIBLING below) and the FSDYN_SHARED_DIR define
    that pointed at it;
  - machine paths: /work/..., home folders (/home/NAME, /Users/NAME, /root/), and CMake paths that climb
    above the source root (${PROJECT_SOURCE_DIR}/.., ${CMAKE_SOURCE_DIR}/..);
  - the names of the source specifications and design notes that live there (seed-*.md,
    service-conventions.md and openfoam-baseline.md outside docs/reference/, DESIGN.md, STYLE.md): the
    repository's own write-ups are docs/reference/*.md and docs/design.md.
Not offenders: system paths that code needs (/usr/bin, /tmp, /dev/null, /proc/self, /etc/...), and
docs/reference/<name>.md itself. Files skipped: this checker and its self-test (they spell the patterns),
and tools/cite_reference_docs.sh (the rewrite that removes the old citations must name them).

Usage: outside_paths.py ROOT        check the files `git ls-files` lists under ROOT (every file if ROOT is
                                    not a git checkout), exit 1 on any offender
       outside_paths.py --self-test  check the checker on planted lines
"""
import os
import re
import subprocess
import sys
import tempfile

# Spelled in two parts so that this file, too, never names the folder a clone does not have.
SIBLING = "../" + "shared"

RULES = [
    (re.compile(re.escape(SIBLING) + r"\b"), SIBLING + " is not part of the repository"),
    (re.compile(r"\bFSDYN_SHARED_DIR\b"), "FSDYN_SHARED_DIR points outside the repository"),
    (re.compile(r"\$\{(?:PROJECT|CMAKE)_SOURCE_DIR\}/\.\.(?=[/\"\s)]|$)"), "a path above the repository root"),
    (re.compile(r"(?<![\w.-])/work/"), "machine path /work/"),
    (re.compile(r"(?<![\w.-])/(?:home|Users)/[A-Za-z_][\w.-]*"), "home folder path"),
    (re.compile(r"(?<![\w.-])/root/"), "home folder path /root/"),
    (re.compile(r"(?<![\w/.-])(?:specs/)?seed-(?:sloshing-cfd|rigid-pendulum|flexible-rig|swimming-beam)\.md"),
     "spec outside the repository: cite docs/reference/*.md"),
    (re.compile(r"(?<!docs/reference/)(?<![\w-])(?:specs/)?(?:service-conventions|openfoam-baseline)\.md"),
     "spec outside the repository: cite docs/reference/*.md"),
    (re.compile(r"(?<![\w/.-])(?:DESIGN|STYLE)\.md"), "design note outside the repository: cite docs/design.md"),
]

SKIPPED = {"tests/repository/outside_paths.py", "tests/repository/CMakeLists.txt", "tools/cite_reference_docs.sh"}


def tracked_files(root):
    try:
        out = subprocess.run(["git", "-C", root, "ls-files", "-z"], check=True, capture_output=True).stdout
        return [f for f in out.decode().split("\0") if f]
    except (OSError, subprocess.CalledProcessError):
        files = []
        for d, dirs, names in os.walk(root):
            dirs[:] = [x for x in dirs if x not in (".git", "build")]
            files += [os.path.relpath(os.path.join(d, n), root) for n in names]
        return files


def offenders(root, files):
    found = []
    for rel in sorted(files):
        if rel in SKIPPED:
            continue
        path = os.path.join(root, rel)
        if not os.path.isfile(path) or os.path.islink(path):
            continue
        with open(path, "rb") as f:
            data = f.read()
        if b"\0" in data:
            continue  # binary
        for n, line in enumerate(data.decode("utf-8", "replace").splitlines(), 1):
            for rule, why in RULES:
                if rule.search(line):
                    found.append(f"{rel}:{n}: {why}: {line.strip()[:160]}")
                    break
    return found


def self_test():
    bad = [
        'target_compile_definitions(t PRIVATE FSDYN_SHARED_DIR="${PROJECT_SOURCE_DIR}/' + SIBLING + '")',
        "// equations of " + SIBLING + "/specs/seed-sloshing-cfd.md section 6.1",
        "// see specs/seed-rigid-pendulum.md 5.4",
        "(seed-flexible-rig.md 5.1)",
        "service-conventions.md 3.3",
        "protocol of openfoam-baseline.md 3.4",
        "cp /work/shared/validation/x.csv .",
        'open("/home/alice/data.csv")',
        "cd /Users/bob/fsdyn",
        "cat /root/.bashrc",
        '(DESIGN.md, "Layers")',
        "habit 3 of STYLE.md",
        'set(DATA "${CMAKE_SOURCE_DIR}/../data")',
    ]
    good = [
        'execl("/usr/bin/env", "env", nullptr);',
        'std::string dir = "/tmp/fsdyn-XXXXXX";',
        "cmd > /dev/null 2>&1",
        'std::ifstream("/proc/self/status")',
        "see docs/reference/sloshing-cfd.md section 6.1",
        "docs/reference/service-conventions.md 3.3 and docs/reference/openfoam-baseline.md 3.4",
        'docs/design.md, "Layers"',
        "/etc/ssl/certs and /var/lib/fsdyn",
        "home/work/page is not a path here",
        'FSDYN_EXAMPLES_DIR="${CMAKE_CURRENT_FUNCTION_LIST_DIR}/../../examples/slosh"',
        'FSDYN_VALIDATION_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/validation/data"',
    ]
    with tempfile.TemporaryDirectory() as d:
        with open(os.path.join(d, "bad.txt"), "w") as f:
            f.write("\n".join(bad) + "\n")
        with open(os.path.join(d, "good.txt"), "w") as f:
            f.write("\n".join(good) + "\n")
        with open(os.path.join(d, "blob.bin"), "wb") as f:
            f.write(b"\0" + SIBLING.encode() + b"\0")
        found = offenders(d, ["bad.txt", "good.txt", "blob.bin"])
    lines = sorted(int(x.split(":")[1]) for x in found if x.startswith("bad.txt:"))
    wrong = [x for x in found if not x.startswith("bad.txt:")]
    ok = lines == list(range(1, len(bad) + 1)) and not wrong
    for x in found:
        print(x)
    if not ok:
        print(f"self-test FAILED: flagged bad.txt lines {lines} (want 1..{len(bad)}), false positives {wrong}")
        return 1
    print(f"self-test passed: {len(bad)} planted offenders flagged with file:line, {len(good)} legitimate lines not")
    return 0


def main(argv):
    if len(argv) == 2 and argv[1] == "--self-test":
        return self_test()
    if len(argv) != 2:
        print(__doc__)
        return 2
    root = argv[1]
    files = tracked_files(root)
    found = offenders(root, files)
    for x in found:
        print(x)
    if found:
        print(f"{len(found)} line(s) refer to paths outside the repository (rules: tests/repository/outside_paths.py)")
        return 1
    print(f"{len(files)} tracked files: none refers to a path outside the repository")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

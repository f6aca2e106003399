#!/usr/bin/env bash
# Rewrites every citation of the project's source material outside the repository into the repository's own
# pages (issue 14): the specifications -> docs/reference/*.md (same section numbers), the reference-data
# README and CSVs -> tests/validation/data/, the first design sketch and style notes -> docs/design.md.
# Idempotent (a second run changes nothing): every pattern starts where no path character precedes it, and
# no replacement contains a pattern. Runs over `git ls-files` from the repository root; skips itself and
# the checker tests/repository/outside_paths.py, which spell the old names on purpose.
# Usage: tools/cite_reference_docs.sh        (then review `git diff` and commit it as one mechanical commit)
set -euo pipefail
cd "$(git rev-parse --show-toplevel)"

git ls-files -z | grep -zv -e '^tools/cite_reference_docs\.sh$' -e '^tests/repository/' |
  xargs -0 grep -lIZ -E 'shared/|seed-[a-z-]+\.md|service-conventions\.md|openfoam-baseline\.md|(DESIGN|STYLE)\.md' |
  xargs -0 -r perl -pi -e '
    # A path character before a match means it is already a repository path (docs/reference/...).
    my $B = q{(?<![\w/.-])};
    # The specifications (optionally written with the sibling folder path, or as specs/NAME).
    s{$B(?:\.\./)*(?:shared/)?(?:specs/)?seed-(sloshing-cfd|rigid-pendulum|flexible-rig|swimming-beam)\.md}{docs/reference/$1.md}g;
    s{$B(?:\.\./)*(?:shared/)?(?:specs/)?(service-conventions|openfoam-baseline)\.md}{docs/reference/$1.md}g;
    # The reference data and its README.
    s{$B(?:\.\./)*shared/validation/README\.md}{tests/validation/data/README.md}g;
    s{$B(?:\.\./)*shared/validation/}{tests/validation/data/}g;
    # The first design sketch and the style notes: docs/design.md is the shape as built.
    s{\(it started as `(?:\.\./)*shared/DESIGN\.md`\)}{(it started as the project'"'"'s first design sketch)}g;
    s{$B`?(?:\.\./)*(?:shared/)?DESIGN\.md`?}{docs/design.md}g;
    s{${B}STYLE\.md (?:habit \d+|section \d+)}{docs/design.md "How the code should read"}g;
  '

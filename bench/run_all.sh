#!/usr/bin/env bash
# make bench: runs every benchmark executable built under BUILD_DIR/bench, each printing its figure and the
# ratio to its anchor. Usage: bench/run_all.sh BUILD_DIR [NAME_FILTER]
set -uo pipefail
build=${1:-build/release}
filter=${2:-}
status=0
while IFS= read -r exe; do
  name=$(basename "$exe")
  [[ -n "$filter" && "$name" != *"$filter"* ]] && continue
  echo "=== $name"
  if ! "$exe"; then
    echo "=== $name FAILED"
    status=1
  fi
done < <(find "$build/bench" -type f -executable -not -path '*/CMakeFiles/*' | sort)
exit $status

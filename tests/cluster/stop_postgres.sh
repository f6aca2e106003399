#!/bin/sh
# Stops the cluster that start_postgres.sh STATE_DIR started and removes its folder:
#   tests/cluster/stop_postgres.sh STATE_DIR
set -eu
state=${1:?usage: stop_postgres.sh STATE_DIR}
bindir=${FSDYN_PG_BINDIR:-/usr/lib/postgresql/15/bin}
[ -f "$state/cluster" ] || exit 0
cluster=$(cat "$state/cluster")
case "$cluster" in /tmp/fsdyn-pg.*) ;; *) echo "stop_postgres.sh: unexpected cluster path $cluster" >&2; exit 1 ;; esac
if [ -d "$cluster/data" ]; then
  if [ "$(id -u)" = 0 ]; then
    runuser -u fsdyn-pg -- "$bindir/pg_ctl" -D "$cluster/data" -m fast -w -t 60 stop >/dev/null 2>&1 || true
  else
    "$bindir/pg_ctl" -D "$cluster/data" -m fast -w -t 60 stop >/dev/null 2>&1 || true
  fi
fi
rm -rf "$cluster"
rm -f "$state/cluster" "$state/url"

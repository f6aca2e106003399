#!/bin/sh
# Starts a throwaway PostgreSQL 15 cluster for the tests, from the Debian packages, without systemd:
#   tests/cluster/start_postgres.sh STATE_DIR
# initdb in a new temporary folder, owned by an unprivileged user (CI runs as root, and postgres refuses to run
# as root: the script then creates the system user fsdyn-pg and runs the server as it with runuser), listening
# on 127.0.0.1 on a free port and on a unix socket in that folder. Writes STATE_DIR/url (the libpq URL of the
# database "fsdyn", user "fsdyn", trust authentication on loopback only) and STATE_DIR/cluster (the folder,
# for stop_postgres.sh). FSDYN_PG_DURABLE=1 keeps fsync on (benchmarks: figures of a durable server; the tests
# turn it off, a throwaway cluster never needs to survive a power cut). Exits non-zero with a message naming what is missing when PostgreSQL 15 is not
# installed: the tests that need it must fail, not skip (make deps installs postgresql-15).
set -eu
state=${1:?usage: start_postgres.sh STATE_DIR}
bindir=${FSDYN_PG_BINDIR:-/usr/lib/postgresql/15/bin}
for tool in initdb pg_ctl postgres; do
  if [ ! -x "$bindir/$tool" ]; then
    echo "start_postgres.sh: $bindir/$tool not found: install postgresql-15 (make deps)" >&2
    exit 1
  fi
done
mkdir -p "$state"
# A cluster left by an earlier run that was not stopped (killed test run): stop it first.
if [ -f "$state/cluster" ]; then "$(dirname "$0")/stop_postgres.sh" "$state" || true; fi

cluster=$(mktemp -d /tmp/fsdyn-pg.XXXXXX)
run_as() { "$@"; }
if [ "$(id -u)" = 0 ]; then
  user=fsdyn-pg
  if ! id "$user" >/dev/null 2>&1; then
    useradd --system --no-create-home --home-dir /nonexistent --shell /usr/sbin/nologin "$user"
  fi
  chown "$user" "$cluster"
  run_as() { runuser -u "$user" -- "$@"; }
fi
chmod 700 "$cluster"

# A free loopback port: bind port 0 and read what the kernel gave (python3 is a test dependency already).
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')

run_as "$bindir/initdb" -D "$cluster/data" -U fsdyn -A trust -E UTF8 --locale=C.UTF-8 --no-sync >"$state/initdb.log" 2>&1 || {
  cat "$state/initdb.log" >&2
  echo "start_postgres.sh: initdb failed" >&2
  exit 1
}
# Test settings: fsync off (a test cluster never outlives the machine's uptime), small shared buffers (up to
# eight engineers share the machine), enough connections for two front-ends and the parallel tests.
durability="-c fsync=off -c full_page_writes=off"
[ "${FSDYN_PG_DURABLE:-0}" = 1 ] && durability=""
run_as "$bindir/pg_ctl" -D "$cluster/data" -l "$cluster/postgres.log" -w -t 60 start \
  -o "-c listen_addresses=127.0.0.1 -p $port -k $cluster $durability \
      -c shared_buffers=64MB -c max_connections=200" >/dev/null || {
  cat "$cluster/postgres.log" >&2
  echo "start_postgres.sh: pg_ctl start failed" >&2
  exit 1
}
echo "$cluster" >"$state/cluster"
"$bindir/psql" -h 127.0.0.1 -p "$port" -U fsdyn -d postgres -q -c "CREATE DATABASE fsdyn"
echo "postgresql://fsdyn@127.0.0.1:$port/fsdyn" >"$state/url"
echo "start_postgres.sh: PostgreSQL 15 on 127.0.0.1:$port, cluster $cluster"

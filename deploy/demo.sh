#!/usr/bin/env bash
# make demo: start fsdynd on a fresh SQLite file, run seed cases end to end through the CLI, print results.
# Usage: deploy/demo.sh BUILD_DIR
set -euo pipefail
build=${1:-build/release}
fsdynd=$build/server/fsdynd
fsdyn=$build/client/fsdyn
demo_dir=$build/demo
rm -rf "$demo_dir" && mkdir -p "$demo_dir"
db=$demo_dir/fsdyn-demo.db

"$fsdynd" --db "$db" --grpc-port 0 --http-port 0 --workers 2 >"$demo_dir/ready.txt" 2>"$demo_dir/fsdynd.log" &
server_pid=$!
trap 'kill -TERM $server_pid 2>/dev/null || true; wait $server_pid 2>/dev/null || true' EXIT
for _ in $(seq 100); do
  grep -q '^fsdynd ready' "$demo_dir/ready.txt" 2>/dev/null && break
  kill -0 $server_pid 2>/dev/null || { echo "fsdynd failed to start:"; cat "$demo_dir/fsdynd.log"; exit 1; }
  sleep 0.1
done
read -r grpc_port http_port < <(sed -E 's/.*grpc_port=([0-9]+) http_port=([0-9]+).*/\1 \2/' "$demo_dir/ready.txt")
export FSDYN_ADDR=127.0.0.1:$grpc_port
echo "== fsdynd is up: gRPC $FSDYN_ADDR, HTTP http://127.0.0.1:$http_port, database $db"

# Submits an example, waits for it, prints the run (with its summary) and a decimated look at two channels:
# the given channels that the run has (else its first two).
run_case() {
  local example=$1 prefixes=$2
  echo
  echo "== fsdyn submit --example $example --wait"
  local json id channels
  if ! json=$("$fsdyn" submit --example "$example" --wait -o json); then
    echo "demo: the run of $example did not succeed"
    return 1
  fi
  id=$(python3 -c 'import json,sys; print(json.loads(sys.argv[1])["id"])' "$json")
  last_id=$id
  "$fsdyn" get "$id"
  channels=$(python3 - "$json" "$prefixes" <<'PY'
import json, sys
run = json.loads(sys.argv[1]); prefixes = sys.argv[2].split(",")
names = [c["name"] for c in run.get("channels", [])]
pick = [p for p in prefixes if p in names] or names[:2]
print(",".join(dict.fromkeys(pick)))
PY
)
  echo "-- fsdyn history $id --channels $channels --max-points 8 --format csv"
  "$fsdyn" history "$id" --channels "$channels" --max-points 8 --format csv
}

# The seed's nominal rig (run S2): its motion after the 0.05 rad tilt, and its stability summary.
run_case rig/seed_nominal "lambda1,beta"
# A stability map over the seed's upper-body inertia, computed in parallel on the worker.
run_case rig/sweep_s3_iyy "max_real_part,verdict"
# The seed's central sloshing case on a coarse grid (16 cells per radius, ~20 s of CPU): glycerin in a half-full
# sphere on a 25 cm arm spun up to 60 rpm (run I3); the free surface climbs outboard and falls inboard.
run_case slosh/seed_i3_coarse "h_inside.outboard,h_inside.inboard"
echo "-- fsdyn plot $last_id --channels h_inside.outboard,h_inside.inboard -o $demo_dir/i3_heights.svg"
"$fsdyn" plot "$last_id" --channels h_inside.outboard,h_inside.inboard --title "Seed I3 (coarse): free-surface height at the wall" \
  -o "$demo_dir/i3_heights.svg"
echo
echo "== the same run over HTTP/JSON: curl http://127.0.0.1:$http_port/v1/runs?page_size=5"
python3 - "$http_port" <<'PY'
import json, sys, urllib.request
port = sys.argv[1]
runs = json.load(urllib.request.urlopen(f"http://127.0.0.1:{port}/v1/runs?page_size=5"))["runs"]
for r in runs:
    print(f'{r["id"]}  {r["kind"]:6s} {r["state"]:10s} channels={len(r.get("channels", []))}')
PY
echo
echo "== demo done; server log: $demo_dir/fsdynd.log"
# The web page (docs/web.md) shows these runs with their plots; at a terminal the server stays up for it.
echo "== the web page: http://127.0.0.1:$http_port/"
if [ -t 0 ] && [ -t 1 ]; then
  read -r -p "   fsdynd keeps serving the page; press Enter to stop it. " _ || true
fi

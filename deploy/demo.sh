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

run_case() {
  local example=$1 channels=$2
  echo
  echo "== fsdyn submit --example $example --wait"
  local id
  id=$("$fsdyn" submit --example "$example" --wait -o json | python3 -c 'import json,sys; print(json.load(sys.stdin)["id"])')
  "$fsdyn" get "$id"
  echo "-- first and last samples of $channels (fsdyn history $id --channels $channels --max-points 6):"
  "$fsdyn" history "$id" --channels "$channels" --max-points 6 --format csv
}

run_case rig/seed_nominal "${DEMO_RIG_CHANNELS:-lambda1,beta}"
if "$fsdyn" examples list | grep -q '^slosh/sphere_demo'; then
  run_case slosh/sphere_demo "${DEMO_SLOSH_CHANNELS:-h_outboard}"
fi
echo
echo "== the same run over HTTP/JSON: curl http://127.0.0.1:$http_port/v1/runs?page_size=2"
python3 - "$http_port" <<'PY'
import json, sys, urllib.request
port = sys.argv[1]
runs = json.load(urllib.request.urlopen(f"http://127.0.0.1:{port}/v1/runs?page_size=5"))["runs"]
for r in runs:
    print(f'{r["id"]}  {r["kind"]:6s} {r["state"]:10s} channels={len(r.get("channels", []))}')
PY
echo
echo "== demo done; server log: $demo_dir/fsdynd.log"

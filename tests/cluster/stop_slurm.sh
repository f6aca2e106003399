#!/usr/bin/env bash
# Stops the test cluster that tests/cluster/start_slurm.sh STATE_DIR started: cancels its jobs, then ends
# slurmd and slurmctld by the process ids it recorded (nothing else is touched).
set -uo pipefail
state_dir=${1:?usage: stop_slurm.sh STATE_DIR}
[ -d "$state_dir" ] || exit 0
ctld_pidfile="$state_dir/slurmctld.launcher.pid"
if [ -f "$state_dir/slurm.conf" ] && [ -f "$ctld_pidfile" ] && kill -0 "$(cat "$ctld_pidfile")" 2>/dev/null; then
  SLURM_CONF="$state_dir/slurm.conf" scancel --full --quiet --user="$(id -un)" >/dev/null 2>&1 || true
fi
for name in slurmd slurmctld; do
  pidfile="$state_dir/$name.launcher.pid"
  [ -f "$pidfile" ] || continue
  pid=$(cat "$pidfile")
  if kill -0 "$pid" 2>/dev/null; then
    kill -TERM "$pid" 2>/dev/null || true
    for _ in $(seq 1 40); do kill -0 "$pid" 2>/dev/null || break; sleep 0.25; done
    kill -0 "$pid" 2>/dev/null && kill -KILL "$pid" 2>/dev/null
  fi
  rm -f "$pidfile"
done
echo "stop_slurm.sh: stopped the test cluster in $state_dir"
exit 0

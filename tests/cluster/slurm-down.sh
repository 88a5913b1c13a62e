#!/usr/bin/env bash
# Stop what slurm-up.sh STATE_DIR started (slurmd, slurmctld, slurmdbd, MariaDB, munged), each by the
# pid file it wrote, and wait until they are gone. Safe to run after a partial start.
set -uo pipefail
dir=$(realpath -m "${1:?usage: slurm-down.sh STATE_DIR}")
for daemon in slurmd slurmctld slurmdbd mariadb munged; do
    pidfile="$dir/run/$daemon.pid"
    [[ -s $pidfile ]] || continue
    pid=$(<"$pidfile")
    kill "$pid" 2>/dev/null || continue
    for _ in $(seq 60); do kill -0 "$pid" 2>/dev/null || break; sleep 0.5; done
    kill -0 "$pid" 2>/dev/null && kill -KILL "$pid" 2>/dev/null
done
exit 0

#!/usr/bin/env bash
# A throwaway single-node SLURM on loopback, for tests/cluster/test_slurm.py: installs Debian's slurm-wlm,
# slurmdbd, munge and MariaDB if missing (root), then starts, all under STATE_DIR and as root:
# munged (unless one runs), MariaDB (on loopback) holding the accounting database, slurmdbd, slurmctld and
# slurmd (the node as `slurmd -C` sees it: its real CPUs and memory). No cgroups (proctrack/linuxproc,
# task/none), so it runs in a container. Accounting goes through slurmdbd because sacct, which the test
# and the executor plugin query, reads finished jobs from it (with accounting_storage/none it cannot).
# Every daemon listens on a free loopback port picked at start (a fixed port can be held by another
# server, or by the previous run's MariaDB still shutting down). Prints the path of slurm.conf: clients
# find it through SLURM_CONF. Stop with slurm-down.sh STATE_DIR.
set -euo pipefail
dir=$(realpath -m "${1:?usage: slurm-up.sh STATE_DIR}")
packages=(slurm-wlm slurmdbd munge mariadb-server)

missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

mkdir -p "$dir"/{etc,log,run,state,spool,db}
chmod 700 "$dir"
host=$(hostname -s)
export SLURM_CONF="$dir/etc/slurm.conf"

free_ports() {  # N distinct loopback ports that nothing listens on now
    python3 -c 'import socket, sys
socks = [socket.socket() for _ in range(int(sys.argv[1]))]
for s in socks:
    s.bind(("127.0.0.1", 0))
print(" ".join(str(s.getsockname()[1]) for s in socks))' "$1"
}
read -r db_port dbd_port ctld_port slurmd_port < <(free_ports 4)

# munge at its default socket (SLURM's clients look there): a munged that already answers is used as it
# is (one node, one munged); otherwise ours, with a fresh key, stopped by slurm-down.sh
if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
    dd if=/dev/urandom of="$dir/etc/munge.key" bs=1024 count=1 status=none
    chmod 400 "$dir/etc/munge.key"
    mkdir -p /run/munge
    munged --force --num-threads=10 --key-file="$dir/etc/munge.key" --pid-file="$dir/run/munged.pid" \
        --log-file="$dir/log/munged.log" --seed-file="$dir/run/munged.seed"
fi

# MariaDB with the accounting database, reachable on loopback only
mariadb-install-db --no-defaults --datadir="$dir/db" --user=root --auth-root-authentication-method=socket \
    >"$dir/log/mariadb-install.log" 2>&1
sock="$dir/run/mysql.sock"
mariadbd --no-defaults --datadir="$dir/db" --user=root --socket="$sock" --bind-address=127.0.0.1 \
    --port="$db_port" --skip-name-resolve --pid-file="$dir/run/mariadb.pid" \
    --log-error="$dir/log/mariadb.log" >>"$dir/log/mariadb.log" 2>&1 &
for _ in $(seq 60); do mariadb --socket="$sock" -e "select 1" >/dev/null 2>&1 && break; sleep 0.5; done
if ! mariadb --socket="$sock" -e "select 1" >/dev/null 2>&1; then
    echo "slurm-up.sh: MariaDB did not start on 127.0.0.1:$db_port; the end of $dir/log/mariadb.log:" >&2
    tail -n 5 "$dir/log/mariadb.log" >&2
    exit 1
fi
mariadb --socket="$sock" -e "CREATE USER IF NOT EXISTS 'slurm'@'127.0.0.1' IDENTIFIED BY 'slurm';
    GRANT ALL ON slurm_acct_db.* TO 'slurm'@'127.0.0.1';"

cat >"$dir/etc/slurmdbd.conf" <<EOF
AuthType=auth/munge
DbdHost=localhost
DbdPort=$dbd_port
SlurmUser=root
PidFile=$dir/run/slurmdbd.pid
LogFile=$dir/log/slurmdbd.log
StorageType=accounting_storage/mysql
StorageHost=127.0.0.1
StoragePort=$db_port
StorageUser=slurm
StoragePass=slurm
StorageLoc=slurm_acct_db
EOF
chmod 600 "$dir/etc/slurmdbd.conf"

cat >"$SLURM_CONF" <<EOF
ClusterName=grains
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/linux
JobAcctGatherFrequency=5
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
AccountingStorageType=accounting_storage/slurmdbd
AccountingStorageHost=localhost
AccountingStoragePort=$dbd_port
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
MinJobAge=300
AccountingStoreFlags=job_comment
SchedulerParameters=sched_interval=2
SlurmctldParameters=enable_configless
$(slurmd -C | head -1) NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=main Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF

slurmdbd
for _ in $(seq 60); do sacctmgr -n list cluster >/dev/null 2>&1 && break; sleep 0.5; done
sacctmgr -i add cluster grains >/dev/null
slurmctld
# configless: slurmd fetches slurm.conf from slurmctld and hands its copy to each job (SLURM_CONF), so that
# srun inside a job (the executor plugin runs each rule as a job step) finds it
env -u SLURM_CONF slurmd -N "$host" --conf-server "127.0.0.1:$ctld_port"
for _ in $(seq 120); do
    sinfo -h -N -o "%T" 2>/dev/null | grep -qE "^idle" && { echo "$SLURM_CONF"; exit 0; }
    sleep 0.5
done
echo "slurm-up.sh: the node did not come up idle; logs in $dir/log" >&2
sinfo -N -l >&2 || true
exit 1

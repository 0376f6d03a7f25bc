#!/usr/bin/env bash
# A real single-node Slurm on loopback for the tests: munged, slurmctld and slurmd, all
# state under WORK, the node "localhost" at 127.0.0.1 with the machine's CPUs.
#   slurm_cluster.sh start WORK   installs slurm-wlm and munge if missing, starts the
#                                 daemons, waits for the node; prints SLURM_CONF=...
#   slurm_cluster.sh stop WORK    stops the three daemons by their pid files
# Needs root (the daemons run as root, on loopback only).
set -eu
cmd=$1; W=$2
if [ "$cmd" = stop ]; then
  for f in "$W/slurm/slurmd.pid" "$W/slurm/slurmctld.pid" "$W/munge/munged.pid"; do
    [ -f "$f" ] && kill "$(cat "$f")" 2>/dev/null || true
  done
  exit 0
fi
missing=()
for p in slurm-wlm munge; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  apt-get update -q >/dev/null
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}" >/dev/null
fi
mkdir -p "$W/munge" "$W/slurm/state" "$W/slurm/spool" "$W/slurm/log"
W=$(cd "$W" && pwd)
chmod 755 "$W/munge"
if [ ! -f "$W/munge/munge.key" ]; then
  head -c 1024 /dev/urandom > "$W/munge/munge.key"
  chmod 400 "$W/munge/munge.key"
fi
munged --key-file="$W/munge/munge.key" --socket="$W/munge/munge.socket.2" --pid-file="$W/munge/munged.pid" \
  --log-file="$W/munge/munged.log" --seed-file="$W/munge/munge.seed" -f
cpus=$(nproc)
# Loopback only (NoInAddrAny), no accounting, linux process tracking (no cgroups here).
cat > "$W/slurm/slurm.conf" <<CONF
ClusterName=modsynth-test
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$W/munge/munge.socket.2
SlurmctldPort=6817
SlurmdPort=6818
CommunicationParameters=NoCtldInAddrAny,NoInAddrAny
StateSaveLocation=$W/slurm/state
SlurmdSpoolDir=$W/slurm/spool
SlurmctldPidFile=$W/slurm/slurmctld.pid
SlurmdPidFile=$W/slurm/slurmd.pid
SlurmctldLogFile=$W/slurm/log/slurmctld.log
SlurmdLogFile=$W/slurm/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
KillWait=10
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=1000 State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$W/slurm/slurm.conf
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF" -N localhost
for _ in $(seq 1 100); do
  sinfo -h -o %t 2>/dev/null | grep -q idle && { echo "SLURM_CONF=$SLURM_CONF"; exit 0; }
  sleep 0.2
done
echo "slurm_cluster: the node did not come up; logs in $W/slurm/log" >&2
exit 1

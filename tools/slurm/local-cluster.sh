#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for trying the job arrays (and for the tests):
#   tools/slurm/local-cluster.sh start DIR [CPUS]   starts munged, slurmctld and slurmd with a
#                                                   generated DIR/slurm.conf (node "rhapnode")
#   export SLURM_CONF=DIR/slurm.conf                then sbatch / squeue / submit.sh use it
#   tools/slurm/local-cluster.sh stop DIR           stops the daemons it started
# Needs Debian's slurm-wlm and munge, run as root (the daemons' user). Exit 3 with the daemons'
# last log lines when the cluster does not come up.
set -uo pipefail
cmd=${1:?start or stop}; dir=${2:?a folder for the cluster state}
cpus=${3:-$(nproc)}
py=/usr/bin/python3; [ -x "$py" ] || py=python3
export SLURM_CONF=$dir/slurm.conf

stop() {
  [ -f "$SLURM_CONF" ] && timeout 10 scontrol shutdown >/dev/null 2>&1
  for f in "$dir/slurmctld.pid" "$dir/slurmd.pid" "$dir/munge/munged.pid"; do
    [ -f "$f" ] && kill "$(cat "$f")" 2>/dev/null
  done
  sleep 1
  for f in "$dir/slurmctld.pid" "$dir/slurmd.pid" "$dir/munge/munged.pid"; do
    [ -f "$f" ] && kill -9 "$(cat "$f")" 2>/dev/null
    rm -f "$f"
  done
  return 0
}

case "$cmd" in
  stop) stop; exit 0 ;;
  start) ;;
  *) echo "local-cluster.sh: start or stop, not '$cmd'" >&2; exit 2 ;;
esac
for tool in munged slurmctld slurmd sinfo scontrol; do
  command -v "$tool" >/dev/null || { echo "local-cluster.sh: $tool not installed (apt-get install slurm-wlm munge)" >&2; exit 3; }
done
mkdir -p "$dir/munge" "$dir/state" "$dir/spool"
chmod 755 "$dir" "$dir/munge"  # munged wants its socket reachable by all
head -c 1024 /dev/urandom >"$dir/munge.key"; chmod 400 "$dir/munge.key"
munged --force --key-file="$dir/munge.key" --socket="$dir/munge/munge.sock" \
  --pid-file="$dir/munge/munged.pid" --log-file="$dir/munged.log" \
  --seed-file="$dir/munge/munge.seed" || { echo "local-cluster.sh: munged did not start" >&2; exit 3; }
free_port() { $py -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
cat >"$SLURM_CONF" <<CONF
ClusterName=rhaplocal
SlurmctldHost=$(hostname -s)(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.sock
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
NodeName=rhapnode NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=rhapnode Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -c -f "$SLURM_CONF" || { stop; echo "local-cluster.sh: slurmctld did not start" >&2; exit 3; }
slurmd -N rhapnode -f "$SLURM_CONF" || { stop; echo "local-cluster.sh: slurmd did not start" >&2; exit 3; }
state=""
for _ in $(seq 30); do
  state=$(timeout 5 sinfo -h -n rhapnode -o %T 2>/dev/null)
  [ "$state" = idle ] && break
  sleep 1
done
if [ "$state" != idle ]; then
  echo "local-cluster.sh: the node did not come up (state '${state:-none}'):" >&2
  tail -n 3 "$dir"/*.log >&2
  stop; exit 3
fi
echo "local-cluster.sh: one node, $cpus CPUs, up; export SLURM_CONF=$SLURM_CONF"

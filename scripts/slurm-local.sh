#!/usr/bin/env bash
# A single-node Slurm cluster on this machine, for tests and trials of `scx sweep --slurm`, from
# Debian's slurm-wlm (scripts/install-deps.sh). Needs root (slurmd starts jobs as their user) and
# neither systemd nor cgroups: processes are tracked by parentage (proctrack/linuxproc), tasks are
# not confined (task/none), and authentication is auth/none (one host, nothing to trust).
#   scripts/slurm-local.sh start DIR   writes DIR/slurm.conf, starts slurmctld and slurmd, waits until
#                                      the node is idle; prints `export SLURM_CONF=DIR/slurm.conf`
#   scripts/slurm-local.sh stop DIR    stops both daemons (also when they half started)
# On failure it prints the daemons' logs. Ports are chosen free at start.
set -euo pipefail

command=${1:?usage: slurm-local.sh start|stop DIR}
dir=${2:?usage: slurm-local.sh start|stop DIR}
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)

stop() {
  for daemon in slurmd slurmctld; do
    if [ -f "$dir/$daemon.pid" ]; then
      pid=$(cat "$dir/$daemon.pid")
      kill "$pid" 2>/dev/null || true
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -9 "$pid" 2>/dev/null || true
      rm -f "$dir/$daemon.pid"
    fi
  done
}

logs() {
  for f in "$dir"/slurmctld.log "$dir"/slurmd.log; do
    [ -f "$f" ] && { echo "----- $f"; tail -n 40 "$f"; }
  done
  return 0
}

port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

free_port() {
  local port
  for _ in $(seq 100); do
    port=$((20000 + RANDOM % 20000))
    if port_free "$port" && port_free $((port + 1)); then echo "$port"; return; fi
  done
  echo "slurm-local: no free port found" >&2
  return 1
}

case "$command" in
stop)
  stop
  exit 0
  ;;
start) ;;
*)
  echo "usage: slurm-local.sh start|stop DIR" >&2
  exit 2
  ;;
esac

[ "$(id -u)" -eq 0 ] || { echo "slurm-local: needs root (slurmd runs jobs as their user)" >&2; exit 1; }
for tool in slurmctld slurmd sbatch squeue sinfo; do
  command -v "$tool" >/dev/null || { echo "slurm-local: $tool missing (scripts/install-deps.sh installs slurm-wlm)" >&2; exit 1; }
done

node=$(hostname -s)
cpus=$(nproc)
ctld_port=$(free_port)
slurmd_port=$(free_port)
mkdir -p "$dir/state" "$dir/spool"
cat > "$dir/slurm.conf" <<CONF
ClusterName=scxlocal
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/none
CredType=cred/none
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
ReturnToService=2
KillWait=5
MinJobAge=600
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$dir/slurm.conf"

if ! slurmctld -f "$SLURM_CONF" || ! slurmd -f "$SLURM_CONF" -N "$node"; then
  echo "slurm-local: a daemon did not start" >&2
  logs >&2
  stop
  exit 1
fi
for _ in $(seq 150); do
  state=$(sinfo --noheader --nodes="$node" --format=%T 2>/dev/null || true)
  case "$state" in idle*|mixed*|allocated*) echo "export SLURM_CONF=$SLURM_CONF"; exit 0 ;; esac
  sleep 0.2
done
echo "slurm-local: the node did not become idle within 30 s (state: ${state:-no answer})" >&2
logs >&2
stop
exit 1

#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for the tests of the study on Slurm: munge, slurmctld and slurmd
# on localhost, every file (configuration, state, spool, logs) in DIR, ports of its own so that it stays
# clear of a Slurm the machine may run. It installs Debian's slurm-wlm and munge where they are missing.
#
# Usage: tests/slurm/local_slurm.sh start DIR   install if needed, configure, start; wait for the node
#        tests/slurm/local_slurm.sh stop DIR    stop the daemons started in DIR
# After start, `export SLURM_CONF=DIR/slurm.conf` points sbatch, squeue, scontrol at it.
# Exit status: 0 started/stopped; 77 Slurm cannot be had here (not root and no sudo, the packages cannot be
# installed, or the daemons do not start), with the reason on stderr; 2 bad arguments.
set -uo pipefail
usage() { sed -n '2,/^set -uo/p' "$0" | sed '$d; s/^# \{0,1\}//'; }
[[ $# -eq 2 && ($1 == start || $1 == stop) ]] || { usage >&2; exit 2; }
action=$1
dir=$(realpath -m -- "$2")
conf=$dir/slurm.conf
cannot() { echo "local_slurm.sh: no Slurm here: $*" >&2; exit 77; }

sudo=""
if [[ $(id -u) -ne 0 ]]; then
  sudo -n true 2>/dev/null || cannot "the daemons need root (not root, and sudo asks for a password)"
  sudo="sudo -n"
fi
as_munge() { if [[ -z $sudo ]]; then runuser -u munge -- "$@"; else $sudo -u munge "$@"; fi; }

# Stops the Slurm daemons of this configuration: by their pid files, and any left by an earlier start with
# the same DIR whose files are gone.
stop_slurm() {
  local d pid pids
  for d in slurmd slurmctld; do
    pids=$(pgrep -f "^/usr/sbin/$d -f $conf" 2>/dev/null)
    [[ -f $dir/$d.pid ]] && pids+=" $(cat "$dir/$d.pid")"
    for pid in $pids; do
      $sudo kill -TERM "$pid" 2>/dev/null
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      $sudo kill -KILL "$pid" 2>/dev/null
    done
    $sudo rm -f "$dir/$d.pid"
  done
}
# Stops them and munged, if this script started it.
stop() {
  stop_slurm
  if [[ -f $dir/munged.pid ]]; then
    $sudo kill -TERM "$(cat "$dir/munged.pid")" 2>/dev/null
    rm -f "$dir/munged.pid"
  fi
}
if [[ $action == stop ]]; then stop; exit 0; fi

packages=(slurm-wlm munge)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [[ ${#missing[@]} -gt 0 ]]; then
  echo "local_slurm.sh: installing ${missing[*]}" >&2
  { $sudo apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"; } \
    > "$dir.apt.log" 2>&1 || cannot "apt-get install ${missing[*]} failed ($dir.apt.log)"
fi

# munge: one daemon per machine, started if none answers.
munge_answers() { munge -n </dev/null 2>/dev/null | unmunge >/dev/null 2>&1; }
if ! munge_answers; then
  $sudo mkdir -p /run/munge && $sudo chown munge:munge /run/munge
  [[ -f /etc/munge/munge.key ]] || as_munge /usr/sbin/mungekey --create 2>"$dir.munge.log"
  as_munge /usr/sbin/munged 2>>"$dir.munge.log" || true
  for _ in $(seq 50); do munge_answers && break; sleep 0.1; done
  munge_answers || cannot "munged does not start ($dir.munge.log)"
  mkdir -p "$dir" && cp /run/munge/munged.pid "$dir/munged.pid" 2>/dev/null
fi

stop_slurm
mkdir -p "$dir/state" "$dir/spool"
host=$(hostname -s)
cpus=$(getconf _NPROCESSORS_ONLN)  # not nproc: it follows OMP_NUM_THREADS
memory=$(awk '/MemTotal/ { print int($2 / 1024 * 0.9) }' /proc/meminfo)
cat > "$conf" <<CONF
# A one-node cluster for the tests (tests/slurm/local_slurm.sh); slurm.conf(5).
ClusterName=wavesph-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
# A requeued job waits cred_expire before it runs again (120 s by default); 10 s keeps the tests short.
AuthInfo=cred_expire=10
MpiDefault=none
ProctrackType=proctrack/pgid
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
JobRequeue=1
ReturnToService=2
KillWait=30
MinJobAge=3600
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$dir/jobcomp.log
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
$sudo /usr/sbin/slurmctld -f "$conf" -c -i || cannot "slurmctld does not start ($dir/slurmctld.log)"
$sudo /usr/sbin/slurmd -f "$conf" || cannot "slurmd does not start ($dir/slurmd.log)"
export SLURM_CONF=$conf
for _ in $(seq 300); do
  state=$(sinfo -h -n "$host" -o %T 2>/dev/null)
  [[ $state == idle ]] && exit 0
  sleep 0.2
done
cannot "the node is '${state:-unknown}', not idle, after 60 s ($dir/slurmctld.log, $dir/slurmd.log)"

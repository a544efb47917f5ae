#!/usr/bin/env bash
# A single-node Slurm cluster on localhost, entirely inside one folder, for the tests of the
# Slurm backend of `vertisim sweep` (and for trying it by hand).
#
#   tests/sweep/slurm_cluster.sh start DIR   # prints: export SLURM_CONF=DIR/slurm.conf
#   eval "$(tests/sweep/slurm_cluster.sh start DIR)"
#   sbatch --wrap hostname; squeue; ...
#   tests/sweep/slurm_cluster.sh stop DIR    # cancels the jobs, stops exactly its daemons
#   tests/sweep/slurm_cluster.sh status DIR  # exit 0 when its three daemons are running
#
# Needs root (SlurmUser=root, slurmd runs the jobs as root) and the Debian packages slurmctld,
# slurmd, slurm-client and munge (scripts/setup.sh). Touches nothing outside DIR: its own
# slurm.conf, munge key and munged socket (AuthInfo=socket=...), state, spool, pid files and
# logs; two free TCP ports (checked with ss) for slurmctld and slurmd. No systemd, no cgroups
# (proctrack/linuxproc, task/none), no accounting daemon (accounting_storage/none: `sacct`
# does not work here; finished jobs are listed in DIR/log/jobcomp.txt by jobcomp/filetxt).
#
# `start` first stops any daemons a previous start in DIR left running (e.g. a killed test), so
# it can be run again at any time; it waits until `sinfo` shows the node idle (timeout
# SLURM_CLUSTER_TIMEOUT seconds, default 60), and on failure prints the daemons' logs, stops
# what it started and exits 1. Messages go to stderr; stdout holds only the export line.
set -euo pipefail

die() {
  echo "slurm_cluster: error: $*" >&2
  exit 1
}
note() { echo "slurm_cluster: $*" >&2; }

usage() {
  echo "usage: $0 start DIR | stop DIR | status DIR" >&2
  exit 2
}

(($# == 2)) || usage
action=$1
dir=$2
[ -n "$dir" ] || usage
mkdir -p "$dir"
dir=$(cd "$dir" && pwd -P)
conf=$dir/slurm.conf
socket=$dir/munge-socket/munge.socket
timeout_s=${SLURM_CLUSTER_TIMEOUT:-60}

# The daemons, in start order: name, pid file, program (the pid file's process must be it).
daemons=(munged slurmctld slurmd)
pid_file() { echo "$dir/run/$1.pid"; }

# The pid of daemon $1 if it is running (its pid file names a live process of that program whose
# command line mentions DIR), else nothing.
running_pid() {
  local file pid
  file=$(pid_file "$1")
  [ -r "$file" ] || return 0
  pid=$(tr -dc '0-9' <"$file")
  [ -n "$pid" ] && [ -d "/proc/$pid" ] || return 0
  # comm is at most 15 characters: slurmctld, slurmd, munged all fit.
  [ "$(cat "/proc/$pid/comm" 2>/dev/null)" = "$1" ] || return 0
  tr '\0' ' ' <"/proc/$pid/cmdline" 2>/dev/null | grep -qF -- "$dir" || return 0
  echo "$pid"
}

# Sends SIGTERM to daemon $1, waits up to 20 s, then SIGKILL; removes its pid file.
stop_daemon() {
  local pid i
  pid=$(running_pid "$1")
  if [ -n "$pid" ]; then
    kill -TERM "$pid" 2>/dev/null || true
    for ((i = 0; i < 200; i++)); do
      [ -d "/proc/$pid" ] || break
      sleep 0.1
    done
    if [ -d "/proc/$pid" ]; then
      note "$1 (pid $pid) did not stop on SIGTERM in 20 s; SIGKILL"
      kill -KILL "$pid" 2>/dev/null || true
      for ((i = 0; i < 50; i++)); do
        [ -d "/proc/$pid" ] || break
        sleep 0.1
      done
    fi
    note "stopped $1 (pid $pid)"
  fi
  rm -f "$(pid_file "$1")"
}

# slurmstepd processes of this cluster (their environment holds SLURM_CONF=DIR/slurm.conf when
# started by our slurmd, which has it in its own environment).
our_stepds() {
  local p
  for p in /proc/[0-9]*; do
    [ "$(cat "$p/comm" 2>/dev/null)" = slurmstepd ] || continue
    tr '\0' '\n' <"$p/environ" 2>/dev/null | grep -qxF "SLURM_CONF=$conf" || continue
    echo "${p#/proc/}"
  done
}

stop_cluster() {
  local i pids
  export SLURM_CONF=$conf
  if [ -n "$(running_pid slurmctld)" ] && [ -n "$(running_pid munged)" ]; then
    # Cancel every job so that no job step outlives the cluster.
    if [ -n "$(squeue -h -o %i 2>/dev/null)" ]; then
      scancel --full --user=root 2>/dev/null || true
      for ((i = 0; i < 100; i++)); do
        [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
        sleep 0.1
      done
    fi
  fi
  stop_daemon slurmd
  stop_daemon slurmctld
  # Job steps still running after slurmd went away (scancel did not reach them): ours only.
  pids=$(our_stepds)
  if [ -n "$pids" ]; then
    note "killing leftover slurmstepd $pids"
    # shellcheck disable=SC2086
    kill -KILL $pids 2>/dev/null || true
  fi
  stop_daemon munged
}

show_logs() {
  local f
  for f in "$dir"/log/munged.log "$dir"/log/slurmctld.log "$dir"/log/slurmd.log; do
    [ -e "$f" ] || continue
    echo "----- $f (last 40 lines) -----" >&2
    tail -n 40 "$f" >&2 || true
  done
  echo "----- sinfo -N -l -----" >&2
  SLURM_CONF=$conf sinfo -N -l >&2 2>&1 || true
}

fail_start() {
  echo "slurm_cluster: error: $*" >&2
  show_logs
  stop_cluster
  exit 1
}

# Whether TCP port $1 is in use (listening or in any connection) on this machine.
port_in_use() {
  ss -Htan 2>/dev/null | awk '{print $4}' | grep -qE "[:.]$1\$"
}

# Two free ports from 20000..39999, scanning from a random place.
pick_ports() {
  local start=$((20000 + RANDOM % 20000)) k p found=()
  for ((k = 0; k < 20000 && ${#found[@]} < 2; k++)); do
    p=$((20000 + (start - 20000 + k) % 20000))
    port_in_use "$p" || found+=("$p")
  done
  ((${#found[@]} == 2)) || die "no two free TCP ports in 20000-39999"
  echo "${found[0]} ${found[1]}"
}

wait_for() { # seconds, description, command...
  local limit=$1 what=$2 i
  shift 2
  for ((i = 0; i < limit * 10; i++)); do
    "$@" >/dev/null 2>&1 && return 0
    sleep 0.1
  done
  fail_start "$what did not happen within $limit s"
}

start_cluster() {
  local missing=() c host cpus mem_kb mem_mb ctld_port slurmd_port
  [ "$(id -u)" -eq 0 ] || die "must run as root (SlurmUser=root; slurmd runs the jobs as root)"
  for c in munged mungekey munge unmunge slurmctld slurmd sinfo sbatch squeue scancel scontrol ss; do
    command -v "$c" >/dev/null 2>&1 || missing+=("$c")
  done
  ((${#missing[@]} == 0)) || die "missing ${missing[*]}: install the packages with scripts/setup.sh"

  # Whatever a previous start in DIR left running.
  stop_cluster

  mkdir -p "$dir"/{munge,munge-socket,run,state,spool,log}
  # munged wants its key private and its socket's folder searchable by all.
  chmod 700 "$dir/munge" "$dir/state" "$dir/spool"
  chmod 755 "$dir/munge-socket"
  # A fresh cluster each time: no jobs or node state of a previous start (a node remembered as
  # idle would look ready before slurmd registers).
  rm -rf "${dir:?}"/state/* "${dir:?}"/spool/*
  mkdir -p "$dir/spool/slurmd"
  rm -f "$dir"/log/*.log "$dir"/log/jobcomp.txt "$socket" "$socket.lock"
  [ -s "$dir/munge/munge.key" ] || mungekey --create --keyfile="$dir/munge/munge.key"
  chmod 600 "$dir/munge/munge.key"

  host=$(hostname -s)
  cpus=$(nproc)
  mem_kb=$(awk '/^MemTotal:/ {print $2}' /proc/meminfo)
  # slurmd finds about MemTotal; a node reporting less than RealMemory is drained, so leave 5 %.
  mem_mb=$((mem_kb * 95 / 100 / 1024))
  read -r ctld_port slurmd_port < <(pick_ports)

  cat >"$conf" <<EOF
# Written by tests/sweep/slurm_cluster.sh: a single-node cluster inside $dir.
ClusterName=vertisim-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool/slurmd
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$dir/log/jobcomp.txt
SchedulerType=sched/backfill
# Start a submitted batch job at once (default: up to 3 s later), a test waits for every one.
SchedulerParameters=batch_sched_delay=0
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MailProg=/bin/true
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=300
KillWait=5
Waittime=0
MaxArraySize=10001
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF=$conf

  note "starting munged, slurmctld, slurmd in $dir (ports $ctld_port, $slurmd_port)"
  # --force: munged refuses folders whose parents are group-writable (e.g. a checkout made with
  # umask 002); for a throwaway test cluster a warning in its log is enough.
  munged --force --socket="$socket" --key-file="$dir/munge/munge.key" --log-file="$dir/log/munged.log" \
    --pid-file="$(pid_file munged)" --seed-file="$dir/munge/munged.seed" ||
    fail_start "munged did not start"
  # shellcheck disable=SC2016
  wait_for 10 "munged answering on $socket" \
    bash -c 'munge -n -S "$1" | unmunge -S "$1"' _ "$socket"

  slurmctld -f "$conf" || fail_start "slurmctld did not start"
  wait_for 20 "slurmctld answering (scontrol ping)" bash -c 'scontrol ping | grep -q UP'
  slurmd -f "$conf" || fail_start "slurmd did not start"

  local i state=""
  for ((i = 0; i < timeout_s * 10; i++)); do
    state=$(sinfo -h -N -n "$host" -o %T 2>/dev/null | head -n 1 || true)
    [ "$state" = idle ] && break
    for c in munged slurmctld slurmd; do
      if [ -z "$(running_pid "$c")" ] && ((i > 20)); then
        fail_start "$c is not running"
      fi
    done
    sleep 0.1
  done
  [ "$state" = idle ] || fail_start "node $host not idle within $timeout_s s (state: '${state:-none}')"
  note "node $host idle: $cpus CPUs, ${mem_mb} MB, partition debug"
  echo "export SLURM_CONF=$conf"
}

case $action in
start) start_cluster ;;
stop)
  stop_cluster
  note "stopped (folder $dir kept)"
  ;;
status)
  for c in "${daemons[@]}"; do
    [ -n "$(running_pid "$c")" ] || {
      note "$c not running"
      exit 1
    }
  done
  note "running; export SLURM_CONF=$conf"
  ;;
*) usage ;;
esac

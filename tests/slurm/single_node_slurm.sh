# Sourced by the Slurm tests: a private single-node Slurm cluster (munged, slurmctld,
# slurmd) under one folder, with its own munge key and socket, slurm.conf, state, spool and
# logs. Nothing under /etc or /run is configured or written: clients find the cluster through
# SLURM_CONF. Needs root (slurmd starts jobs as their user) and Debian's slurm-wlm and munge.
#   slurm_start DIR   start it (waiting up to 20 s for the node); exports SLURM_CONF; fails
#                     with one line if it cannot.
#                     DIR's parents must be searchable by all (munged checks its socket's path).
#   slurm_stop        stop the daemons started by slurm_start (idempotent; call it from a trap)
#   slurm_logs        the tail of the daemons' logs, for a failure message

slurm_start() {
  SLURM_DIR=$1
  local d=$SLURM_DIR tool
  for tool in munged slurmctld slurmd sbatch squeue scontrol scancel; do
    command -v "$tool" >/dev/null || {
      echo "single_node_slurm: $tool not found (install slurm-wlm and munge: scripts/install-deps.sh)" >&2
      return 1
    }
  done
  mkdir -p "$d/munge" "$d/state" "$d/spool" "$d/log"
  # munged checks permissions: the socket's folder must be searchable by all, the key private.
  chmod 755 "$d" "$d/munge"
  head -c 1024 /dev/urandom >"$d/munge/munge.key"
  chmod 600 "$d/munge/munge.key"
  munged --key-file="$d/munge/munge.key" --socket="$d/munge/munge.sock" \
    --pid-file="$d/munge/munged.pid" --log-file="$d/log/munged.log" --seed-file="$d/munge/munged.seed" ||
    { echo "single_node_slurm: munged did not start (see $d/log/munged.log)" >&2; return 1; }

  # Two free TCP ports for slurmctld and slurmd, so that this cluster never meets another.
  local ports node cpus mem_mb
  ports=$(python3 -c 'import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
  node=$(hostname -s)
  cpus=$(nproc)
  mem_mb=1000  # declared only; memory is not a scheduled resource here (CR_Core)
  cat >"$d/slurm.conf" <<CONF
ClusterName=magrains-test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=${ports% *}
SlurmdPort=${ports#* }
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$d/munge/munge.sock
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
ReturnToService=2
SlurmdParameters=config_overrides
# scancel: SIGTERM, then SIGKILL after 5 s (the sbatch script turns SIGTERM into a clean stop).
KillWait=5
# Finished jobs stay visible to scontrol for 10 min (there is no accounting database for sacct).
MinJobAge=600
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$d/slurm.conf
  slurmctld -i || { echo "single_node_slurm: slurmctld did not start (see $d/log/slurmctld.log)" >&2; return 1; }
  slurmd || { echo "single_node_slurm: slurmd did not start (see $d/log/slurmd.log)" >&2; return 1; }
  local i
  for i in $(seq 1 100); do  # up to 20 s for the node to report idle
    if sinfo -h -o %t 2>/dev/null | grep -qx idle; then return 0; fi
    sleep 0.2
  done
  echo "single_node_slurm: the node did not become idle within 20 s (see $d/log/)" >&2
  return 1
}

# True while process $1 exists and is not a zombie.
slurm_alive() { [ -r "/proc/$1/stat" ] && ! grep -q '^[0-9]* ([^)]*) Z' "/proc/$1/stat" 2>/dev/null; }

slurm_stop() {
  [ -n "${SLURM_DIR:-}" ] || return 0
  local f pid p
  # Jobs first: slurmstepd and the job's processes outlive slurmd. Cancel them, then end
  # what is left of them: the processes whose environment names this cluster's slurm.conf.
  scancel --quiet --user="$(id -un)" 2>/dev/null || true
  for _ in $(seq 1 50); do [ -z "$(squeue -h 2>/dev/null)" ] && break; sleep 0.2; done
  for p in /proc/[0-9]*; do
    pid=${p#/proc/}
    [ "$pid" != $$ ] || continue
    if { tr '\0' '\n' <"$p/environ"; } 2>/dev/null | grep -qx "SLURM_CONF=$SLURM_DIR/slurm.conf"; then
      kill -9 "$pid" 2>/dev/null || true
    fi
  done
  for f in "$SLURM_DIR/slurmd.pid" "$SLURM_DIR/slurmctld.pid" "$SLURM_DIR/munge/munged.pid"; do
    [ -s "$f" ] || continue
    pid=$(cat "$f")
    kill "$pid" 2>/dev/null || continue
    for _ in $(seq 1 50); do slurm_alive "$pid" || break; sleep 0.1; done
    if slurm_alive "$pid"; then kill -9 "$pid" 2>/dev/null || true; fi
  done
  SLURM_DIR=
}

slurm_logs() {
  local f
  for f in "$SLURM_DIR"/log/*.log; do
    echo "--- $f (last 15 lines)"
    tail -n 15 "$f"
  done
}

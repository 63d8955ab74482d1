# A one-node Slurm cluster on this machine, for tests: munged, slurmctld and
# slurmd (Debian's munge and slurm-wlm) in a temporary configuration of their
# own (slurm.conf, munge key and socket, spool, state and logs under one folder,
# ports that were free), as root. Sourced by a bash script:
#   source local_cluster.sh
#   cluster_start DIR || skip "$cluster_error"   # exports SLURM_CONF for sbatch, squeue, ...
#   ...
#   cluster_stop                                  # also what a trap on EXIT should call
# cluster_start returns 1 with the reason in $cluster_error when the cluster
# cannot run here (missing programs, not root, a daemon that does not come up).
# The folders above DIR must be searchable by all (munged checks its socket's path).

cluster_pids=()
cluster_dir=''
cluster_error=''

cluster_log_tail() {
  local f
  for f in "$cluster_dir"/log/*.log; do
    [[ -s $f ]] && { echo "--- $f"; tail -n 15 "$f"; }
  done
}

cluster_port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

cluster_start() {
  cluster_dir=$1
  local p
  for p in munged mungekey slurmctld slurmd sbatch squeue sinfo scontrol; do
    if ! command -v "$p" >/dev/null; then
      cluster_error="$p not found (Debian: apt-get install slurm-wlm munge)"
      return 1
    fi
  done
  if [[ $(id -u) -ne 0 ]]; then
    cluster_error="a local slurmd needs root (it runs jobs as their user); running as $(id -un)"
    return 1
  fi
  mkdir -p "$cluster_dir"/{key,socket,state,spool,log}
  chmod 755 "$cluster_dir" "$cluster_dir/socket"  # munged wants its socket's folder reachable by all
  chmod 700 "$cluster_dir/key"
  mungekey --create --keyfile="$cluster_dir/key/munge.key" 2>"$cluster_dir/log/mungekey.log" || {
    cluster_error="mungekey failed: $(cat "$cluster_dir/log/mungekey.log")"
    return 1
  }
  local socket="$cluster_dir/socket/munge.socket"
  munged --foreground --socket="$socket" --key-file="$cluster_dir/key/munge.key" \
    --pid-file="$cluster_dir/munged.pid" --seed-file="$cluster_dir/key/seed" \
    --log-file="$cluster_dir/log/munged.log" 2>>"$cluster_dir/log/munged.log" &
  cluster_pids+=($!)
  local i
  for ((i = 0; i < 50; ++i)); do
    [[ -S $socket ]] && break
    sleep 0.1
  done
  if [[ ! -S $socket ]]; then
    cluster_error="munged did not start: $(cluster_log_tail)"
    return 1
  fi

  # Two free ports next to each other, away from Slurm's 6817/6818.
  local base ctld_port='' d_port=''
  for ((i = 0; i < 50; ++i)); do
    base=$((20000 + (RANDOM % 20000) * 2))
    if cluster_port_free "$base" && cluster_port_free "$((base + 1))"; then
      ctld_port=$base d_port=$((base + 1))
      break
    fi
  done
  [[ -n $ctld_port ]] || { cluster_error="no two free ports found"; return 1; }

  local host cpus memory
  host=$(hostname -s)
  cpus=$(nproc)
  memory=$(awk '/^MemTotal:/ { printf "%d", $2 / 1024 * 0.8 }' /proc/meminfo)
  cat >"$cluster_dir/slurm.conf" <<EOF
ClusterName=hybridtest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$cluster_dir/state
SlurmdSpoolDir=$cluster_dir/spool
SlurmctldPidFile=$cluster_dir/slurmctld.pid
SlurmdPidFile=$cluster_dir/slurmd.pid
SlurmctldLogFile=$cluster_dir/log/slurmctld.log
SlurmdLogFile=$cluster_dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/backfill
# A scheduling pass every second (defaults: 60 s main, 30 s backfill), so that a job
# whose dependency is met starts at once: tests/slurm/sweep.sh took 16 s, now 6.6 s.
SchedulerParameters=sched_interval=1,bf_interval=1
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
MinJobAge=600
NodeName=hybridtest NodeHostname=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF="$cluster_dir/slurm.conf"
  slurmctld -D -i -f "$SLURM_CONF" >>"$cluster_dir/log/slurmctld.out" 2>&1 &
  cluster_pids+=($!)
  slurmd -D -N hybridtest -f "$SLURM_CONF" >>"$cluster_dir/log/slurmd.out" 2>&1 &
  cluster_pids+=($!)
  # Up when the node is idle (slurmd registered with slurmctld).
  local state=''
  for ((i = 0; i < 300; ++i)); do
    state=$(sinfo -h -n hybridtest -o %T 2>/dev/null || true)
    [[ $state == idle ]] && return 0
    for p in "${cluster_pids[@]}"; do
      if ! kill -0 "$p" 2>/dev/null; then
        cluster_error="a Slurm daemon exited at start: $(tail -n 5 "$cluster_dir"/log/*.out 2>/dev/null) $(cluster_log_tail)"
        return 1
      fi
    done
    sleep 0.1
  done
  cluster_error="the node did not become idle in 30 s (state '${state}'): $(cluster_log_tail)"
  return 1
}

# Waits until job $1 has left the queue (at most $2 seconds); prints its final state.
cluster_wait_job() {
  local job=$1 limit=$2 start=$SECONDS state
  while ((SECONDS - start < limit)); do
    state=$(scontrol show job "$job" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | sort -u | tr '\n' ' ')
    case $state in
      *PENDING* | *RUNNING* | *CONFIGURING* | *COMPLETING* | '') sleep 0.5 ;;
      *) echo "${state% }"; return 0 ;;
    esac
  done
  echo "TIMEOUT"
  return 1
}

cluster_stop() {
  local p i alive
  # Jobs still queued or running on this cluster (a test that failed half-way) go first,
  # while slurmctld is there to cancel them.
  if [[ -n ${SLURM_CONF:-} && -f ${SLURM_CONF:-} ]] && ((${#cluster_pids[@]})); then
    scancel --quiet --full --user="$(id -un)" 2>/dev/null || true
    for ((i = 0; i < 50; ++i)); do
      [[ -z $(squeue -h -o %i 2>/dev/null) ]] && break
      sleep 0.1
    done
  fi
  for p in "${cluster_pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for ((i = 0; i < 50; ++i)); do
    alive=0
    for p in "${cluster_pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
    ((alive)) || break
    sleep 0.1
  done
  for p in "${cluster_pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  cluster_pids=()
}

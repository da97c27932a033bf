#!/bin/bash
# A real one-node Slurm cluster, private to this test: its own slurm.conf, munge
# key and munged socket, state, spool, logs and ports, all in a temporary
# folder. It plans a 4-trial sweep of the box room, runs it as a Slurm array
# job through the shipped deploy/slurm/sweep.sbatch, merges it, runs the same
# spec locally, and checks that both give the same summary.json and trials.csv,
# byte for byte.
#
#   tests/cluster/slurm_sweep_test.sh BUILD/harness/salsa SOURCE_DIR
#
# Needs root (slurmd runs jobs as root here) and the Debian packages slurm-wlm
# and munge (scripts/install_deps.sh installs them). Exit 0 pass, 1 fail, 77
# skip (not root). Every daemon it starts is stopped by PID on exit, pass or
# fail; SALSA_KEEP_TMP=1 keeps the temporary folder for a look afterwards.
# shellcheck disable=SC2317  # the cleanup functions run from the EXIT trap
set -uo pipefail

readonly NAME=slurm_sweep_test
readonly BUDGET_S=240 # the whole test; ctest's TIMEOUT is 300
readonly START_S=$SECONDS

say() { echo "$NAME: $*"; }
skip() { echo "SKIP: $NAME: $*"; exit 77; }
fail() {
  FAIL_MSG="FAIL: $NAME: $*"
  echo "$FAIL_MSG"
  FAILED=1
  exit 1
}
# Seconds left of the budget (at least 1), for `timeout`.
left() {
  local l=$((BUDGET_S - (SECONDS - START_S)))
  ((l < 1)) && l=1
  echo "$l"
}

if [[ $# -ne 2 ]]; then
  echo "usage: $0 SALSA_EXECUTABLE SOURCE_DIR" >&2
  exit 2
fi
SALSA=$(realpath -e "$1" 2>/dev/null) || fail "no salsa executable at $1"
SRC=$(realpath -e "$2" 2>/dev/null) || fail "no source folder at $2"
readonly SALSA SRC
readonly SBATCH_SCRIPT=$SRC/deploy/slurm/sweep.sbatch
readonly SPEC=$SRC/tests/cluster/box_room_sweep.yaml
[[ -x $SALSA ]] || fail "$SALSA is not executable"
[[ -f $SBATCH_SCRIPT ]] || fail "no $SBATCH_SCRIPT"
[[ -f $SPEC ]] || fail "no $SPEC"

[[ $(id -u) -eq 0 ]] || skip "needs root (slurmd runs the test's jobs as root)"
missing=()
for tool in slurmctld slurmd sbatch sinfo squeue scancel munged mungekey munge unmunge; do
  command -v "$tool" >/dev/null || missing+=("$tool")
done
((${#missing[@]} == 0)) ||
  fail "missing ${missing[*]}: apt-get install -y --no-install-recommends slurm-wlm munge (scripts/install_deps.sh)"

# Trial selection must come from Slurm alone (and the local run must run all
# trials), whatever CI system runs this test.
unset SALSA_TRIAL_INDEX SLURM_ARRAY_TASK_ID SLURM_ARRAY_TASK_COUNT SLURM_ARRAY_TASK_MIN \
  JOB_COMPLETION_INDEX AWS_BATCH_JOB_ARRAY_INDEX AWS_BATCH_JOB_ARRAY_SIZE CI_NODE_INDEX \
  CI_NODE_TOTAL GTEST_SHARD_INDEX GTEST_TOTAL_SHARDS GTEST_SHARD_STATUS_FILE
# Nothing from an outer Slurm job or the machine's own cluster.
unset SLURM_JOB_ID SLURM_JOBID SLURM_CONF_SERVER SBATCH_PARTITION SBATCH_ACCOUNT SBATCH_QOS
export CI=1

# Not noexec: slurmd runs the batch script from its spool folder in here.
TMP=$(mktemp -d "${TMPDIR:-/tmp}/salsa-slurm-test.XXXXXX") || fail "mktemp"
readonly TMP
# munged wants every folder above its socket searchable by all, and its own
# folders writable by root alone.
chmod 0711 "$TMP"
mkdir -p "$TMP"/{munge,state,spool,run,log,jobs} && chmod 0755 "$TMP/munge"

MUNGED_PID="" CTLD_PID="" SLURMD_PID="" FAILED=0 FAIL_MSG="" PASS_MSG=""
export SLURM_CONF=$TMP/slurm.conf

# Run a step in the background under the time budget, output to a file, and
# wait for it: `wait` returns at once on INT/TERM (a foreground child would
# hold the trap back until it ended), and cleanup then stops the step.
STEP_PID=""
step() {
  local out=$1 rc
  shift
  timeout "$(left)" "$@" >"$out" 2>&1 &
  STEP_PID=$!
  wait "$STEP_PID"
  rc=$?
  STEP_PID=""
  return "$rc"
}

# Stop a daemon by PID: TERM, up to 15 s, then KILL.
stop_pid() {
  local pid=$1 what=$2 i
  [[ -n $pid ]] || return 0
  kill -0 "$pid" 2>/dev/null || { wait "$pid" 2>/dev/null; return 0; }
  kill -TERM "$pid" 2>/dev/null
  for ((i = 0; i < 150; i++)); do
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  if kill -0 "$pid" 2>/dev/null; then
    say "$what (pid $pid) ignored TERM; killing it"
    kill -KILL "$pid" 2>/dev/null
  fi
  wait "$pid" 2>/dev/null
  return 0
}

# slurmstepd processes of this cluster (they outlive slurmd): found by the
# private SLURM_CONF in their environment, which they inherit from our slurmd.
our_stepds() {
  local p
  for p in $(pgrep -x slurmstepd 2>/dev/null); do
    tr '\0' '\n' <"/proc/$p/environ" 2>/dev/null | grep -qxF "SLURM_CONF=$SLURM_CONF" && echo "$p"
  done
}

cleanup() {
  local rc=$? i p
  trap - EXIT INT TERM
  ((rc != 0)) && FAILED=1
  stop_pid "$STEP_PID" "the running step"
  # Cancel what is still queued or running, so that no job outlives the cluster.
  if [[ -n $CTLD_PID ]] && kill -0 "$CTLD_PID" 2>/dev/null; then
    timeout 10 scancel --user=root >/dev/null 2>&1
    for ((i = 0; i < 100; i++)); do
      [[ -z $(timeout 5 squeue -h -o %i 2>/dev/null) ]] && break
      sleep 0.2
    done
  fi
  stop_pid "$SLURMD_PID" slurmd
  for p in $(our_stepds); do
    say "killing leftover slurmstepd $p"
    kill -KILL "$p" 2>/dev/null
  done
  stop_pid "$CTLD_PID" slurmctld
  stop_pid "$MUNGED_PID" munged
  if ((FAILED)); then
    local f
    for f in "$TMP"/log/*.log "$TMP"/log/*.stderr "$TMP"/log/*.out "$TMP"/jobs/*; do
      [[ -s $f ]] || continue
      # A daemon's stderr only when its log file says nothing.
      [[ $f == *.stderr && -s ${f%.stderr}.log ]] && continue
      echo "---- ${f#"$TMP"/} (last 25 lines)"
      tail -n 25 "$f"
    done
  fi
  if [[ ${SALSA_KEEP_TMP:-0} == 1 ]]; then
    say "kept $TMP"
  else
    rm -rf "$TMP"
  fi
  say "took $((SECONDS - START_S)) s"
  if ((FAILED)); then
    echo "${FAIL_MSG:-FAIL: $NAME: exit $rc}"
  else
    echo "$PASS_MSG"
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'FAIL_MSG="FAIL: $NAME: interrupted (SIGINT)"; exit 130' INT
trap 'FAIL_MSG="FAIL: $NAME: interrupted (SIGTERM)"; exit 143' TERM

# ---- ports: two free ones in a high range (nothing listening there)
port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
CTLD_PORT="" SLURMD_PORT=""
for ((try = 0; try < 50; try++)); do
  p=$((20000 + RANDOM % 40000))
  if port_free "$p" && port_free $((p + 1)); then
    CTLD_PORT=$p SLURMD_PORT=$((p + 1))
    break
  fi
done
[[ -n $CTLD_PORT ]] || fail "found no free port pair"

# ---- munge: a private key and daemon
mungekey --create --keyfile="$TMP/munge/munge.key" >/dev/null 2>&1 ||
  dd if=/dev/urandom of="$TMP/munge/munge.key" bs=1 count=1024 status=none
chmod 0600 "$TMP/munge/munge.key"
readonly MUNGE_SOCKET=$TMP/munge/munge.socket
munged --foreground --socket="$MUNGE_SOCKET" --key-file="$TMP/munge/munge.key" \
  --pid-file="$TMP/munge/munged.pid" --log-file="$TMP/log/munged.log" \
  --seed-file="$TMP/munge/munged.seed" >"$TMP/log/munged.stderr" 2>&1 &
MUNGED_PID=$!
for ((i = 0; i < 100; i++)); do
  [[ -S $MUNGE_SOCKET ]] && break
  kill -0 "$MUNGED_PID" 2>/dev/null || fail "munged exited (see log/munged.log)"
  sleep 0.1
done
munge -n --socket="$MUNGE_SOCKET" 2>/dev/null | unmunge --socket="$MUNGE_SOCKET" >/dev/null 2>&1 ||
  fail "munged does not answer on $MUNGE_SOCKET"

# ---- slurm.conf
HOST=$(hostname -s 2>/dev/null); HOST=${HOST:-localhost}
# The node as slurmd sees it (CPUs, sockets, cores, threads, memory), renamed to
# this host and reached on loopback.
NODE_LINE=$(slurmd -C 2>/dev/null | grep -m1 '^NodeName=') || fail "slurmd -C printed no node line"
NODE_LINE=$(sed -E "s/^NodeName=[^ ]+/NodeName=$HOST NodeAddr=127.0.0.1 NodeHostname=$HOST/" <<<"$NODE_LINE")
: >"$TMP/plugstack.conf"
cat >"$SLURM_CONF" <<EOF
# Written by tests/cluster/slurm_sweep_test.sh: a private one-node cluster.
ClusterName=salsatest
SlurmctldHost=$HOST(127.0.0.1)
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$MUNGE_SOCKET
CredType=cred/munge
StateSaveLocation=$TMP/state
SlurmdSpoolDir=$TMP/spool
SlurmctldPidFile=$TMP/run/slurmctld.pid
SlurmdPidFile=$TMP/run/slurmd.pid
SlurmctldLogFile=$TMP/log/slurmctld.log
SlurmdLogFile=$TMP/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
PlugStackConfig=$TMP/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
MailProg=/bin/true
InactiveLimit=0
KillWait=5
# sbatch --wait polls after 2, 8, 32, 32 ... s unless MinJobAge/2 is smaller:
# a short MinJobAge keeps it polling every 2 s (finished jobs stay 5 s or more).
MinJobAge=5
$NODE_LINE State=UNKNOWN
PartitionName=test Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
EOF

# ---- the daemons, in the foreground of their own background processes
slurmctld -D -c -f "$SLURM_CONF" >"$TMP/log/slurmctld.stderr" 2>&1 &
CTLD_PID=$!
slurmd -D -f "$SLURM_CONF" -N "$HOST" >"$TMP/log/slurmd.stderr" 2>&1 &
SLURMD_PID=$!
say "cluster salsatest on $HOST, ports $CTLD_PORT/$SLURMD_PORT, folder $TMP"

state=""
for ((i = 0; i < 120; i++)); do # 60 s
  kill -0 "$CTLD_PID" 2>/dev/null || fail "slurmctld exited (see log/slurmctld.log)"
  kill -0 "$SLURMD_PID" 2>/dev/null || fail "slurmd exited (see log/slurmd.log)"
  state=$(timeout 5 sinfo -h -N -n "$HOST" -o %t 2>/dev/null | head -n1)
  [[ $state == idle ]] && break
  sleep 0.5
done
[[ $state == idle ]] || fail "node $HOST not idle after 60 s (state '${state:-none}')"
say "node $HOST idle after $((SECONDS - START_S)) s"

# ---- plan, submit as the deploy script says, merge
step "$TMP/log/plan.out" "$SALSA" sweep plan "$SPEC" --out "$TMP/slurm" || fail "sweep plan failed"
N=$(grep -o '"trial_count": *[0-9]*' "$TMP/slurm/plan.json" | grep -o '[0-9]*$')
[[ $N == 4 ]] || fail "plan.json has trial_count '${N}', expected 4"

export SALSA # the executable the batch script runs (sbatch exports the environment)
t0=$SECONDS
step "$TMP/log/sbatch.out" sbatch --wait --array=0-$((N - 1))%16 --chdir="$TMP" \
  --output="$TMP/jobs/%A_%a.out" "$SBATCH_SCRIPT" "$TMP/slurm"
rc=$?
((rc == 124)) && fail "sbatch --wait timed out"
((rc == 0)) || fail "sbatch --wait exited $rc: $(tr '\n' ' ' <"$TMP/log/sbatch.out")"
say "$(head -n1 "$TMP/log/sbatch.out"); the array took $((SECONDS - t0)) s"

# Every array task ran exactly the one trial Slurm gave it.
for ((i = 0; i < N; i++)); do
  outs=("$TMP"/jobs/*_"$i".out)
  out=${outs[0]}
  [[ -f $out ]] || fail "no job output for array task $i"
  grep -q "sweep run: 1 of $N trials selected (SLURM_ARRAY_TASK_ID)" "$out" || fail "array task $i did not run one trial: $(tail -n 3 "$out")"
done

step "$TMP/log/merge.out" "$SALSA" sweep merge "$TMP/slurm" ||
  fail "sweep merge of the Slurm sweep failed: $(tail -n 3 "$TMP/log/merge.out")"

# ---- the same sweep on this machine
step "$TMP/log/local.out" "$SALSA" sweep "$SPEC" --out "$TMP/local" -j 2 ||
  fail "the local sweep failed: $(tail -n 3 "$TMP/log/local.out")"

# ---- the same results
trials=$(find "$TMP/slurm/trials" -mindepth 2 -maxdepth 2 -name report.json | wc -l)
((trials == N)) || fail "$trials trial folders with a report.json under slurm/trials, expected $N"
for f in summary.json trials.csv; do
  [[ -s $TMP/slurm/$f ]] || fail "slurm/$f missing or empty"
  cmp -s "$TMP/slurm/$f" "$TMP/local/$f" ||
    fail "slurm/$f differs from local/$f: $(cmp "$TMP/slurm/$f" "$TMP/local/$f" 2>&1)"
done

PASS_MSG="PASS: $NAME: $N trials as a Slurm array == the same sweep run locally (summary.json, trials.csv identical)"
exit 0

#!/bin/bash
# Run a planned salsa sweep on Slurm: one trial per array task.
#
# The whole workflow (DIR on a file system that every node sees):
#
#   DIR=/shared/sweeps/nightly
#   salsa sweep plan spec.yaml --out "$DIR"                 # writes $DIR/plan.json
#   N=$(jq .trial_count "$DIR/plan.json")
#   #  without jq: N=$(grep -o '"trial_count": *[0-9]*' "$DIR/plan.json" | grep -o '[0-9]*$')
#   JOBID=$(sbatch --parsable --array=0-$((N-1))%16 deploy/slurm/sweep.sbatch "$DIR")
#   #  %16: at most 16 trials run at once; drop it to let Slurm run them all.
#   sbatch --dependency=afterany:"$JOBID" --wrap="salsa sweep merge '$DIR'"
#   #  afterany: merge even when some trials failed (merge reports them and exits 1).
#   #  Or block until the array ends: sbatch --wait --array=... ; salsa sweep merge "$DIR"
#
# The plan records each scenario's absolute path: every node must see the
# checkout (scenarios and scenes) at the same path, e.g. on the shared file system.
#
# Array task i runs trial i (salsa reads SLURM_ARRAY_TASK_ID; with fewer array
# tasks than trials, task k of n runs the trials with index mod n == k). Each
# trial writes $DIR/trials/<id>/ atomically and a finished trial is skipped, so
# a failed or preempted task can simply be resubmitted (or the whole array:
# `sbatch --array=0-$((N-1)) ...` again runs only what is missing).
#
# Arguments / environment:
#   $1 or SALSA_SWEEP_DIR   the planned sweep folder (required)
#   SALSA                   the salsa executable (default: `salsa` on PATH)
#   SALSA_SWEEP_JOBS        trial processes per task (default 1; raise it with
#                           --cpus-per-task when you shard: --array=0-7 for 100 trials)
#
# Options given on the sbatch command line override the #SBATCH lines below
# (e.g. --partition, --time, --output=/shared/logs/%x-%A_%a.out).
#SBATCH --job-name=salsa-sweep
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=00:30:00
#SBATCH --requeue
#SBATCH --output=salsa-sweep-%A_%a.out

set -euo pipefail

DIR="${1:-${SALSA_SWEEP_DIR:-}}"
if [[ -z "$DIR" ]]; then
  echo "usage: sbatch --array=0-\$((N-1)) $0 SWEEP_DIR   (or set SALSA_SWEEP_DIR)" >&2
  exit 2
fi
if [[ ! -f "$DIR/plan.json" ]]; then
  echo "$DIR/plan.json not found: run \`salsa sweep plan SPEC --out $DIR\` first" >&2
  exit 2
fi
SALSA="${SALSA:-salsa}"

# One core per trial: keep the renderer (Mesa llvmpipe) and the math libraries
# from starting a thread per core of the node, which would oversubscribe the
# cores Slurm did not give this task.
export LP_NUM_THREADS="${LP_NUM_THREADS:-${SLURM_CPUS_PER_TASK:-1}}"
export OMP_NUM_THREADS="${OMP_NUM_THREADS:-${SLURM_CPUS_PER_TASK:-1}}"
export OPENBLAS_NUM_THREADS="${OPENBLAS_NUM_THREADS:-1}"
# Plain output in the job log (no progress bars).
export CI="${CI:-1}"

echo "salsa sweep: job ${SLURM_ARRAY_JOB_ID:-${SLURM_JOB_ID:-?}} task ${SLURM_ARRAY_TASK_ID:-?}" \
     "of ${SLURM_ARRAY_TASK_COUNT:-?} on $(hostname -s), dir $DIR"

# One core per task (the default): each trial simulates, processes and
# rasterizes on one thread (--trial-threads 1); with --cpus-per-task=2 or more
# a trial renders ahead on a second thread. The results are the same.
TRIAL_THREADS=1
if [[ "${SLURM_CPUS_PER_TASK:-1}" =~ ^[0-9]+$ ]] && (( SLURM_CPUS_PER_TASK > 1 )); then TRIAL_THREADS=2; fi

# The trial index comes from SLURM_ARRAY_TASK_ID (and SLURM_ARRAY_TASK_COUNT/MIN).
exec "$SALSA" sweep run "$DIR" -j "${SALSA_SWEEP_JOBS:-1}" --trial-threads "$TRIAL_THREADS"

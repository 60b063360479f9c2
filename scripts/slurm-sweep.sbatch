#!/bin/bash
# Spreads one magrains sweep over a Slurm job array: task I of N runs shard I/N.
# Usage (from the repository, after building build/magrains):
#   sbatch --array=1-16 scripts/slurm-sweep.sbatch configs/sweeps/fig3.toml out/fig3
# The number of shards N is the array's task count; a task resubmitted alone (after a
# cancel, a time-out or a node failure) must be told N, the third argument:
#   sbatch --array=7 scripts/slurm-sweep.sbatch configs/sweeps/fig3.toml out/fig3 16
# then, when every task has finished (e.g. sbatch --dependency=afterok:<jobid> ...):
#   build/magrains collect out/fig3 && build/magrains plot out/fig3/aggregate.csv --out out/fig3/fig3.png
# Every task writes its run folders into the one shared OUT folder (distinct names); a task
# that is killed or preempted is simply resubmitted: finished runs are recognised by their
# config hash and skipped, unfinished ones redone.
#SBATCH --job-name=magrains-sweep
#SBATCH --cpus-per-task=8
#SBATCH --mem-per-cpu=500M
#SBATCH --time=02:00:00
#SBATCH --output=slurm-%A_%a.out
#SBATCH --signal=B:INT@120
set -euo pipefail
usage="usage: sbatch --array=1-N scripts/slurm-sweep.sbatch SWEEP.toml OUT [N]"
SWEEP=${1:?$usage}
OUT=${2:?$usage}
BIN=${MAGRAINS:-build/magrains}
: "${SLURM_ARRAY_TASK_ID:?submit as a job array: sbatch --array=1-N ...}"
N=${3:-${SLURM_ARRAY_TASK_COUNT:-$SLURM_ARRAY_TASK_MAX}}
if [ "$SLURM_ARRAY_TASK_ID" -gt "$N" ]; then
  echo "slurm-sweep.sbatch: task $SLURM_ARRAY_TASK_ID of $N shards: resubmit a single task with N," \
    "the third argument ($usage)" >&2
  exit 2
fi
# --signal=B:INT@120 sends Ctrl-C to this script only, 2 minutes before the time limit; pass
# it on so the sweep stops cleanly (finished runs kept, running ones abandoned). SIGTERM
# (scancel) is not passed on: Slurm sends it to every process of the task, the sweep
# included, and a second signal would make the sweep exit at once instead of cleanly.
"$BIN" sweep "$SWEEP" --out "$OUT" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "${SLURM_ARRAY_TASK_ID}/${N}" &
PID=$!
trap 'kill -INT $PID' INT
trap ':' TERM
# A trapped signal interrupts `wait` (status > 128) while the sweep runs on: wait again until
# the sweep itself has ended, and exit with its status (a second `wait` on a sweep already
# reaped would return 127 instead of the sweep's own code).
status=0
while :; do
  wait "$PID" && status=0 || status=$?
  kill -0 "$PID" 2>/dev/null || break
done
exit "$status"

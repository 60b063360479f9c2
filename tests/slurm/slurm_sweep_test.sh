#!/usr/bin/env bash
# Checks scripts/slurm-sweep.sbatch under a real single-node Slurm: a 4-task array runs a
# small sweep into one shared folder, one task is cancelled while it runs and resubmitted,
# and `magrains collect` must then give the same results.csv, aggregate.csv,
# cluster_sizes.csv and series_aggregate.csv as a local `magrains sweep` of the same sweep:
# the same runs, none twice, none missing, every number equal except the timing columns
# (wall_seconds, cpu_seconds and their means, which legitimately differ between two
# executions). It also checks that tasks running at the same time into the shared folder
# never collide: their shards are disjoint, every run folder ends complete and no
# temporary file is left.
# Usage: slurm_sweep_test.sh MAGRAINS_BINARY SOURCE_DIR  (as root; see tests/slurm/single_node_slurm.sh)
set -euo pipefail
BIN=$(realpath "$1")
SRC=$(realpath "$2")
SBATCH_SCRIPT=$SRC/scripts/slurm-sweep.sbatch
TASKS=4
DEADLINE_S=150  # for all Slurm jobs together; the test takes well under a minute unloaded
t0=$(date +%s)
[ "$(id -u)" = 0 ] || { echo "slurm_sweep_test: FAIL: must run as root (slurmd starts the jobs)" >&2; exit 1; }

work=$(mktemp -d /tmp/magrains-slurm-test.XXXXXX)
chmod 755 "$work"  # munged refuses a socket below a folder that not everyone can search
# shellcheck source=single_node_slurm.sh
source "$SRC/tests/slurm/single_node_slurm.sh"
failed=1
cleanup() {
  slurm_stop
  if [ "$failed" = 0 ]; then rm -rf "$work"; else echo "slurm_sweep_test: files kept in $work" >&2; fi
}
trap cleanup EXIT
fail() {
  echo "slurm_sweep_test: FAIL: $*" >&2
  slurm_logs >&2 || true
  for f in "$work"/logs/*.out; do [ -e "$f" ] && { echo "--- $f"; cat "$f"; } >&2; done
  exit 1
}

# 12 runs of 150 grains propelled for 4 s, 3 per shard: long enough that a task can be caught
# while it runs.
RUNS=12
cat >"$work/sweep.toml" <<'TOML'
[sweep]
mixture = ["DD", "TD"]
dipole_ratio = [1, 5]
mix_ratio = [1.0]
seeds = 3
[scene]
n_grains = 150
arena_diameter_d = 32.0
[propulsion]
t_off_s = 4.0
TOML
n_runs=$("$BIN" sweep "$work/sweep.toml" --dry-run | wc -l)
[ "$n_runs" = $RUNS ] || fail "the sweep has $n_runs points, expected $RUNS"

# The shards the tasks will run are disjoint and together the whole sweep.
"$BIN" sweep "$work/sweep.toml" --dry-run | sort >"$work/all.txt"
for i in $(seq 1 $TASKS); do "$BIN" sweep "$work/sweep.toml" --dry-run --shard "$i/$TASKS"; done | sort >"$work/shards.txt"
cmp -s "$work/all.txt" "$work/shards.txt" || fail "the $TASKS shards are not a partition of the sweep"
"$BIN" sweep "$work/sweep.toml" --dry-run --shard "2/$TASKS" >"$work/shard2.txt"

slurm_start "$work/slurm" || fail "could not start Slurm"
mkdir -p "$work/logs" "$work/shared"
export MAGRAINS=$BIN
submit() {  # submit ARRAY [N]: prints the job id
  sbatch --parsable --array="$1" --cpus-per-task=1 --output="$work/logs/slurm-%A_%a.out" \
    --chdir="$work" "$SBATCH_SCRIPT" "$work/sweep.toml" "$work/shared" ${2:+"$2"}
}
job=$(submit "1-$TASKS") || fail "sbatch refused the array"

# state JOB TASK: the state of one array task (finished jobs stay known to scontrol: MinJobAge).
state() {
  scontrol show job -o "$1" 2>/dev/null | grep -E "ArrayTaskId=$2 " | sed -E 's/.* JobState=([A-Z_]+) .*/\1/'
}
wait_until() {  # wait_until WHAT COMMAND...: poll until COMMAND succeeds or the deadline passes
  local what=$1
  shift
  until "$@"; do
    [ $(($(date +%s) - t0)) -lt $DEADLINE_S ] ||
      fail "timed out after ${DEADLINE_S} s waiting for $what; queue: $(squeue -h -o '%i %T %r' | tr '\n' ';')"
    sleep 0.2
  done
}
# Once task 2 has begun its first run (the run's folder exists), cancel it (scancel:
# SIGTERM, which the script passes on to the sweep as Ctrl-C).
first2=$work/shared/$(head -n 1 "$work/shard2.txt")
task2_in_first_run() { [ "$(state "$job" 2)" = RUNNING ] && [ -d "$first2" ]; }
wait_until "task 2 to start its first run" task2_in_first_run
scancel "${job}_2"
task_cancelled() { [ "$(state "$job" 2)" = CANCELLED ]; }
wait_until "task 2 to be cancelled" task_cancelled
finished_in_shard2() {
  local n=0 name
  while read -r name; do [ -e "$work/shared/$name/config.hash" ] && n=$((n + 1)); done <"$work/shard2.txt"
  echo $n
}
left=$(($(wc -l <"$work/shard2.txt") - $(finished_in_shard2)))
[ "$left" -gt 0 ] || fail "task 2 finished all its runs before it was cancelled: nothing was interrupted"
# The sweep stopped cleanly (SIGTERM as one Ctrl-C): it abandoned its running run.
log2=$work/logs/slurm-${job}_2.out
wait_until "task 2's sweep to report its stop" grep -qE ' [1-9][0-9]* abandoned' "$log2"
echo "slurm_sweep_test: task 2 cancelled while running, $left of its runs unfinished"

# Resubmit task 2 alone; it must be told the number of shards.
job2=$(submit 2 $TASKS) || fail "sbatch refused the resubmitted task"
queue_empty() { [ -z "$(squeue -h -j "$job,$job2" 2>/dev/null)" ]; }
wait_until "the jobs to finish" queue_empty
for i in 1 3 4; do
  s=$(state "$job" $i)
  [ "$s" = COMPLETED ] || fail "task $i ended $s, expected COMPLETED"
done
s=$(state "$job2" 2)
[ "$s" = COMPLETED ] || fail "the resubmitted task 2 ended $s, expected COMPLETED"
slurm_s=$(($(date +%s) - t0))

# Tasks ran at the same time into the shared folder: some two tasks' [start, end) overlap.
times=$(scontrol show job -o "$job" | sed -E 's/.* ArrayTaskId=([0-9]+) .* StartTime=([^ ]+) EndTime=([^ ]+) .*/\1 \2 \3/')
overlap=$(while read -r id a b; do echo "$id $(date -d "$a" +%s) $(date -d "$b" +%s)"; done <<<"$times" |
  awk '{ id[NR] = $1; s[NR] = $2; e[NR] = $3 }
       END { for (i = 1; i <= NR; i++) for (j = i + 1; j <= NR; j++)
               if (s[i] < e[j] && s[j] < e[i]) { print id[i] "+" id[j]; exit } }')
[ -n "$overlap" ] || fail "no two tasks ran at the same time (times: $times)"
echo "slurm_sweep_test: tasks $overlap wrote into the shared folder at the same time"

# Every run folder is complete, none is extra, no temporary file is left.
ls "$work/shared" | sort >"$work/folders.txt"
cmp -s "$work/all.txt" "$work/folders.txt" || fail "the shared folder holds other folders than the sweep's points"
while read -r name; do
  for f in config.toml final.xyz summary.json point.json config.hash; do
    [ -s "$work/shared/$name/$f" ] || fail "$name/$f missing or empty"
  done
done <"$work/all.txt"
tmp=$(find "$work/shared" -name '*.tmp.*')
[ -z "$tmp" ] || fail "temporary files left: $tmp"

# Merge; compare with the same sweep run locally.
"$BIN" collect "$work/shared" 2>"$work/collect.err" || fail "collect: $(cat "$work/collect.err")"
grep -q "collected $RUNS runs;" "$work/collect.err" || fail "collect: $(cat "$work/collect.err")"
"$BIN" sweep "$work/sweep.toml" --out "$work/local" --jobs 2 2>/dev/null || fail "the local sweep failed"
python3 "$SRC/tests/slurm/same_tables.py" "$work/shared/results.csv" "$work/local/results.csv" \
  --key run --ignore wall_seconds,cpu_seconds || fail "results.csv differs"
python3 "$SRC/tests/slurm/same_tables.py" "$work/shared/aggregate.csv" "$work/local/aggregate.csv" \
  --key point_hash --ignore wall_seconds_mean,cpu_seconds_mean || fail "aggregate.csv differs"
cmp -s "$work/shared/cluster_sizes.csv" "$work/local/cluster_sizes.csv" || fail "cluster_sizes.csv differs"
cmp -s "$work/shared/series_aggregate.csv" "$work/local/series_aggregate.csv" || fail "series_aggregate.csv differs"
rows=$(($(wc -l <"$work/shared/results.csv") - 1))
[ "$rows" = $RUNS ] || fail "results.csv has $rows rows, expected $RUNS"

failed=0
echo "slurm_sweep_test: PASS (Slurm part ${slurm_s} s, whole test $(($(date +%s) - t0)) s)"

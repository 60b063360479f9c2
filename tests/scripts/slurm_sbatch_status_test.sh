#!/usr/bin/env bash
# scripts/slurm-sweep.sbatch exits with the sweep's own status, run outside Slurm with a fake
# sweep binary (MAGRAINS=...) and the array variables set by hand:
# 1. a sweep that fails at once with 2 (a bad sweep file): the task exits 2;
# 2. a sweep interrupted by Ctrl-C sent to the task (Slurm's --signal=B:INT): the task passes
#    it on, waits for the sweep to stop cleanly, and exits with the sweep's status (3 here);
# 3. the same with SIGTERM (scancel, the time limit) arriving while the sweep is stopping:
#    still the sweep's status, not 143 (with `wait || wait` the TERM interrupted the second wait).
# usage: slurm_sbatch_status_test.sh SOURCE_DIR
set -uo pipefail
src=${1:?usage: slurm_sbatch_status_test.sh SOURCE_DIR}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
check() { if [ "$2" = "$3" ]; then echo "ok: $1"; else echo "FAIL: $1: exit $3, expected $2"; failures=$((failures + 1)); fi; }

printf '#!/usr/bin/env bash\nexit 2\n' > "$tmp/fails"
# The stopping sweep is Python: a background job of a script starts with SIGINT ignored, which
# a shell's trap cannot undo but a program's own handler (as magrains installs) can.
cat > "$tmp/stops" <<PY
#!/usr/bin/env python3
import os, signal, sys, time
signal.signal(signal.SIGINT, lambda *_: (time.sleep(0.6), sys.exit(3)))
open("$tmp/started", "w").close()
time.sleep(10)
sys.exit(9)
PY
chmod +x "$tmp/fails" "$tmp/stops"

SLURM_ARRAY_TASK_ID=1 MAGRAINS="$tmp/fails" bash "$src/scripts/slurm-sweep.sbatch" sweep.toml "$tmp/out" 1 2>/dev/null
check "a sweep that exits 2 at once" 2 $?

# Slurm starts the task with SIGINT at its default; a background job here would inherit it
# ignored (and then the task's trap could not be set), so it is reset before bash starts.
start_task() {
  rm -f "$tmp/started"
  SLURM_ARRAY_TASK_ID=1 MAGRAINS="$tmp/stops" python3 -c 'import os, signal, sys
signal.signal(signal.SIGINT, signal.SIG_DFL)
os.execvp("bash", ["bash"] + sys.argv[1:])' "$src/scripts/slurm-sweep.sbatch" sweep.toml "$tmp/out" 1 2>/dev/null &
  task=$!
  for i in $(seq 200); do [ -e "$tmp/started" ] && break; sleep 0.05; done
  sleep 0.2
}
start_task
kill -INT "$task"
wait "$task"
check "a sweep stopped by Ctrl-C passed on by the task" 3 $?

start_task
kill -INT "$task"
sleep 0.2
kill -TERM "$task"
wait "$task"
check "SIGTERM while the sweep stops" 3 $?
exit "$failures"

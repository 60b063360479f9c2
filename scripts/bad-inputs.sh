#!/usr/bin/env bash
# The bad-input suite: every bad input tried on the real binary, each case asserting what
# magrains must do with it, and docs/bad-inputs.md generated from what it did.
#   scripts/bad-inputs.sh [MAGRAINS_BINARY] [OUTPUT.md]   run every case, write the table
#   scripts/bad-inputs.sh --check [MAGRAINS_BINARY]       run every case, write nothing (the CTest)
#   scripts/bad-inputs.sh --check --shard I/N [BINARY]    only cases I, I+N, I+2N, ... (the CTest
#                                                         runs them as N tests, in parallel)
# Each case runs in a scratch folder (so paths in messages are relative) and asserts:
#   - the exit status (2 a bad input, 1 a failure of the environment; never 0, a signal or a hang);
#   - one line said (progress lines aside), starting "magrains: ", at most 1100 bytes, and
#     holding the case's culprit (the file, key, line or flag named);
#   - the files left: the scratch folder exactly as before (nothing created, nothing changed),
#     unless the case says otherwise.
# The exit status is the number of failed cases (0: all held). A failed case is marked
# **FAILED** in the table with what did not hold.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$PWD
check_only=0
if [ "${1:-}" = "--check" ]; then check_only=1; shift; fi
shard_i=1 shard_n=1
if [ "$check_only" -eq 1 ] && [ "${1:-}" = "--shard" ]; then
  [[ ${2:-} =~ ^([1-9][0-9]*)/([1-9][0-9]*)$ ]] && [ "${BASH_REMATCH[1]}" -le "${BASH_REMATCH[2]}" ] \
    || { echo "bad-inputs: --shard ${2:-}: expected I/N with 1 <= I <= N" >&2; exit 2; }
  shard_i=${BASH_REMATCH[1]} shard_n=${BASH_REMATCH[2]}
  shift 2
fi
bin=$(realpath "${1:-build/magrains}")
doc=${2:-docs/bad-inputs.md}
[ -x "$bin" ] || { echo "bad-inputs: no binary $bin (build first)" >&2; exit 1; }

tmp=$(mktemp -d)
mounts=()
cleanup() {
  for m in "${mounts[@]}"; do umount "$m" 2>/dev/null || true; done
  chmod -R u+w "$tmp" 2>/dev/null || true
  rm -rf "$tmp"
}
trap cleanup EXIT
cd "$tmp"

rows=() cases=0 failed=0 failures=() case_index=0 shard_slot=0
follows=0  # set to 1 before a case that needs the one before it: both go to the same shard
md_cell() {  # escapes a table cell: | and newlines; cuts what is too long to read
  local s=${1//|/\\|}
  s=${s//$'\n'/ ⏎ }
  [ "${#s}" -gt 300 ] && s="${s:0:300}… (${#1} bytes)"
  printf '%s' "$s"
}
md_text() {  # a cell of prose (not a code span): md_cell, and HTML's & < > as entities, so
  # that a case quoting markup ("<img src=x onerror=...>") shows it, never runs it
  local s
  s=$(md_cell "$1")
  s=${s//&/'&amp;'}
  s=${s//</'&lt;'}
  s=${s//>/'&gt;'}
  printf '%s' "$s"
}
heading() { rows+=("" "### $1" "" "| Bad input | Command | Exit | What magrains says |" "|---|---|---|---|"); }
# The state of the scratch folder: every file with its content hash, every folder.
snapshot() { { find . -mindepth 1 -type d | sort; find . -type f -print0 | sort -z | xargs -0 -r md5sum; } 2>/dev/null; }
expect_files=same  # "same": the scratch folder must be unchanged; "any": the case checks itself
# in_shard: counts a case; true when it is this shard's.
in_shard() {
  case_index=$((case_index + 1))
  if [ "$follows" -eq 1 ]; then follows=0; else shard_slot=$((shard_slot + 1)); fi
  [ $(( (shard_slot - 1) % shard_n )) -eq $((shard_i - 1)) ]
}
# next_in_shard: true when the next case will be this shard's (to skip a costly setup).
next_in_shard() {
  local slot=$shard_slot
  [ "$follows" -eq 1 ] || slot=$((slot + 1))
  [ $(( (slot - 1) % shard_n )) -eq $((shard_i - 1)) ]
}
# What was said on stderr, progress lines (redrawn with \r, or "<label> [###...]" / "<label>
# done in ...") left out: they are not messages.
messages() { printf '%s\n' "$1" | tr '\r' '\n' | grep -Ev '^[A-Za-z0-9_ -]* \[[#.]*\]|^[A-Za-z0-9_ -]* done in |^$' || true; }
# record MARK WHAT RC SAID ARGS...: the row of a case (and its failure, from problems[]).
record() {
  local mark=$1 what=$2 rc=$3 said=$4; shift 4
  cases=$((cases + 1))
  if [ "${#problems[@]}" -gt 0 ]; then
    failed=$((failed + 1))
    mark=" **FAILED: $(IFS=';'; echo "${problems[*]}")**"
    failures+=("$what: ${problems[*]}")
  fi
  local cmd="magrains"
  for a in "$@"; do
    case $a in *[[:space:]]*|"") cmd+=" '$(md_cell "$a")'" ;; *) cmd+=" $(md_cell "$a")" ;; esac
  done
  rows+=("| $(md_text "$what") | \`$cmd\` | $rc$mark | $(md_text "${said:-(nothing)}") |")
}
# try RC CULPRIT DESCRIPTION ARGS...: runs magrains ARGS... and asserts the exit status RC,
# one line naming CULPRIT (a fixed string), and the files left.
try() {
  local want=$1 culprit=$2 what=$3; shift 3
  in_shard || return 0  # another shard's case
  local before after rc=0 err said lines
  problems=()
  [ "$expect_files" = same ] && before=$(snapshot)
  err=$(timeout 120 "$bin" "$@" 2>&1 >/dev/null) || rc=$?
  said=$(messages "$err")
  lines=$(printf '%s' "$said" | grep -c '' || true)
  [ "$rc" -eq 124 ] && problems+=("hung (killed after 120 s)")
  [ "$rc" -ne "$want" ] && problems+=("exit $rc, expected $want")
  if [ "$want" -eq 0 ]; then
    printf '%s' "$said" | head -n 1 | grep -q '^magrains: warning:' || problems+=("no warning first")
  else
    [ "$lines" -eq 1 ] || problems+=("$lines lines, expected 1")
    [ "${#said}" -le 1100 ] || problems+=("a line of ${#said} bytes")
  fi
  case $said in "magrains: "*) ;; *) problems+=("not a magrains: line") ;; esac
  case $said in *"$culprit"*) ;; *) problems+=("does not name $culprit") ;; esac
  if [ "$expect_files" = same ] && [ "$want" -ne 0 ]; then
    after=$(snapshot)
    [ "$before" = "$after" ] || problems+=("files changed: $( (diff <(printf '%s\n' "$before") <(printf '%s\n' "$after") || true) | grep '^[<>]' | head -3 | tr '\n' ' ')")
  fi
  local mark=""
  [ "$want" -eq 0 ] && mark=" (warned)"
  record "$mark" "$what" "$rc" "$said" "$@"
}
# holds RC CHECK DESCRIPTION ARGS...: a hostile case magrains must get through: exit RC in
# time (no hang, no signal), and CHECK (shell code run afterwards in the scratch folder; $out
# holds what magrains printed on stdout) true, e.g. no file written through a planted symlink.
# The files are the case's own (CHECK looks at them). The last column is the last line said on
# stderr. A row marked (held).
holds() {
  local want=$1 check=$2 what=$3; shift 3
  in_shard || return 0
  local rc=0 said errf
  problems=()
  errf=$(mktemp)
  out=$(timeout 120 "$bin" "$@" 2>"$errf") || rc=$?
  said=$(messages "$(cat "$errf")" | tail -n 1)
  rm -f "$errf"
  [ "$rc" -eq 124 ] && problems+=("hung (killed after 120 s)")
  [ "$rc" -ne "$want" ] && problems+=("exit $rc, expected $want")
  (eval "$check") || problems+=("did not hold: $check")
  record " (held)" "$what" "$rc" "$said" "$@"
}
# file NAME TEXT: writes an input file (printf format, so \n is a newline).
file() { printf "$2" > "$1"; }

fast=(--set scene.n_grains=20 --set stop.t_max_s=0.3 --set propulsion.t_off_s=0.2)
mkdir -p a_folder
printf '[sweep]\nmixture = ["DD"]\ndipole_ratio = [1]\nmix_ratio = [1.0]\nseeds = 1\n' > sw_ok.toml
# A finished run folder to draw, and to try rerunning into.
"$bin" run "${fast[@]}" --out run1 2>/dev/null

heading "Scene configs (magrains run CONFIG)"
file unknown_key.toml '[scene]\nn_grain = 300\n'
try 2 "unknown_key.toml:2: scene.n_grain" "unknown key (typo)" run unknown_key.toml
file unknown_section.toml '[sceen]\nn_grains = 300\n'
try 2 "unknown_section.toml:1: sceen" "unknown section" run unknown_section.toml
file wrong_type.toml '[physics]\ndt_s = "fast"\n'
try 2 "wrong_type.toml:2: physics.dt_s" "wrong type: string for a number" run wrong_type.toml
file float_for_int.toml '[scene]\nn_grains = 300.5\n'
try 2 "float_for_int.toml:2: scene.n_grains" "wrong type: float for an integer" run float_for_int.toml
file bool_type.toml '[physics]\nsleep = "yes"\n'
try 2 "bool_type.toml:2: physics.sleep" "wrong type: string for a boolean" run bool_type.toml
file table_for_value.toml '[scene]\nmixture = { a = 1 }\n'
try 2 "table_for_value.toml:2: scene.mixture" "wrong type: table for a string" run table_for_value.toml
file bad_choice.toml '[physics]\nbase_friction = "viscous"\n'
try 2 "bad_choice.toml:2: physics.base_friction" "not one of the choices" run bad_choice.toml
file bad_mixture.toml '[scene]\nmixture = "DX"\n'
try 2 "bad_mixture.toml:2: scene.mixture" "unknown mixture" run bad_mixture.toml
file n_zero.toml '[scene]\nn_grains = 0\n'
try 2 "n_zero.toml:2: scene.n_grains" "out of range: no grains" run n_zero.toml
file n_big.toml '[scene]\nn_grains = 5001\n'
try 2 "n_big.toml:2: scene.n_grains" "out of range: above the documented 5000 grains" run n_big.toml
file dt_big.toml '[physics]\ndt_s = 0.5\n'
try 2 "dt_big.toml:2: physics.dt_s" "out of range: time step" run dt_big.toml
file restitution.toml '[physics]\ngrain_restitution = 1.5\n'
try 2 "restitution.toml:2: physics.grain_restitution" "out of range: restitution above 1" run restitution.toml
file negative.toml '[scene]\ndipole_ratio = -1.0\n'
try 2 "negative.toml:2: scene.dipole_ratio" "out of range: negative dipole ratio" run negative.toml
file sides.toml '[scene]\narena_sides = 20000000\n'
try 2 "sides.toml:2: scene.arena_sides" "out of range: 20 million arena sides" run sides.toml
file nan.toml '[physics]\ngrain_friction = nan\n'
try 2 "nan.toml:2: physics.grain_friction" "not finite: nan" run nan.toml
file inf.toml '[stop]\nt_max_s = inf\n'
try 2 "inf.toml:2: stop.t_max_s" "not finite: inf" run inf.toml
file huge_int.toml '[scene]\nseed = 99999999999999999999\n'
try 2 "huge_int.toml:2:" "integer beyond 64 bits" run huge_int.toml
file seed_big.toml '[scene]\nseed = 9000000000000000000\n'
try 2 "seed_big.toml:2: scene.seed" "seed beyond 2^62" run seed_big.toml
file min_time.toml '[stop]\nt_max_s = 10.0\nmin_time_s = 20.0\n'
try 2 "min_time.toml: stop.min_time_s" "keys that contradict each other" run min_time.toml
file syntax.toml '[scene\nn_grains = 300\n'
try 2 "syntax.toml:1:" "syntax error: unclosed table header" run syntax.toml
file syntax2.toml '[physics]\nsleep = fal\n'
try 2 "syntax2.toml:2:" "syntax error: misspelt boolean" run syntax2.toml
file dup.toml '[scene]\nn_grains = 300\nn_grains = 200\n'
try 2 "dup.toml:3:" "duplicate key" run dup.toml
file newline_in_string.toml '[scene]\nmixture = "D\\nD"\n'
try 2 'newline_in_string.toml:2: scene.mixture' "string holding a newline" run newline_in_string.toml
printf '\xff\xfe[scene]\n' > binary.toml
try 2 "binary.toml:1:" "not text (invalid UTF-8)" run binary.toml
try 2 "no_such_config.toml" "missing file" run no_such_config.toml
try 2 "a_folder: is a folder" "a folder instead of a file" run a_folder "${fast[@]}"
try 2 "/dev/zero: not a regular file" "a device (/dev/zero) instead of a file: no endless read" run /dev/zero
mkfifo fifo.toml
try 2 "fifo.toml: not a regular file" "a FIFO instead of a file: no wait" run fifo.toml
head -c 5000000 /dev/zero | tr '\0' '#' > huge.toml
try 2 "huge.toml: larger than 4 MiB" "a 5 MB config (size cap)" run huge.toml
{ printf '[scene]\nmixture = "'; head -c 1000000 /dev/zero | tr '\0' 'x'; printf '"\n'; } > long_value.toml
try 2 "long_value.toml:2: scene.mixture" "a 1 MB string value: quoted short" run long_value.toml
{ printf '[scene]\n"'; head -c 100000 /dev/zero | tr '\0' 'k'; printf '" = 1\n'; } > long_key.toml
try 2 "long_key.toml:2:" "a 100 kB key: quoted short" run long_key.toml
file dense.toml '[scene]\nn_grains = 2000\n'
try 2 "scene.n_grains: cannot place 2000 grains" "too dense to place" run dense.toml

heading "Explicit grains ([[grains]]): Box2D's floats, required keys, counts"
grain='[[grains]]\ntype = 1\nx_d = 0.0\ny_d = 0.0\n'
file g_vx.toml "${grain}vx_dps = 1e39\n"
try 2 "g_vx.toml:5: grains[0].vx_dps" "velocity finite as a double, not as a float (was SIGABRT)" run g_vx.toml
file g_vy.toml "${grain}vy_dps = -1e39\n"
try 2 "g_vy.toml:5: grains[0].vy_dps" "negative velocity beyond float" run g_vy.toml
file g_angle.toml "${grain}angle_rad = 1e300\n"
try 2 "g_angle.toml:5: grains[0].angle_rad" "angle 1e300 (was SIGABRT)" run g_angle.toml
file g_omega.toml "${grain}omega_radps = 1e300\n"
try 2 "g_omega.toml:5: grains[0].omega_radps" "angular velocity 1e300 (was SIGABRT)" run g_omega.toml
file g_x.toml '[[grains]]\ntype = 1\nx_d = 1e300\ny_d = 0.0\n'
try 2 "g_x.toml:3: grains[0].x_d" "position 1e300" run g_x.toml
file g_nan.toml '[[grains]]\ntype = 1\nx_d = 0.0\ny_d = nan\n'
try 2 "g_nan.toml:4: grains[0].y_d" "position nan" run g_nan.toml
file g_str.toml '[[grains]]\ntype = 1\nx_d = "left"\ny_d = 0.0\n'
try 2 "g_str.toml:3: grains[0].x_d" "position a string" run g_str.toml
file g_nox.toml '[[grains]]\ntype = 1\ny_d = 1.0\n'
try 2 "g_nox.toml:1: grains[0].x_d: missing" "no x_d (was a silent 0, then unstable)" run g_nox.toml
file g_noy.toml '[[grains]]\ntype = 1\nx_d = 1.0\n'
try 2 "g_noy.toml:1: grains[0].y_d: missing" "no y_d" run g_noy.toml
file g_nopos.toml '[[grains]]\ntype = 1\n[[grains]]\ntype = 2\n'
try 2 "g_nopos.toml:1: grains[0].x_d: missing" "two grains without positions (were both at 0, 0)" run g_nopos.toml
file g_n.toml "[scene]\nn_grains = 300\n${grain}"
try 2 "g_n.toml:2: scene.n_grains" "scene.n_grains contradicts the [[grains]] listed (was ignored)" run g_n.toml
file g_one.toml "${grain}"
try 2 "--set scene.n_grains" "--set scene.n_grains against [[grains]]" run g_one.toml --set scene.n_grains=5
python3 -c "print(''.join('[[grains]]\ntype = 1\nx_d = 0.0\ny_d = 0.0\n' for _ in range(5001)))" > g_many.toml
try 2 "g_many.toml:1: grains: lists 5001 grains" "5001 explicit grains (the cap is 5000, as scene.n_grains)" run g_many.toml
file g_out.toml '[[grains]]\ntype = 1\nx_d = 100.0\ny_d = 0.0\n'
try 2 "grains[0]: centre (100.000000, 0.000000) lies outside the arena" "explicit grain outside the arena" run g_out.toml
file g_notype.toml '[[grains]]\nx_d = 1.0\ny_d = 0.0\n'
try 2 "g_notype.toml:1: grains[0].type: missing" "explicit grain without a type" run g_notype.toml
file g_type3.toml '[[grains]]\ntype = 3\nx_d = 0.0\ny_d = 0.0\n'
try 2 "g_type3.toml:2: grains[0].type" "explicit grain of type 3" run g_type3.toml
file g_key.toml "${grain}z_d = 1.0\n"
try 2 "g_key.toml:5: grains[0].z_d" "explicit grain with an unknown key" run g_key.toml
file g_table.toml '[grains]\ntype = 1\n'
try 2 "g_table.toml:1: grains" "[grains] as a table, not [[grains]]" run g_table.toml
file g_empty.toml 'grains = []\n'
try 2 "g_empty.toml:1: grains" "an empty grains array" run g_empty.toml
expect_files=any
file g_overlap.toml '[stop]\nt_max_s = 0.3\n[[grains]]\ntype = 1\nx_d = 0.0\ny_d = 0.0\n[[grains]]\ntype = 2\nx_d = 0.2\ny_d = 0.0\n'
try 0 "g_overlap.toml: [[grains]] overlap" "explicit grains overlapping (accepted: the solver pushes them apart)" run g_overlap.toml --out overlap_run
expect_files=same

heading "Time step and other values that would hang a run"
file dt_tiny.toml '[physics]\ndt_s = 1e-300\n'
try 2 "dt_tiny.toml:2: physics.dt_s" "dt 1e-300 (Box2D got a step of 0 and never ended)" run dt_tiny.toml
file dt_zero.toml '[physics]\ndt_s = 0.0\n'
try 2 "dt_zero.toml:2: physics.dt_s" "dt 0" run dt_zero.toml
file dt_small.toml '[physics]\ndt_s = 1e-7\n'
try 2 "dt_small.toml:2: physics.dt_s" "dt below the 1 µs bound" run dt_small.toml
try 2 "--set physics.dt_s" "--set dt 1e-300" run --set physics.dt_s=1e-300
file tmax_big.toml '[stop]\nt_max_s = 1e300\n'
try 2 "tmax_big.toml:2: stop.t_max_s" "t_max 1e300" run tmax_big.toml
file period_big.toml '[propulsion]\nperiod_steps = 99999999999\n'
try 2 "period_big.toml:2: propulsion.period_steps" "impulse period beyond its range" run period_big.toml

heading "--set overrides and flags"
try 2 "--set scene.n_grains: expected key=value" "--set without =" run --set scene.n_grains
try 2 "--set n_grains=10: key must be section.name" "--set with a key that is not section.name" run --set n_grains=10
try 2 "--set sceen.n_grains: sceen" "--set with an unknown section" run --set sceen.n_grains=10
try 2 "--set scene.n_grain: scene.n_grain" "--set with an unknown key" run --set scene.n_grain=10
try 2 "--set scene.n_grains: scene.n_grains" "--set with a value of the wrong type" run --set scene.n_grains=many
try 2 "--set physics.dt_s: physics.dt_s" "--set out of range" run --set physics.dt_s=-1
try 2 "--set scene=1: key must be section.name" "--set of a section" run --set scene=1
try 2 "--set stop.t_max_s: stop.t_max_s: the value holds a line break" "--set value with a newline and more TOML (was silently dropped)" run --set $'stop.t_max_s=1\nscene.n_grains=5'
try 2 "--set scene.mixture: scene.mixture: the value holds a line break" "--set value with a carriage return" run --set $'scene.mixture=DD\r'
try 2 "--seed: Value abc is not a seed" "--seed not a number" run --seed abc
try 2 "--seed: Value -1 is not a seed" "--seed negative" run --seed -1
try 2 "--seed: Value 99999999999999999999 is not a seed" "--seed beyond 64 bits (was blamed on --set scene.seed)" run --seed 99999999999999999999
try 2 "--seed: Value 4611686018427387905 is not a seed" "--seed just beyond 2^62" run --seed 4611686018427387905
try 2 "--seed: Value 1e3 is not a seed" "--seed in float notation" run --seed 1e3
try 2 "--frobnicate" "unknown flag" run --frobnicate
try 2 "--out: 1 required" "--out without a value" run --out
try 2 "--out: empty path" "--out '' (was found after the whole run)" run "${fast[@]}" --out ""
try 2 "b.toml" "two configs" run a.toml b.toml
try 2 "A subcommand is required" "no subcommand"
try 2 "unknown command 'simulate'" "unknown subcommand (was 'A subcommand is required')" simulate
try 2 "RUN_DIR is required" "gallery without a run (said 'runs is required')" gallery --out g.png
try 2 "STATE_OR_RUN is required" "analyse without an input" analyse
try 2 "--out .png: no file name before the extension .png" "render --out .png (said the name must end in .png)" render run1 --out .png
try 2 "unknown command 'Run'" "subcommand in the wrong case" Run
try 2 "unknown command 'runn'" "misspelt subcommand with arguments" runn --seed 3

heading "XYZ state files (magrains render STATE.xyz)"
props='Properties=id:I:1:species:S:1:pos:R:3:orientation:R:4:radius:R:1:shape:S:1:mu:R:1:cluster:I:1:degree:I:1:velo:R:3:omega:R:1:angle:R:1'
comment="Lattice=\"10 0 0 0 10 0 0 0 1\" Origin=\"-5 -5 -0.5\" $props pbc=\"F F F\" Time=0.5 step=500 arena_sides=40 arena_circumradius_d=5"
grain='0 type1 0.25 -1 0 0 0 0 1 0.5 disk 1 0 0 0 0 0 0 0'
# state FILE CULPRIT DESCRIPTION LINES...: writes a state file and tries to draw it.
state() {
  local f=$1 culprit=$2 what=$3; shift 3
  printf '%s\n' "$@" > "$f"
  try 2 "$culprit" "$what" render "$f" --out "${f%.xyz}.png"
}
: > empty.xyz
try 2 "empty.xyz: holds no state" "empty file" render empty.xyz --out empty.png
state count_word.xyz "count_word.xyz:1:" "count not a number" "ten" "$comment" "$grain"
state count_neg.xyz "count_neg.xyz:1:" "negative count" "-1" "$comment"
state count_big.xyz "count_big.xyz:3: file ends after 1 of 3 grains" "count larger than the grains given" "3" "$comment" "$grain"
state count_small.xyz "count_small.xyz:4:" "count smaller than the grains given" "1" "$comment" "$grain" "$grain"
state count_huge.xyz "count_huge.xyz:1: 6000 grains: at most 5000" "6000 grains (the bound of scene.n_grains)" "6000" "$comment" "$grain"
state count_64.xyz "count_64.xyz:1:" "count beyond 64 bits" "99999999999999999999" "$comment" "$grain"
state no_comment.xyz "no_comment.xyz:1: missing the comment line" "no comment line" "1"
state foreign.xyz "foreign.xyz:2: Properties= lacks shape:S:1" "foreign Properties= (another program's XYZ)" "1" "Properties=species:S:1:pos:R:3" "C 0 0 0"
state twice.xyz "twice.xyz:2: Properties= names column pos twice" "a column named twice (the last pos won silently)" "1" "Properties=species:S:1:pos:R:3:pos:R:3:shape:S:1:mu:R:1:angle:R:1 Time=0 step=0 arena_sides=40 arena_circumradius_d=5" "type1 0 0 0 1 1 0 disk 1 0"
state no_time.xyz "no_time.xyz:2: comment line lacks Time=" "comment line without Time=" "1" "${comment/Time=0.5 /}" "$grain"
state time_nan.xyz "time_nan.xyz:2: Time=nan" "Time=nan (was accepted)" "1" "${comment/Time=0.5/Time=nan}" "$grain"
state time_neg.xyz "time_neg.xyz:2: Time=-1" "negative Time (was accepted)" "1" "${comment/Time=0.5/Time=-1}" "$grain"
state time_inf.xyz "time_inf.xyz:2: Time=inf" "Time=inf" "1" "${comment/Time=0.5/Time=inf}" "$grain"
state time_word.xyz "time_word.xyz:2: Time=soon is not a number" "Time= a word" "1" "${comment/Time=0.5/Time=soon}" "$grain"
state step_neg.xyz "step_neg.xyz:2: step=-5" "negative step (was accepted)" "1" "${comment/step=500/step=-5}" "$grain"
state step_frac.xyz "step_frac.xyz:2: step=1.5" "fractional step" "1" "${comment/step=500/step=1.5}" "$grain"
state sides2.xyz "sides2.xyz:2: arena_sides=2" "arena with 2 sides" "1" "${comment/arena_sides=40/arena_sides=2}" "$grain"
state sides_huge.xyz "sides_huge.xyz:2: arena_sides=20000000" "arena_sides=20000000 (was bad_alloc)" "1" "${comment/arena_sides=40/arena_sides=20000000}" "$grain"
state sides_frac.xyz "sides_frac.xyz:2: arena_sides=40.5" "fractional arena_sides" "1" "${comment/arena_sides=40/arena_sides=40.5}" "$grain"
state radius_inf.xyz "radius_inf.xyz:2: arena_circumradius_d=inf" "arena_circumradius_d=inf (was accepted)" "1" "${comment/arena_circumradius_d=5/arena_circumradius_d=inf}" "$grain"
state radius_zero.xyz "radius_zero.xyz:2: arena_circumradius_d=0" "arena radius 0" "1" "${comment/arena_circumradius_d=5/arena_circumradius_d=0}" "$grain"
state radius_huge.xyz "radius_huge.xyz:2: arena_circumradius_d=1e9" "arena radius beyond scene.arena_diameter_d's bound" "1" "${comment/arena_circumradius_d=5/arena_circumradius_d=1e9}" "$grain"
state few_cols.xyz "few_cols.xyz:3: expected 19 columns, got 5" "grain line with too few columns" "1" "$comment" "0 type1 0.25 -1 0"
state extra_col.xyz "extra_col.xyz:3: expected 19 columns, got 20" "grain line with an extra column" "1" "$comment" "$grain 7"
state species.xyz "species.xyz:3: species" "species not type1/type2" "1" "$comment" "${grain/type1/type9}"
state shape.xyz "shape.xyz:3: shape" "unknown shape" "1" "$comment" "${grain/disk/star}"
state nan_word.xyz "nan_word.xyz:3: column 3" "position not a number" "1" "$comment" "${grain/0.25/abc}"
state pos_nan.xyz "pos_nan.xyz:3: column 3" "position nan" "1" "$comment" "${grain/0.25/nan}"
state junk.xyz "junk.xyz:3: column 3" "position with trailing junk" "1" "$comment" "${grain/0.25/0.25x}"
state x_huge.xyz "x_huge.xyz:3: column 3 (x, d)" "grain at x = 1e300 (was accepted)" "1" "$comment" "${grain/0.25/1e300}"
state y_huge.xyz "y_huge.xyz:3: column 4 (y, d)" "grain at y = -1e39 (finite double, infinite float)" "1" "$comment" "${grain/0.25 -1/0.25 -1e39}"
state mu_huge.xyz "mu_huge.xyz:3: column 12 (mu)" "dipole 1e39" "1" "$comment" "0 type1 0.25 -1 0 0 0 0 1 0.5 disk 1e39 0 0 0 0 0 0 0"
state velo_huge.xyz "velo_huge.xyz:3: column 15 (vx, d/s)" "velocity 1e39" "1" "$comment" "0 type1 0.25 -1 0 0 0 0 1 0.5 disk 1 0 0 1e39 0 0 0 0"
state omega_huge.xyz "omega_huge.xyz:3: column 18 (omega, rad/s)" "angular velocity 1e300" "1" "$comment" "0 type1 0.25 -1 0 0 0 0 1 0.5 disk 1 0 0 0 0 0 1e300 0"
state angle_huge.xyz "angle_huge.xyz:3: column 19 (angle, rad)" "angle 1e300" "1" "$comment" "0 type1 0.25 -1 0 0 0 0 1 0.5 disk 1 0 0 0 0 0 0 1e300"
state cluster_big.xyz "cluster_big.xyz:3: column 13 is not an integer" "cluster beyond int (was undefined behaviour)" "1" "$comment" "0 type1 0.25 -1 0 0 0 0 1 0.5 disk 1 1e300 0 0 0 0 0 0"
state degree_frac.xyz "degree_frac.xyz:3: column 14 is not an integer" "degree not an integer" "1" "$comment" "0 type1 0.25 -1 0 0 0 0 1 0.5 disk 1 0 2.5 0 0 0 0 0"
state long_word.xyz "long_word.xyz:3: species" "a 100 kB word: quoted short" "1" "$comment" "${grain/type1/$(head -c 100000 /dev/zero | tr '\0' 't')}"
printf '%s\n' 1 "$comment" "${grain/0.25 -1/4.9 4.9}" > outside.xyz
try 0 "outside.xyz:3: the grain at (4.9, 4.9) d lies outside the arena" "a grain beyond the wall of the file's own arena (was drawn and analysed silently; the authors' program lets grains escape, so read as given)" analyse outside.xyz
state no_props.xyz "no_props.xyz:2: the comment line has no Properties=" "no Properties= at all (was called an empty value)" "1" "${comment/$props /}" "$grain"
state denormal.xyz "denormal.xyz:3: column 3 is outside the range of a double" "a position of 1e-320 (finite: was called not finite)" "1" "$comment" "${grain/0.25/1e-320}"
try 2 "no_such_state.xyz: no such file" "missing state file" render no_such_state.xyz --out x.png
try 2 "/dev/zero: not a regular file" "a device as the state (no endless read)" analyse /dev/zero
try 2 "a_folder: not a finished run folder (no summary.json)" "folder that is not a run folder" render a_folder --out x.png
try 2 "count_big.xyz:3:" "analyse: a bad state names its line" analyse count_big.xyz
try 2 "time_nan.xyz:2: Time=nan" "analyse: Time=nan" analyse time_nan.xyz

heading "Run folders: changed as a whole, incomplete ones refused"
cp -r run1 half; rm half/summary.json
try 2 "half: not a finished run folder (no summary.json)" "render a folder without summary.json (a rerun stopped halfway)" render half --out x.png
cp -r run1 truncated; head -c 200 run1/summary.json > truncated/summary.json
try 2 "truncated: not a finished run folder (summary.json is truncated or not JSON)" "render a folder with a truncated summary.json" render truncated --out x.png
cp -r run1 mixed; sed 's/Time=[0-9.e+-]*/Time=0.25/' run1/final.xyz > mixed/final.xyz
try 2 "mixed: not a finished run folder (final.xyz does not match summary.json" "render a folder whose final.xyz is another run's" render mixed --out x.png
cp -r run1 mixed_cfg; printf '# edited\n' >> mixed_cfg/config.toml
try 2 "mixed_cfg: not a finished run folder (config.toml does not match summary.json" "render a folder whose config.toml changed" render mixed_cfg --out x.png
cp -r run1 nofinal; rm nofinal/final.xyz
try 2 "nofinal: not a finished run folder (no final.xyz" "render a folder without final.xyz" render nofinal --out x.png
cp -r run1 foreign_summary; printf '{"mixture": "DD"}\n' > foreign_summary/summary.json
try 2 "foreign_summary: not a finished run folder (summary.json lacks" "render a folder with a foreign summary.json" render foreign_summary --out x.png
try 2 "half: not a finished run folder" "render --time on an incomplete folder" render half --time 0 --out x.png
try 2 "half: not a finished run folder" "gallery of an incomplete folder" gallery half --out x.png
try 2 "truncated: not a finished run folder" "analyse an incomplete folder" analyse truncated

heading "Output paths (found before simulating)"
printf 'x\n' > plain_file
try 1 "cannot create folder plain_file/run" "--out below a regular file" run "${fast[@]}" --out plain_file/run
try 1 "cannot create folder plain_file: a file of that name is in the way" "--out naming a regular file" run "${fast[@]}" --out plain_file
try 1 "cannot create folder /proc/magrains-run" "--out on a pseudo file system (was found after the run)" run "${fast[@]}" --out /proc/magrains-run
try 1 "cannot create folder /proc/magrains-sweep" "sweep --out on a pseudo file system" sweep sw_ok.toml --out /proc/magrains-sweep
mkdir -p ro
if [ "$(id -u)" -eq 0 ]; then
  if mount -t tmpfs -o ro,size=64k tmpfs ro 2>/dev/null; then mounts+=("$tmp/ro"); fi
else
  chmod 0555 ro
fi
try 1 "ro" "read-only folder (read-only mount as root, chmod 0555 otherwise)" run "${fast[@]}" --out ro
try 1 "ro/run" "folder inside a read-only folder" run "${fast[@]}" --out ro/run
try 2 "--poster ro/p.png: folder ro is not writable" "movie --poster in a read-only folder (was found after the movie)" movie "${fast[@]}" --size 64x48 --out m.mp4 --poster ro/p.png
try 2 "--poster missing/p.png: folder missing does not exist" "movie --poster in a missing folder" movie "${fast[@]}" --size 64x48 --out m.mp4 --poster missing/p.png
try 2 "--out missing/m.mp4: folder missing does not exist" "movie --out in a missing folder" movie "${fast[@]}" --size 64x48 --out missing/m.mp4
try 2 "--out: empty path" "render --out ''" render run1 --out ""
mkdir -p full
if [ "$(id -u)" -eq 0 ] && mount -t tmpfs -o size=64k tmpfs full 2>/dev/null; then
  mounts+=("$tmp/full")
  try 1 "cannot write full/run/summary.json: No space left on device" "full disk (64 KiB tmpfs; summary.json does not fit)" run --set scene.n_grains=200 --set stop.t_max_s=0.3 --set propulsion.t_off_s=0.2 --out full/run
  rm -rf full/run
  try 1 "cannot write full/traj/trajectory.xyz: No space left on device" "full disk while streaming trajectory.xyz" run --set scene.n_grains=200 --set stop.t_max_s=0.3 --set propulsion.t_off_s=0.2 --set output.trajectory_every_steps=10 --out full/traj
  rm -rf full/traj
  # A rerun into a finished folder that fills the disk: the folder is then refused as a whole.
  "$bin" run "${fast[@]}" --out full/rerun 2>/dev/null
  expect_files=any
  try 1 "No space left on device" "rerun into a finished folder until the disk is full" run --set scene.n_grains=300 --set stop.t_max_s=0.3 --set propulsion.t_off_s=0.2 --out full/rerun
  expect_files=same follows=1
  try 2 "full/rerun: not a finished run folder" "render of that folder afterwards: refused, not a mix of two runs" render full/rerun --out x.png
fi

heading "Numeric flags: finite and in range"
try 2 "--hold: Value nan not a finite number" "movie --hold nan (passed a 0..60 check)" movie "${fast[@]}" --size 64x48 --hold nan
try 2 "--hold: Value inf not a finite number" "movie --hold inf" movie "${fast[@]}" --size 64x48 --hold inf
try 2 "--hold: Value -1 not a finite number" "movie --hold -1" movie "${fast[@]}" --size 64x48 --hold -1
try 2 "--fps: Value 0 not in range 1 to 240" "movie --fps 0" movie "${fast[@]}" --size 64x48 --fps 0
try 2 "--crf: Value 99 not in range 0 to 51" "movie --crf 99" movie "${fast[@]}" --size 64x48 --crf 99
try 2 "--every: Value 0 not in range" "movie --every 0" movie "${fast[@]}" --size 64x48 --every 0
try 2 "--bench-frames: Value 0 not in range" "render --bench-frames 0 (printed nonsense)" render --bench --bench-frames 0
try 2 "--bench-frames: Value -3 not in range" "render --bench-frames -3" render --bench --bench-frames -3
try 2 "--time: Value nan not a finite number" "render --time nan" render run1 --time nan --out x.png
try 2 "--time: Value -1 not a finite number" "render --time negative" render run1 --time -1 --out x.png
try 2 "--time: Value 1e400 not a finite number" "render --time 1e400 (was echoed as inf)" render run1 --time 1e400 --out x.png
try 2 "--frame -1: expected a frame index" "render --frame -1" render run1/final.xyz --frame -1 --out x.png
try 2 "--msaa 3: expected 1, 2, 4, 8 or 16" "render --msaa 3" render run1 --msaa 3 --out x.png
try 2 "--msaa 3: expected 1, 2, 4, 8 or 16" "render --bench --size --msaa 3 (one case alone)" render --bench --size 64x48 --msaa 3
try 2 "--size 16384x16384: canvas 16384x16384 with 4 samples per pixel: OpenGL cannot make its offscreen framebuffer" "render a config at 16384x16384: refused before simulating (was after, blamed on --out)" render "$repo/configs/quick.toml" --size 16384x16384 --out big.png
try 2 "--size '0x0'" "render --size 0x0" render run1 --size 0x0 --out x.png
try 2 "--size '100000x100000'" "render --size huge" render run1 --size 100000x100000 --out x.png
try 2 "--size 'nanxnan'" "render --size nanxnan" render run1 --size nanxnan --out x.png
try 2 "--columns: Value 0 not in range 1 to 12" "gallery --columns 0 (was clamped)" gallery run1 --columns 0 --out x.png
try 2 "--columns: Value 13 not in range 1 to 12" "gallery --columns 13" gallery run1 --columns 13 --out x.png
try 2 "--font-scale: Value nan not a finite number" "gallery --font-scale nan" gallery run1 --font-scale nan --out x.png
try 2 "--cell-px: Value 5 not in range 100 to 2000" "gallery --cell-px 5" gallery run1 --cell-px 5 --out x.png
try 2 "--dpi: Value 0 not a finite number in range 10 to 10000" "render --dpi 0" render run1 --dpi 0 --out x.png
try 2 "--dpi: Value nan not a finite number" "gallery --dpi nan" gallery run1 --dpi nan --out x.png
try 2 "--dpi: Value 1e6 not a finite number in range 10 to 10000" "panel --dpi 1e6" panel no_grid.toml --dpi 1e6
try 2 "--render-ms: Value nan not a finite number" "bench-video --render-ms nan" bench-video --quick --render-ms nan
try 2 "--seeds: Value 1 not in range 2 to 1000" "bench --seeds 1" bench --seeds 1
try 2 "--jobs: Value 0 not in range 1 to 256" "bench --jobs 0" bench --jobs 0
try 2 "--jobs: Value 0 not in range 1 to 1024" "check --jobs 0" check a_folder --jobs 0
try 2 "--jobs: Value 0 not in range 1 to 1024" "panel -j 0" panel no_grid.toml -j 0

heading "Other commands: render, gallery, movie"
try 2 "unknown colour mode 'rainbow'" "unknown colour mode" render run1 --color rainbow --out x.png
try 2 "--out x.jpg: the file name must end in .png, .svg or .pdf" "--out not a .png, .svg or .pdf" render run1 --out x.jpg
try 2 "--out plain_file/x.png: folder plain_file does not exist" "--out below a regular file" render run1 --out plain_file/x.png
try 2 "--out ro/x.png: folder ro is not writable" "--out in a read-only folder" render run1 --out ro/x.png
try 2 "unknown_key.toml:2: scene.n_grain" "config with an unknown key" render unknown_key.toml --out x.png
try 2 "run1: no trajectory.xyz" "--time in a run folder without trajectory.xyz" render run1 --time 1 --out x.png
try 2 "render: give --time or --frame, not both" "--time and --frame together" render run1 --time 1 --frame 0 --out x.png
try 2 "--frame 5: run1/final.xyz has 1 frame" "--frame beyond the last" render run1/final.xyz --frame 5 --out x.png
try 2 "--out x.jpg: the file name must end in .png, .svg or .pdf" "gallery: --out not a picture" gallery run1 --out x.jpg
try 2 "--size: At Most 1 required but received 2" "movie: --size twice" movie "${fast[@]}" --size 64x48 --size big
try 2 "unknown x264 preset 'warp'" "movie: unknown --preset" movie "${fast[@]}" --size 64x48 --preset warp
try 2 "--color 'degree' must be type or cluster" "movie: unknown --color" movie "${fast[@]}" --size 64x48 --color degree
try 2 "--out x.avi: the file name must end in .mp4" "movie: --out not an .mp4" movie "${fast[@]}" --size 64x48 --out x.avi
try 2 "--out ro/x.mp4: folder ro is not writable" "movie: --out in a read-only folder" movie "${fast[@]}" --size 64x48 --out ro/x.mp4
try 2 "syntax.toml:1:" "movie: config with a syntax error" movie syntax.toml
try 2 "no_such.xyz: cannot open state file" "movie: --from a missing trajectory" movie --from no_such.xyz --out x.mp4
try 2 "movie: --from films a saved trajectory" "movie: --from with a CONFIG" movie syntax.toml --from no_such.xyz --out x.mp4
try 2 "time_nan.xyz:2: Time=nan" "movie: --from a trajectory with a bad header" movie --from time_nan.xyz --out x.mp4

heading "Sweeps"
file sw_nosweep.toml '[scene]\nn_grains = 20\n'
try 2 "sw_nosweep.toml: sweep: missing [sweep] table" "sweep file without [sweep]" sweep sw_nosweep.toml --dry-run
file sw_key.toml '[sweep]\nmixtures = ["DD"]\n'
try 2 "sw_key.toml:2: sweep.mixtures: unknown key" "unknown sweep key" sweep sw_key.toml --dry-run
file sw_mix.toml '[sweep]\nmixture = ["DD", "XX"]\n'
try 2 "sw_mix.toml:2: sweep.mixture: must be one of" "unknown mixture on an axis" sweep sw_mix.toml --dry-run
file sw_mixnum.toml '[sweep]\nmixture = [1]\n'
try 2 "sw_mixnum.toml:2: sweep.mixture: must be one of" "a number as a mixture" sweep sw_mixnum.toml --dry-run
file sw_empty.toml '[sweep]\ndipole_ratio = []\n'
try 2 "sw_empty.toml:2: sweep.dipole_ratio: empty axis" "empty axis" sweep sw_empty.toml --dry-run
file sw_dup.toml '[sweep]\ndipole_ratio = [1, 1]\n'
try 2 "sw_dup.toml:2: sweep.dipole_ratio: value 1 listed twice" "value listed twice" sweep sw_dup.toml --dry-run
file sw_same.toml '[sweep]\nmixture = ["DD"]\ndipole_ratio = [1, 1.0]\nmix_ratio = [1.0]\nseeds = 2\n'
try 2 "sw_same.toml:3: sweep.dipole_ratio: values 1 and 1.0 give the same scene" "[1, 1.0]: one scene twice (was one folder counted as n = 2)" sweep sw_same.toml --dry-run
file sw_same2.toml '[sweep]\nmixture = ["DD"]\ndipole_ratio = [1]\nmix_ratio = [1, 1.0, 1e0]\nseeds = 1\n'
try 2 "sw_same2.toml:4: sweep.mix_ratio: value 1 listed twice" "[1, 1.0, 1e0] on mix_ratio (1.0 and 1e0 are one TOML value)" sweep sw_same2.toml --dry-run
file sw_same3.toml '[sweep]\nmixture = ["DD"]\ndipole_ratio = [1]\nmix_ratio = [1.0]\nseeds = 1\n"physics.grain_friction" = [0.5, 5e-1]\n'
try 2 "sw_same3.toml:6: physics.grain_friction: value 0.5 listed twice" "an extra axis [0.5, 5e-1]" sweep sw_same3.toml --dry-run
file sw_seeds.toml '[sweep]\nseeds = 0\n'
try 2 "sw_seeds.toml:2: sweep.seeds" "no seeds" sweep sw_seeds.toml --dry-run
file sw_seeds_max.toml '[sweep]\nseeds = 1000000\n'
try 2 "sw_seeds_max.toml: sweep: 60000000 runs" "seeds = 1000000 on the 60 default points (was bad_alloc)" sweep sw_seeds_max.toml --dry-run
file sw_seeds_over.toml '[sweep]\nseeds = 1000001\n'
try 2 "sw_seeds_over.toml:2: sweep.seeds" "seeds above the documented 1000000" sweep sw_seeds_over.toml --dry-run
file sw_seed_dup.toml '[sweep]\nseeds = [1, 2, 1]\n'
try 2 "sw_seed_dup.toml:2: sweep.seeds: seed 1 listed twice" "a seed listed twice" sweep sw_seed_dup.toml --dry-run
file sw_seed_neg.toml '[sweep]\nseeds = [-1]\n'
try 2 "sw_seed_neg.toml:2: sweep.seeds" "a negative seed" sweep sw_seed_neg.toml --dry-run
file sw_range.toml '[sweep]\nmixture = ["DD"]\ndipole_ratio = [1, 500]\nmix_ratio = [1.0]\nseeds = 1\n'
try 2 "sw_range.toml:3: scene.dipole_ratio" "axis value out of range" sweep sw_range.toml --dry-run
file sw_inline.toml '[sweep]\nmixture = ["DD"]\n[physics]\ndt_s = 1e-300\n'
try 2 "sw_inline.toml:4: physics.dt_s" "inline scene key out of range" sweep sw_inline.toml --dry-run
file sw_extra.toml '[sweep]\n"physics.dt" = [0.001]\n'
try 2 "sw_extra.toml:2: physics.dt: unknown key" "extra axis with an unknown key" sweep sw_extra.toml --dry-run
file sw_extra_range.toml '[sweep]\nmixture = ["DD"]\n"physics.grain_friction" = [0.5, 50.0]\n'
try 2 "sw_extra_range.toml:3: physics.grain_friction" "extra axis value out of range" sweep sw_extra_range.toml --dry-run
file sw_seedaxis.toml '[sweep]\n"scene.seed" = [1, 2]\n'
try 2 "sw_seedaxis.toml:2: scene.seed: give seeds as sweep.seeds" "scene.seed as an axis" sweep sw_seedaxis.toml --dry-run
file sw_grains.toml '[sweep]\nmixture = ["DD"]\n[[grains]]\ntype = 1\n'
try 2 "sw_grains.toml:3: grains" "[[grains]] in a sweep file" sweep sw_grains.toml --dry-run
file sw_base.toml '[sweep]\nbase = "missing.toml"\n'
try 2 "sw_base.toml:2: sweep.base: base config missing.toml: cannot open config file" "missing base config" sweep sw_base.toml --dry-run
file sw_base_dir.toml '[sweep]\nbase = "."\n'
try 2 "sw_base_dir.toml:2: sweep.base: base config .: is a folder" "base = \".\" (was read as empty: the default scene ran)" sweep sw_base_dir.toml --dry-run
file sw_base_dev.toml '[sweep]\nbase = "/dev/zero"\n'
try 2 "sw_base_dev.toml:2: sweep.base: base config /dev/zero: not a regular file" "base = /dev/zero" sweep sw_base_dev.toml --dry-run
file sw_base_bad.toml '[sweep]\nbase = "unknown_key.toml"\nmixture = ["DD"]\n'
try 2 "unknown_key.toml:2: scene.n_grain" "base config with an unknown key" sweep sw_base_bad.toml --dry-run
file sw_nl.toml '[sweep]\nmixture = ["DD", "\\n"]\n'
try 2 'sw_nl.toml:2: sweep.mixture: string "\n" holds a control character' "string holding a newline" sweep sw_nl.toml --dry-run
file sw_esc.toml '[sweep]\nmixture = ["DD"]\n"physics.base_friction" = ["seed\\u001b[31m"]\n'
try 2 "sw_esc.toml:3: physics.base_friction" "string holding an escape sequence" sweep sw_esc.toml --dry-run
file sw_syntax.toml '[sweep]\nmixture = n\n'
try 2 "sw_syntax.toml:2:" "syntax error quoting a newline" sweep sw_syntax.toml --dry-run
file sw_dense.toml '[sweep]\nmixture = ["DD"]\ndipole_ratio = [1]\nmix_ratio = [1.0]\nseeds = 1\n"scene.n_grains" = [300, 3000]\n'
try 2 "sw_dense.toml: point DD_mu1_phi1_n_grains-3000_seed01: scene.n_grains: cannot place 3000 grains" "a point that cannot be placed (passed --dry-run, stopped the sweep halfway)" sweep sw_dense.toml --dry-run
{ printf '[sweep]\nmixture = ["DD"]\ndipole_ratio = [1]\nmix_ratio = [1.0]\nseeds = 1\n'
  for k in grain_friction wall_friction grain_restitution wall_restitution restitution_threshold_mps base_friction_coefficient \
           magnetic_prefactor gravity_mps2 velocity_iterations position_iterations; do
    printf '"physics.%s" = [0.123456, 0.234567]\n' "$k"
  done
  printf '"propulsion.impulse_force_fw" = [1.23456, 2.34567]\n"propulsion.lab_direction_rad" = [0.123456, 0.234567]\n'
} > sw_long.toml
sed -i 's/"physics.velocity_iterations" = .*/"physics.velocity_iterations" = [11, 12]/; s/"physics.position_iterations" = .*/"physics.position_iterations" = [11, 12]/' sw_long.toml
try 2 "sw_long.toml: sweep: the run folder name" "a run folder name over 255 bytes (passed --dry-run, stopped the sweep)" sweep sw_long.toml --dry-run
try 2 "--shard 3/2: I must be between 1 and N = 2" "--shard 3/2" sweep sw_ok.toml --shard 3/2 --dry-run
try 2 "--shard x: expected I/N" "--shard x" sweep sw_ok.toml --shard x --dry-run
try 2 "--shard 0/0: N must be at least 1" "--shard 0/0" sweep sw_ok.toml --shard 0/0 --dry-run
try 2 "--shard 1/99999999999: expected I/N" "--shard beyond int" sweep sw_ok.toml --shard 1/99999999999 --dry-run
try 2 "--jobs: Value 0 not in range 1 to 1024" "--jobs 0" sweep sw_ok.toml --jobs 0 --dry-run
try 2 "no_such_sweep.toml: cannot open sweep file" "missing sweep file" sweep no_such_sweep.toml
try 2 "a_folder: is a folder, not a sweep file" "a folder as the sweep file" sweep a_folder
try 2 "/dev/zero: not a regular file" "/dev/zero as the sweep file" sweep /dev/zero

heading "collect and plot (aggregate.csv from elsewhere: no injection)"
try 2 "no_such_folder: not a folder" "collect: missing folder" collect no_such_folder
try 2 "a_folder: no finished sweep runs found" "collect: folder without runs" collect a_folder
try 2 "no_such.csv: cannot open table" "plot: missing aggregate.csv" plot no_such.csv
printf 'a,b\n1,2\n' > bad_aggregate.csv
try 2 "bad_aggregate.csv: missing column mixture" "plot: a CSV that is not an aggregate" plot bad_aggregate.csv --out fig.png
try 2 "--out fig.jpg: the file name must end in .png, .pdf or .svg" "plot: --out not a .png, .pdf or .svg" plot bad_aggregate.csv --out fig.jpg
try 2 "--spread: wide not in {band,bars,none}" "plot: --spread wide" plot bad_aggregate.csv --spread wide
try 2 "--band: wide not in {sd,se}" "plot: --band wide" plot bad_aggregate.csv --band wide
try 2 "--ymax: Value 0 not a finite number in range 0.5 to 100" "plot: --ymax 0" plot bad_aggregate.csv --ymax 0
try 2 "plot: give an aggregate.csv, series_aggregate.csv or series.csv" "plot: no table named" plot
printf 'point,mixture,dipole_ratio,mix_ratio,point_hash,n,k1_mean,k1_sd,k1_se\na,DD,1,0.053,h1,1,nan,nan,nan\n' > nan_mean.csv
try 2 "nan_mean.csv:2: k1_mean: not a finite number (nan)" "plot: a mean of nan (was drawn as a gap)" plot nan_mean.csv --out fig.png
try 2 "--width 12: give the unit" "plot: --width without a unit" plot bad_aggregate.csv --width 12 --out fig.png
try 2 "--width wide: expected column, page or a width" "plot: --width not a width" plot bad_aggregate.csv --width wide --out fig.png
try 2 "--width 0.5cm: must be between 1 and 50 cm" "plot: --width below 1 cm" plot bad_aggregate.csv --width 0.5cm --out fig.png
try 2 "--style-sheet sheet.jpg: the file name must end in .png, .pdf or .svg" "plot: --style-sheet not a .png, .pdf or .svg" plot --style-sheet sheet.jpg
try 2 "--style-sheet: draws the style sheet alone; give no bad_aggregate.csv" "plot: --style-sheet with a table" plot bad_aggregate.csv --style-sheet sheet.png
try 2 "--heading: holds a control character" "plot: --heading with a newline (would end the gnuplot command)" plot bad_aggregate.csv --heading "$(printf 'one\nset output')"
printf 'point,mixture,dipole_ratio,mix_ratio,n\n"p","DD\nset output '"'"'|touch injected'"'"'",1,1,1\n' > inject.csv
try 2 "inject.csv:2: a cell holds a control character" "plot: a quoted cell with a newline and gnuplot commands (ran shell commands)" plot inject.csv --out fig.png
printf 'point,mixture,dipole_ratio,mix_ratio,n\np,DD\x1b[2J,1,1,1\n' > escape.csv
try 2 "escape.csv:2: a cell holds a control character" "plot: a cell with a terminal escape" plot escape.csv --out fig.png
printf 't_s,k\n0,"1\n!touch injected"\n' > series_inject.csv
try 2 "series_inject.csv:2: a cell holds a control character" "plot: series.csv with a newline in a cell" plot series_inject.csv --out s.png
printf 'point,t_s,n\np,0,1\n' > bad_series_aggregate.csv
try 2 "bad_series_aggregate.csv: missing column point_hash" "plot: series_aggregate.csv lacking columns" plot bad_series_aggregate.csv --out s.png
{ printf 'point,mixture,dipole_ratio,mix_ratio,point_hash,t_s,n,n_running'
  for m in kinetic_energy_J k1_mean k_mean clusters monomers largest_cluster monomer_fraction; do printf ',%s_mean,%s_sd,%s_se' $m $m $m; done
  printf '\np,DD,5,1,h,zero,2,2'; for k in $(seq 21); do printf ',1'; done; printf '\n'; } > text_series_aggregate.csv
try 2 "text_series_aggregate.csv:2: t_s: not a number (zero)" "plot: series_aggregate.csv with a word for a time" plot text_series_aggregate.csv --out s.png
printf 'point,mixture\n"a,b\n' > unclosed.csv
try 2 "unclosed.csv:" "plot: an unclosed quote" plot unclosed.csv --out fig.png
try 2 "/dev/zero: not a regular file" "plot: /dev/zero as the table" plot /dev/zero --out fig.png

heading "check"
try 2 "no_such_folder: not a folder of scene configs" "check: missing folder" check no_such_folder
try 2 "a_folder: no scene config" "check: folder without scenes" check a_folder
mkdir -p ck_key ck_range ck_syntax ck_scene
printf '[stop]\nt_max_s = 0.3\n' > ck_key/a.toml; cp ck_key/a.toml ck_range/a.toml; cp ck_key/a.toml ck_syntax/a.toml
file ck_key/check.toml 'yiq = 0.1\n'
try 2 "ck_key/check.toml:1: yiq: unknown key" "check.toml: unknown key" check ck_key
file ck_range/check.toml 'max_diff_fraction = 2.0\n'
try 2 "ck_range/check.toml:1: max_diff_fraction" "check.toml: value out of range" check ck_range
file ck_syntax/check.toml 'k1_abs = \n'
try 2 "ck_syntax/check.toml:1:" "check.toml: syntax error" check ck_syntax
file ck_scene/a.toml '[physics]\ndt_s = 1e-300\n'
try 2 "ck_scene/a.toml:2: physics.dt_s" "check: a scene with a bad value" check ck_scene

heading "panel grids"
rows='rows = { key = "scene.mixture", values = ["DD"] }\n'
grid="${rows}"'columns = { key = "scene.mix_ratio", values = [1.0] }\nruns = "panel_runs"\n'
file p_key.toml "${grid}colour = \"type\"\n"
try 2 "p_key.toml:4: colour: unknown key" "panel: unknown key" panel p_key.toml --out p.png
file p_axis_key.toml "${rows}"'columns = { key = "propulsion.perod_steps", values = [5] }\n'
try 2 "p_axis_key.toml:2: columns: propulsion.perod_steps: unknown key" "panel: an axis of an unknown scene key" panel p_axis_key.toml --out p.png
file p_fix_key.toml "${grid}"'fix = { "physic.dt_s" = 0.002 }\n'
try 2 "p_fix_key.toml:4: fix: physic: unknown section" "panel: a fixed key of an unknown section" panel p_fix_key.toml --out p.png
file p_empty.toml "${rows}"'columns = { key = "scene.dipole_ratio", values = [] }\n'
try 2 "p_empty.toml:2: columns: scene.dipole_ratio: empty axis" "panel: empty axis" panel p_empty.toml --out p.png
file p_novalues.toml "${rows}"'columns = { key = "scene.dipole_ratio" }\n'
try 2 "p_novalues.toml:2: columns: scene.dipole_ratio: values: missing" "panel: an axis without values" panel p_novalues.toml --out p.png
file p_type.toml "${rows}"'columns = { key = "propulsion.period_steps", values = [5, 2.5] }\n'
try 2 "p_type.toml:2: columns: propulsion.period_steps: must be an integer (got 2.5)" "panel: a value of the wrong type for its key" panel p_type.toml --out p.png
file p_type_str.toml "${rows}"'columns = { key = "physics.base_friction", values = ["coulomb", 1] }\n'
try 2 "p_type_str.toml:2: columns: physics.base_friction: must be one of" "panel: a number for a string key" panel p_type_str.toml --out p.png
file p_twice.toml "${rows}"'columns = { key = "scene.mixture", values = ["TT"] }\n'
try 2 "p_twice.toml:2: columns: scene.mixture: already on the rows" "panel: a key on two axes" panel p_twice.toml --out p.png
file p_fix_twice.toml "${grid}"'fix = { "scene.mix_ratio" = 0.5 }\n'
try 2 "p_fix_twice.toml:4: fix: scene.mix_ratio: already on the columns" "panel: an axis key fixed too" panel p_fix_twice.toml --out p.png
file p_pages.toml "${grid}"'pages = { key = "scene.mix_ratio", values = [0.5, 2] }\n'
try 2 "p_pages.toml:4: pages: scene.mix_ratio: already on the columns" "panel: the pages' key on the columns" panel p_pages.toml --out p.png
file p_dup.toml "${rows}"'columns = { key = "scene.dipole_ratio", values = [1, 1] }\n'
try 2 "p_dup.toml:2: columns: scene.dipole_ratio: value 1 listed twice" "panel: a value listed twice" panel p_dup.toml --out p.png
file p_axis_form.toml "${rows}"'columns = [1, 2]\n'
try 2 "p_axis_form.toml:2: columns: must be a table" "panel: an axis that is a bare list" panel p_axis_form.toml --out p.png
file p_axis_extra.toml "${rows}"'columns = { key = "scene.dipole_ratio", values = [1], label = "x" }\n'
try 2 "p_axis_extra.toml:2: columns.label: unknown key" "panel: an unknown key in an axis" panel p_axis_extra.toml --out p.png
file p_seedkey.toml "${rows}"'columns = { key = "scene.seed", values = [1, 2] }\n'
try 2 "p_seedkey.toml:2: columns: scene.seed: give the seed as seed" "panel: seeds as an axis" panel p_seedkey.toml --out p.png
file p_nosection.toml "${rows}"'columns = { key = "n_grains", values = [10] }\n'
try 2 "p_nosection.toml:2: columns: key n_grains must be a scene key section.name" "panel: an axis key without a section" panel p_nosection.toml --out p.png
file p_mix.toml 'rows = { key = "scene.mixture", values = ["XX"] }\ncolumns = { key = "scene.mix_ratio", values = [1.0] }\n'
try 2 "p_mix.toml:1: rows: scene.mixture: must be one of" "panel: unknown mixture (names the grid line)" panel p_mix.toml --out p.png
file p_ratio.toml "${rows}"'columns = { key = "scene.mix_ratio", values = [0] }\n'
try 2 "p_ratio.toml:2: columns: scene.mix_ratio" "panel: mix ratio 0" panel p_ratio.toml --out p.png
file p_ratio_nan.toml "${rows}"'columns = { key = "scene.mix_ratio", values = [nan] }\n'
try 2 "p_ratio_nan.toml:2: columns: scene.mix_ratio: must be finite" "panel: mix ratio nan" panel p_ratio_nan.toml --out p.png
file p_mu.toml "${grid}"'fix = { "scene.dipole_ratio" = 500 }\n'
try 2 "p_mu.toml:4: fix: scene.dipole_ratio" "panel: dipole ratio out of range (names the grid line)" panel p_mu.toml --out p.png
file p_fix_list.toml "${grid}"'fix = { "scene.dipole_ratio" = [1, 5] }\n'
try 2 "p_fix_list.toml:4: fix: scene.dipole_ratio: a fixed key takes one value" "panel: a list as a fixed value" panel p_fix_list.toml --out p.png
file p_set.toml "${grid}"'fix = { "physics.dt_s" = 1e-300 }\n'
try 2 "p_set.toml:4: fix: physics.dt_s" "panel: a bad fixed value names the grid line (was a --set never typed)" panel p_set.toml --out p.png
file p_legacy.toml 'mixtures = ["DD"]\nmix_ratios = [1.0]\n'
try 2 "p_legacy.toml:2: mix_ratios: the grid format changed" "panel: a grid file of the old format" panel p_legacy.toml --out p.png
file p_font.toml "${grid}font_scale = 9\n"
try 2 "p_font.toml:4: font_scale" "panel: font_scale 9" panel p_font.toml --out p.png
file p_cell.toml "${grid}cell_px = 5\n"
try 2 "p_cell.toml:4: cell_px" "panel: cell_px 5" panel p_cell.toml --out p.png
file p_huge.toml 'rows = { key = "scene.dipole_ratio", values = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10] }\ncolumns = { key = "scene.mix_ratio", values = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0] }\nseed = 1\ncell_px = 2000\n'
try 2 "p_huge.toml: cell_px 2000 and 100 cells: canvas 20800x20501 exceeds the GL limit" "panel: a canvas too large for GL, found before any cell is simulated (was after 170 cells, blamed on --out)" panel p_huge.toml --out p.png
file p_dpi.toml "${grid}dpi = 0\n"
try 2 "p_dpi.toml:4: dpi: must be >= 10 and <= 10000" "panel: dpi 0" panel p_dpi.toml --out p.png
file p_seed.toml "${grid}seed = -1\n"
try 2 "p_seed.toml:4: seed" "panel: negative seed" panel p_seed.toml --out p.png
file p_rep.toml "${grid}seed = \"representative\"\n"
try 2 "p_rep.toml:4: seed: \"representative\" needs seeds" "panel: representative without seeds" panel p_rep.toml --out p.png
file p_color.toml "${grid}color = \"rainbow\"\n"
try 2 "p_color.toml: color:" "panel: unknown colour" panel p_color.toml --out p.png
file p_base.toml "${grid}base_config = \"missing.toml\"\n"
try 2 "missing.toml: cannot open config file" "panel: missing base config" panel p_base.toml --out p.png
file p_norows.toml 'columns = { key = "scene.mix_ratio", values = [1.0] }\n'
try 2 "p_norows.toml: rows: missing" "panel: no rows" panel p_norows.toml --out p.png
file p_ok.toml "${grid}"
try 2 "--out p.jpg: the file name must end in .png, .svg or .pdf" "panel: --out not a picture" panel p_ok.toml --out p.jpg
try 2 "--seed most: expected an integer >= 0 or \"representative\"" "panel: --seed neither a number nor representative" panel p_ok.toml --seed most --out p.png
try 2 "--rows, --cols and --pages go with --from-sweep" "panel: --rows with a grid file" panel p_ok.toml --rows scene.mixture --out p.png
try 2 "no_grid.toml: cannot open panel grid file" "panel: missing grid file" panel no_grid.toml --out p.png
try 2 "/dev/zero: not a regular file" "panel: /dev/zero as the grid" panel /dev/zero --out p.png
try 2 "panel: give GRID.toml or --from-sweep SWEEP.toml" "panel: neither a grid nor a sweep" panel --out p.png
printf '[sweep]\nmixture = ["DD"]\ndipole_ratio = [1, 3]\nmix_ratio = [0.053, 1.0]\nseeds = 2\n' > p_sweep.toml
try 2 "--rows scene.n_grains: not an axis of p_sweep.toml" "panel --from-sweep: --rows not an axis of the sweep" panel --from-sweep p_sweep.toml --rows scene.n_grains --cols dipole_ratio --out p.png
try 2 "p_sweep.toml:4: scene.mix_ratio: the sweep has 2 values" "panel --from-sweep: an axis of the sweep left unplaced" panel --from-sweep p_sweep.toml --rows mixture --cols dipole_ratio --out p.png
try 2 "--cols scene.dipole_ratio: already given with --rows" "panel --from-sweep: one key on rows and columns" panel --from-sweep p_sweep.toml --rows dipole_ratio --cols scene.dipole_ratio --fix mix_ratio=1 --out p.png
try 2 "--fix scene.mix_ratio: scene.mix_ratio" "panel --from-sweep: a fixed value its key refuses" panel --from-sweep p_sweep.toml --rows mixture --cols dipole_ratio --fix mix_ratio=-1 --out p.png
try 2 "--fix mix_ratio: expected KEY=VALUE" "panel --from-sweep: --fix without a value" panel --from-sweep p_sweep.toml --rows mixture --cols dipole_ratio --fix mix_ratio --out p.png
try 2 "--from-sweep: give --rows KEY and --cols KEY" "panel --from-sweep without --cols" panel --from-sweep p_sweep.toml --rows mixture --out p.png
try 2 "no_sweep.toml: cannot open sweep file" "panel --from-sweep: missing sweep file" panel --from-sweep no_sweep.toml --rows mixture --cols dipole_ratio --out p.png

# The hostile pass: planted symlinks, FIFOs, deep keys, injection, other scenes.
printf '[sweep]\nmixture = ["DD"]\ndipole_ratio = [1]\nmix_ratio = [1.0]\nseeds = 1\n[scene]\nn_grains = 20\n[stop]\nt_max_s = 0.3\n[propulsion]\nt_off_s = 0.2\n' > sw_fast.toml
point=DD_mu1_phi1_seed01  # the one folder of sw_fast.toml
"$bin" sweep sw_fast.toml --out sw_done 2>/dev/null
printf 'precious\n' > victim.txt
mkdir -p decoy
# plant [-t] DIR NAME...: DIR made; a symlink to victim.txt at each DIR/NAME (not with -t:
# where the file must not be there before); and, for the next 300 process ids P, dangling
# symlinks DIR/.NAME.tmp.P and DIR/.probe.tmp.P into decoy/: the names every writer opened,
# following links, before temporary names became random. A write through any of them creates
# a file in decoy/ or changes victim.txt. One ln for all, so that planting uses up no process
# ids.
plant() {
  local at_names=1 dir n p i links=()
  [ "$1" = -t ] && { at_names=0; shift; }
  dir=$1; shift
  mkdir -p "$dir"
  p=$(sh -c 'echo $$')
  for n in "$@" probe; do for ((i = p; i < p + 300; i++)); do links+=("$tmp/decoy/.$n.tmp.$i"); done; done
  ln -s "${links[@]}" "$dir/"
  if [ "$at_names" -eq 1 ]; then for n in "$@"; do ln -s "$tmp/victim.txt" "$dir/$n"; done; fi
}
# untouched DIR NAME...: nothing was written through a planted link (decoy/ empty, victim.txt
# as it was) and each DIR/NAME is now a regular file, not the link.
untouched() {
  local dir=$1 n; shift
  [ -z "$(ls -A decoy)" ] && [ "$(cat victim.txt)" = precious ] || return 1
  for n in "$@"; do [ -f "$dir/$n" ] && [ ! -L "$dir/$n" ] || return 1; done
}

heading "Planted symlinks: no write through them (temporary names random, created exclusively)"
plant s_png x.png
holds 0 'untouched s_png x.png' "render PNG: symlinks at the output and at its old temporary names .x.png.tmp.PID" render run1 --out s_png/x.png
plant s_svg x.svg
holds 0 'untouched s_svg x.svg' "render SVG into a folder of planted symlinks" render run1 --out s_svg/x.svg
plant s_pdf x.pdf
holds 0 'untouched s_pdf x.pdf' "render PDF (Cairo opens the temporary path itself)" render run1 --out s_pdf/x.pdf
plant s_mov m.mp4 p.png
holds 0 'untouched s_mov m.mp4 p.png' "movie and its poster (libavformat opens the temporary path itself)" movie "${fast[@]}" --size 64x48 --out s_mov/m.mp4 --poster s_mov/p.png
plant s_run config.toml final.xyz summary.json trajectory.xyz series.csv
holds 0 'untouched s_run config.toml final.xyz summary.json trajectory.xyz' "run: config.toml, trajectory.xyz and the rest of the run folder" run "${fast[@]}" --set output.trajectory_every_steps=10 --out s_run
plant s_col results.csv aggregate.csv cluster_sizes.csv series_aggregate.csv
holds 0 'untouched s_col results.csv aggregate.csv cluster_sizes.csv series_aggregate.csv' "collect: the four tables" collect sw_done --out s_col
if command -v gnuplot >/dev/null; then
  plant s_plot f.png f.dat f.png.gp
  holds 0 'untouched s_plot f.png f.dat f.png.gp' "plot: the figure, its data and script (gnuplot writes the temporary path)" plot sw_done/aggregate.csv --out s_plot/f.png
fi
mkdir -p ck_sym; printf '[scene]\nn_grains = 20\n[stop]\nt_max_s = 0.3\n[propulsion]\nt_off_s = 0.2\n' > ck_sym/a.toml
plant ck_sym/check-out report.html
plant -t ck_sym a.golden.png a.golden.json
holds 0 'untouched ck_sym/check-out report.html && untouched ck_sym a.golden.png a.golden.json' "check --update: the report and the goldens" check ck_sym --update
plant s_bench
links=()
p=$(sh -c 'echo $$')
for ((i = p; i < p + 300; i++)); do
  links+=("$tmp/decoy/.magrains_bench_${i}_encode.mp4.tmp.$i" "$tmp/decoy/.magrains_bench_${i}_pipeline.mp4.tmp.$i")
done
ln -s "${links[@]}" s_bench/
TMPDIR=$tmp/s_bench
export TMPDIR
holds 0 'untouched s_bench && [ -z "$(find s_bench -type f)" ]' "bench-video with TMPDIR full of planted symlinks (its movies in TMPDIR)" bench-video --quick --frames 10
unset TMPDIR
plant s_dry
holds 0 'untouched s_dry && [ -z "$(find s_dry -type f)" ]' "sweep --dry-run: the writability probe .probe.tmp.PID (truncated the link's target)" sweep sw_fast.toml --out s_dry --dry-run
mkdir -p sw_link other_folder; printf 'kept\n' > other_folder/summary.json; ln -s ../other_folder "sw_link/$point"
try 1 "sw_link/$point: is a symlink, not a run folder of its own" "sweep: a run folder that is a symlink to another folder (had that folder's files replaced)" sweep sw_fast.toml --out sw_link

heading "FIFOs and devices where a file is expected: refused at once, never waited on"
cp -r run1 f_sum; rm f_sum/summary.json; mkfifo f_sum/summary.json
try 2 "f_sum: not a finished run folder (summary.json is not a regular file)" "render: summary.json a FIFO (hung)" render f_sum --out x.png
try 2 "f_sum: not a finished run folder (summary.json is not a regular file)" "analyse: summary.json a FIFO (hung)" analyse f_sum
try 2 "f_sum: not a finished run folder (summary.json is not a regular file)" "render --time: summary.json a FIFO" render f_sum --time 0 --out x.png
cp -r run1 f_cfg; rm f_cfg/config.toml; mkfifo f_cfg/config.toml
try 2 "f_cfg: not a finished run folder (config.toml is not a regular file)" "render: config.toml a FIFO (hung)" render f_cfg --out x.png
cp -r run1 f_xyz; rm f_xyz/final.xyz; mkfifo f_xyz/final.xyz
try 2 "f_xyz: not a finished run folder (final.xyz is not a regular file" "render: final.xyz a FIFO" render f_xyz --out x.png
cp -r run1 f_zero; rm f_zero/summary.json; ln -s /dev/zero f_zero/summary.json
try 2 "f_zero: not a finished run folder (summary.json is not a regular file)" "analyse: summary.json is /dev/zero (read until memory ran out)" analyse f_zero
cp -r run1 f_big; truncate -s 17M f_big/summary.json
try 2 "f_big: not a finished run folder (summary.json is larger than 16 MiB)" "analyse: a 17 MB summary.json (size cap)" analyse f_big
cp -r sw_done sw_hfifo; rm "sw_hfifo/$point/config.hash"; mkfifo "sw_hfifo/$point/config.hash"
try 2 "sw_hfifo: no finished sweep runs found" "collect: config.hash a FIFO (hung)" collect sw_hfifo
cp -r sw_done sw_sfifo; rm "sw_sfifo/$point/summary.json"; mkfifo "sw_sfifo/$point/summary.json"
holds 0 "[ -f sw_sfifo/$point/summary.json ] && [ ! -p sw_sfifo/$point/summary.json ]" "sweep resume: summary.json a FIFO (hung, and ignored SIGTERM): the run is redone" sweep sw_fast.toml --out sw_sfifo
mkdir -p p_fifo_runs/old; mkfifo p_fifo_runs/old/config.toml
printf 'rows = { key = "scene.mixture", values = ["DD"] }\ncolumns = { key = "scene.mix_ratio", values = [1.0] }\nruns = "p_fifo_runs"\nreuse = ["p_fifo_runs"]\nfix = { "scene.n_grains" = 20, "stop.t_max_s" = 0.3, "propulsion.t_off_s" = 0.2 }\n' > p_fifo.toml
holds 0 '[ -f p_fifo.png ] && [ -p p_fifo_runs/old/config.toml ]' "panel --reuse: a FIFO config.toml among the runs searched (hung)" panel p_fifo.toml --out p_fifo.png
mkdir -p ck_fifo; cp ck_sym/a.toml ck_fifo/; "$bin" check ck_fifo --update >/dev/null 2>&1
rm ck_fifo/a.golden.png; mkfifo ck_fifo/a.golden.png
holds 2 'grep -q "ck_fifo/a.golden.png: not a regular file" <<<"$out"' "check: the golden PNG a FIFO (hung)" check ck_fifo
mkdir -p ck_jfifo; cp ck_sym/a.toml ck_jfifo/; "$bin" check ck_jfifo --update >/dev/null 2>&1
rm ck_jfifo/a.golden.json; mkfifo ck_jfifo/a.golden.json
holds 2 'grep -q "ck_jfifo/a.golden.json: not a regular file" <<<"$out"' "check: the golden JSON a FIFO (hung)" check ck_jfifo
mkdir -p font_fifos; for f in DejaVuSans.ttf DejaVuSans-Bold.ttf DejaVuSans-Oblique.ttf; do mkfifo "font_fifos/$f"; done
export MAGRAINS_FONT_DIR=$tmp/font_fifos
try 1 "font_fifos/DejaVuSans-Bold.ttf: not a regular file" "render: the fonts in MAGRAINS_FONT_DIR FIFOs (hung)" render run1 --out x.png
try 1 "font_fifos/DejaVuSans-Bold.ttf: not a regular file" "render PDF: the fonts FIFOs (Cairo's faces)" render run1 --out x.pdf
unset MAGRAINS_FONT_DIR

heading "Deep TOML keys (were SIGSEGV): refused before parsing, naming the line"
deep_key=$(printf 'a.%.0s' $(seq 59999))a
printf '[scene]\n%s = 1\n' "$deep_key" > deep_key.toml
try 2 "deep_key.toml:2: a key of more than 100 dotted parts" "run: one key of 60000 dotted parts (120 kB, under the 4 MiB cap)" run deep_key.toml
printf '# a scene\n[%s]\nx = 1\n' "$deep_key" > deep_table.toml
try 2 "deep_table.toml:2: a key of more than 100 dotted parts" "run: a table header of 60000 parts" run deep_table.toml
printf '[[%s]]\nx = 1\n' "$deep_key" > deep_array_table.toml
try 2 "deep_array_table.toml:1: a key of more than 100 dotted parts" "run: an array-of-tables header of 60000 parts" run deep_array_table.toml
printf 'x = %s1%s\n' "$(printf '[%.0s' $(seq 60000))" "$(printf ']%.0s' $(seq 60000))" > deep_nest.toml
try 2 "deep_nest.toml:1:" "run: an array nested 60000 deep" run deep_nest.toml
printf '[sweep]\nmixture = ["DD"]\n%s = 1\n' "$deep_key" > sw_deep.toml
try 2 "sw_deep.toml:3: a key of more than 100 dotted parts" "sweep: a key of 60000 parts" sweep sw_deep.toml --dry-run
printf "${grid}"'%s = 1\n' "$deep_key" > p_deep.toml
try 2 "p_deep.toml:4: a key of more than 100 dotted parts" "panel: a key of 60000 parts" panel p_deep.toml --out p.png
mkdir -p ck_deep; cp ck_key/a.toml ck_deep/; printf '%s = 1\n' "$deep_key" > ck_deep/check.toml
try 2 "ck_deep/check.toml:1: a key of more than 100 dotted parts" "check.toml: a key of 60000 parts" check ck_deep
try 2 "--set scene.n_grains" "--set: an inline table with a key of 60000 parts" run --set "scene.n_grains={$deep_key=1}"

heading "Strings of summary.json into the tables: checked against the schema, every cell RFC 4180"
cp -r sw_done sw_mix; sed -i 's/"mixture": "DD"/"mixture": "DD\\n=cmd|'"'"' \/C calc'"'"'!A0,x"/' "sw_mix/$point/summary.json"
try 2 "sw_mix/$point/summary.json: mixture \"DD\\n=cmd" "collect: a mixture with a newline, a formula and a comma (was a formula line in results.csv)" collect sw_mix
cp -r sw_done sw_stop; sed -i 's/"stop_reason": "[a-z_]*"/"stop_reason": "t_max,@SUM(1+1)"/' "sw_stop/$point/summary.json"
try 2 "sw_stop/$point/summary.json: stop_reason \"t_max,@SUM(1+1)\" is not one of" "collect: a stop_reason with a comma and a formula (added a cell)" collect sw_stop
cp run1/final.xyz '=cmd|calc.xyz'
holds 0 'grep -q "^'"'"'=cmd|calc.xyz," <<<"$out" && ! grep -q "^=cmd" <<<"$out"' "analyse: a state file named =cmd|calc.xyz (started a CSV row on stdout with a formula)" analyse '=cmd|calc.xyz'

heading "Tables replaced as one set"
printf '[sweep]\nmixture = ["TT"]\ndipole_ratio = [1]\nmix_ratio = [1.0]\nseeds = 1\n[scene]\nn_grains = 20\n[stop]\nt_max_s = 0.3\n[propulsion]\nt_off_s = 0.2\n[output]\nseries_every_steps = 10\n' > sw_series.toml
"$bin" sweep sw_series.toml --out sw_series 2>/dev/null
mkdir -p full_tables
if [ "$(id -u)" -eq 0 ] && mount -t tmpfs -o size=64k tmpfs full_tables 2>/dev/null; then
  mounts+=("$tmp/full_tables")
  # The old tables of one folder, then a disk with one free page: the new results.csv,
  # aggregate.csv and cluster_sizes.csv would each fit (one page, freed again by the rename),
  # the new series_aggregate.csv (two pages) would not.
  "$bin" collect sw_done --out full_tables/t 2>/dev/null
  cat /dev/zero > full_tables/filler 2>/dev/null || true
  truncate -s -4096 full_tables/filler
  try 1 "No space left on device" "collect: the disk fills while the four tables are replaced (left three new beside an old series_aggregate.csv)" collect sw_series --out full_tables/t
fi

heading "Runs of another scene: never taken as this one's"
cp -r sw_done sw_other
printf '[sweep]\nmixture = ["DD"]\ndipole_ratio = [1]\nmix_ratio = [1.0]\nseeds = 1\n[scene]\nn_grains = 21\n[stop]\nt_max_s = 0.3\n[propulsion]\nt_off_s = 0.2\n' > sw_fast21.toml
expect_files=any
try 0 "sw_other: 1 finished runs of another scene are in the folders of this sweep's points (e.g. $point)" "sweep after a sweep of another scene into one --out (silently redid its finished runs)" sweep sw_fast21.toml --out sw_other
expect_files=same
# Two sweeps of different scenes into one --out at once: the first holds the point's folder
# (locked while its run, long enough for the second to arrive, is done); the second waits
# for it, then refuses the other scene's run it finds there instead of replacing it (both
# exited 0, the folder ending with the second scene).
printf '[sweep]\nmixture = ["DD"]\ndipole_ratio = [1]\nmix_ratio = [1.0]\nseeds = 1\n[scene]\nn_grains = 200\n[stop]\nt_max_s = 50\n[propulsion]\nt_off_s = 50\n' > sw_slow.toml
slow_pid=
if next_in_shard; then
  "$bin" sweep sw_slow.toml --out sw_conc >/dev/null 2>&1 &
  slow_pid=$!
  sleep 2
fi
expect_files=any
holds 2 '[[ $said == *"sw_conc/$point: another process has just written a run of another scene here"* ]] && grep -q "^n_grains = 200" "sw_conc/$point/config.toml"' "two sweeps of different scenes into one --out at once (both exited 0, the folders ending with the second scene's)" sweep sw_fast21.toml --out sw_conc
[ -z "$slow_pid" ] || wait "$slow_pid" 2>/dev/null || true
expect_files=same
cp -r run1 r_traj; "$bin" run "${fast[@]}" --set output.trajectory_every_steps=10 --out r_traj_other 2>/dev/null; cp r_traj_other/trajectory.xyz r_traj/
try 2 "r_traj: trajectory.xyz is not in the manifest of summary.json" "render --time: a trajectory.xyz that is not the run's (drawn as its own)" render r_traj --time 0.1 --out x.png
"$bin" run "${fast[@]}" --set output.trajectory_every_steps=10 --set scene.seed=7 --out r_traj_seed7 2>/dev/null
cp -r r_traj_other r_traj_swapped; cp r_traj_seed7/trajectory.xyz r_traj_swapped/
try 2 "r_traj_swapped: not a finished run folder (trajectory.xyz does not match summary.json" "render --time: the run's trajectory.xyz replaced" render r_traj_swapped --time 0.1 --out x.png

heading "Injection into reports"
mkdir -p ck_js; printf '[scene]\nn_grains = 20\n[stop]\nt_max_s = 0.3\n[propulsion]\nt_off_s = 0.2\n' > 'ck_js/javascript:alert(document.domain).toml'
holds 0 'grep -q "href=\"../javascript%3Aalert" ck_js/check-out/report.html && ! grep -q "href=\"javascript:" ck_js/check-out/report.html' "check: a scene file javascript:alert(document.domain).toml (a clickable javascript: link in report.html)" check ck_js --update
mkdir -p ck_img; cp ck_sym/a.toml 'ck_img/<img src=x onerror=alert(1)>.toml'
holds 0 '! grep -q "<img src=x" ck_img/r.md && grep -q "&lt;img src=x onerror=alert(1)&gt;" ck_img/r.md' "check --report .md: a scene named <img src=x onerror=alert(1)> (unescaped four times)" check ck_img --update --report ck_img/r.md
file p_title.toml "${grid}"'title = "a\\u0001b\\u001b[31m"\n'
try 2 'p_title.toml:4: title: string "a\x01b\x1b[31m" holds a control character' "panel: a title with control characters (an SVG that is not well-formed XML)" panel p_title.toml --out p.svg

heading "Weak cases: accepted as written, echoed as typed"
sed 's/$/\r/' run1/final.xyz > crlf.xyz
holds 0 '[ -f crlf.png ]' "render: a CRLF state file (a regression: \"arena_circumradius_d=22.5\\r is not a number\")" render crlf.xyz --out crlf.png
gzip -c run1/final.xyz > gz.xyz
try 2 'gz.xyz:1: expected the number of grains, got "\x1f\x8b' "render: a gzip file as a state (its bytes were echoed raw)" render gz.xyz --out x.png

awk -F, 'BEGIN { OFS = "," } NR == 2 { $8 = "inf" } { print }' sw_done/aggregate.csv > inf_agg.csv
try 2 "inf_agg.csv:2: k1_mean: not a finite number (inf)" "plot: an inf in aggregate.csv (was drawn)" plot inf_agg.csv --out fig.png

heading "collect --reanalyse: a run whose final state cannot be analysed again (a plain collect leaves it out)"
cp -r sw_done rz_missing; rm "rz_missing/$point/final.xyz"
try 2 "rz_missing/$point/final.xyz: --reanalyse: not the run's final state (got no final.xyz" "collect --reanalyse: final.xyz missing" collect rz_missing --out rz_tables --reanalyse
cp -r sw_done rz_other; printf '2\n\n0 type1 0 0 0 0 0 0 1 0.5 disk 1 0 0 0 0 0 0 0\n' > "rz_other/$point/final.xyz"
try 2 "rz_other/$point/final.xyz: --reanalyse: not the run's final state (got final.xyz does not match summary.json" "collect --reanalyse: final.xyz replaced (not the one summary.json names)" collect rz_other --out rz_tables --reanalyse
cp -r sw_done rz_old
python3 -c "import json,sys; p=sys.argv[1]; j=json.load(open(p)); del j['files']; open(p,'w').write(json.dumps(j))" "rz_old/$point/summary.json"
printf '20\nnot a state\n0 type1 x\n' > "rz_old/$point/final.xyz"
try 2 "rz_old/$point/final.xyz:2: the comment line has no Properties=" "collect --reanalyse: an unreadable final.xyz in a folder of a version before the manifest" collect rz_old --out rz_tables --reanalyse
cp -r rz_old rz_count; { echo 2; sed -n 2,4p "sw_done/$point/final.xyz"; } > "rz_count/$point/final.xyz"
try 2 "rz_count/$point/final.xyz: --reanalyse: grain count is not summary.json's n_grains = 20 (got 2)" "collect --reanalyse: a final.xyz of 2 grains for a run of 20 (no manifest to tell)" collect rz_count --out rz_tables --reanalyse

heading "Grain types ([[types]]): shapes, sizes, counts, the arena, the colours"
file t_sides.toml '[[types]]\ncount = 10\nsides = 9\n'
try 2 "t_sides.toml:3: types[0].sides: must be >= 3 and <= 8 (got 9)" "a regular polygon of 9 sides" run t_sides.toml
file t_concave.toml '[[types]]\ncount = 10\nvertices = [[0, 0], [2, 0], [0.5, 0.5], [0, 2]]\n'
try 2 "t_concave.toml:3: types[0].vertices: are not convex" "non-convex vertices" run t_concave.toml
file t_cw.toml '[[types]]\ncount = 10\nshape = "disk"\n[[types]]\ncount = 10\nvertices = [[0, 0], [0, 1], [1, 0]]\n'
try 2 "t_cw.toml:6: types[1].vertices: are clockwise" "clockwise vertices" run t_cw.toml
file t_repeat.toml '[[types]]\ncount = 10\nvertices = [[0, 0], [1, 0], [1, 0], [0, 1]]\n'
try 2 "t_repeat.toml:3: types[0].vertices: vertices 1 and 2 are the same point" "a repeated vertex" run t_repeat.toml
file t_nine.toml '[[types]]\ncount = 10\nvertices = [[0,0],[1,0],[2,0.1],[3,0.3],[4,0.6],[5,1],[5,2],[4,3],[0,3]]\n'
try 2 "t_nine.toml:3: types[0].vertices: must list 3 to 8 vertices" "9 vertices (Box2D's limit is 8)" run t_nine.toml
file t_size.toml '[[types]]\ncount = 10\ndiameter_d = 0\n'
try 2 "t_size.toml:3: types[0].diameter_d: must be > 0" "a size of zero" run t_size.toml
file t_radius.toml '[[types]]\ncount = 10\nsides = 5\ncircumradius_d = -1\n'
try 2 "t_radius.toml:4: types[0].circumradius_d: must be > 0" "a negative circumradius" run t_radius.toml
file t_count.toml '[[types]]\ncount = 10\n[[types]]\ncount = 0\n'
try 2 "t_count.toml:4: types[1].count: must be >= 1" "a count of 0" run t_count.toml
file t_frac.toml '[scene]\nn_grains = 10\n[[types]]\nfraction = 0.99\n[[types]]\nfraction = 0.01\n'
try 2 "t_frac.toml:6: types[1].fraction: gives no grain of N = 10" "a fraction that gives no grain" run t_frac.toml
file t_cover.toml '[[types]]\ncount = 2000\nshape = "square"\n'
try 2 "t_cover.toml: types: the grains cover" "more grains than the arena holds" run t_cover.toml
file t_big.toml '[[types]]\ncount = 1\nsides = 6\ncircumradius_d = 30\n'
try 2 "t_big.toml:4: types[0].circumradius_d: a grain of circumradius 30 d does not fit in the arena" "a grain larger than the arena" run t_big.toml
file t_dense.toml '[scene]\narena_diameter_d = 12\n[[types]]\ncount = 80\nshape = "hexagon"\n'
try 2 "scene.n_grains: cannot place 80 grains without overlap" "too dense to place" run t_dense.toml
file t_many.toml "$(for i in 1 2 3 4 5 6 7 8 9; do printf '[[types]]\\ncount = 2\\n'; done)"
try 2 "t_many.toml:1: types: lists 9 types; at most 8 (one colour each from the colour-blind-safe set)" "more types than distinguishable colours" run t_many.toml
file t_paper.toml '[scene]\nmixture = "TT"\n[[types]]\ncount = 10\n'
try 2 "t_paper.toml: scene.mixture: has no meaning beside [[types]]" "a paper key beside [[types]]" run t_paper.toml
file t_grain.toml '[[types]]\nshape = "disk"\n[[grains]]\ntype = 2\nx_d = 0\ny_d = 0\n'
try 2 "grains[0].type: must be >= 1 and <= 1" "a listed grain of a type not in [[types]]" run t_grain.toml

heading "Print widths of render, panel and gallery (--width, a grid's width)"
try 2 "--width 0cm: must be between 1 and 50 cm" "render --width 0cm" render run1 --width 0cm --out w.png
try 2 "--width 60cm: must be between 1 and 50 cm" "render --width 60cm" render run1 --width 60cm --out w.png
try 2 "--width wide: expected column, page or a width such as 12cm or 3.35in" "render --width wide" render run1 --width wide --out w.png
try 2 "--width 12: give the unit: cm, mm or in" "render --width 12 (no unit)" render run1 --width 12 --out w.png
try 2 "--size '100x75': 15 dpi at --width page; must be >= 72 dpi" "render: a --size too small for the width (7-pt text under 7 px)" render run1 --width page --size 100x75 --out w.png
try 2 "--dpi: not with both --width and --size" "render: --width, --size and --dpi (the size and the width give the resolution)" render run1 --width column --size 800x600 --dpi 300 --out w.png
try 2 "--width 50cm: 59055x44291 px at 3000 dpi; a picture is 16 to 16384 px a side" "render: a width too large for the canvas at its --dpi" render run1 --width 50cm --dpi 3000 --out w.png
try 2 "--width 0cm: must be between 1 and 50 cm" "gallery --width 0cm" gallery run1 --width 0cm --out w.png
try 2 "--cell-px: not with --width, which sets the cells' size" "gallery: --width and --cell-px" gallery run1 --width page --cell-px 300 --out w.png
file p_ok.toml "${grid}"
try 2 "--width wide: expected column, page or a width" "panel --width wide" panel p_ok.toml --width wide --out w.png
try 2 "--cell-px: not with --width, which sets the cells' size" "panel: --width and --cell-px" panel p_ok.toml --width page --cell-px 300 --out w.png
file p_width.toml "${grid}"'width = "60cm"\n'
try 2 'p_width.toml:4: width: must be between 1 and 50 cm (got "60cm")' "panel: a grid's width out of range" panel p_width.toml --out w.png
file p_width_num.toml "${grid}"'width = 8.5\n'
try 2 "p_width_num.toml:4: width: must be a string (got 8.5)" "panel: a grid's width without its unit, as a number" panel p_width_num.toml --out w.png
file p_width_cell.toml "${grid}"'cell_px = 300\nwidth = "page"\n'
try 2 'p_width_cell.toml:5: width: not with cell_px (p_width_cell.toml:4): the cells' "panel: a grid with both width and cell_px" panel p_width_cell.toml --out w.png
file p_width_title.toml "${grid}"'width = "1cm"\ntitle = "a title much wider than one centimetre at seven points"\n'
try 2 "p_width_title.toml:4: width: the panel's labels and title need" "panel: a title that does not fit the width at 7 pt" panel p_width_title.toml --out w.png

cd "$repo"
if [ "$failed" -gt 0 ]; then
  printf 'bad-inputs: %s\n' "${failures[@]}" >&2
fi
echo "bad-inputs: $cases cases$([ "$shard_n" -gt 1 ] && echo " (shard $shard_i/$shard_n of $case_index)"), $failed failed" >&2
if [ "$check_only" -eq 0 ]; then
  {
    echo "# Bad inputs and what magrains says"
    echo
    echo "Generated by \`scripts/bad-inputs.sh\` (do not edit by hand; \`--check\` runs the same cases as"
    echo "the CTests labelled \`bad_inputs\`): every row ran the real binary (magrains"
    echo "$("$bin" --version 2>/dev/null | awk '{print $2}')) in a scratch folder and asserted the exit status (2 a bad input, 1 a"
    echo "failure of the environment, as src/core/error.hpp defines), one line naming the file, key,"
    echo "line or flag at fault, and the files left: the scratch folder byte for byte as before the"
    echo "case, unless the row says otherwise. Progress lines are left out of the last column; ⏎"
    echo "marks a line break. A row marked (warned) was accepted on purpose, with a warning as its"
    echo "first line; a row marked (held) is a hostile case magrains must get through with a check"
    echo "of its own (no file written through a planted symlink, no wait on a FIFO, ...); a row"
    echo "marked **FAILED** says what did not hold."
    echo
    echo "Cases: $cases. Failed: $failed."
    printf '%s\n' "${rows[@]}"
  } > "$doc.tmp"
  mv "$doc.tmp" "$doc"
  echo "bad-inputs: wrote $doc" >&2
fi
exit "$(( failed > 125 ? 125 : failed ))"

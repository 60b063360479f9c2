#!/usr/bin/env bash
# Generates docs/bad-inputs.md: every bad input tried and exactly what magrains says to it.
# Each case runs the real binary in a scratch folder (so paths in messages are relative);
# the table is the tool's own output, never written by hand.
#   scripts/bad-inputs.sh [MAGRAINS_BINARY] [OUTPUT.md]    (default build/magrains, docs/bad-inputs.md)
# A row is marked "**check**" when the exit status is 0 or above 2 (a crash or signal), or
# when the tool said more than one line (progress lines aside): each such row is a defect.
# A row marked "(warned)" is an input accepted on purpose whose first line is a warning.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$PWD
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

rows=() defects=0 section=""
md_cell() {  # escapes a table cell: | and newlines
  local s=${1//|/\\|}
  s=${s//$'\n'/ ⏎ }
  printf '%s' "$s"
}
heading() { rows+=("" "### $1" "" "| Bad input | Command | Exit | What magrains says |" "|---|---|---|---|"); }
# try DESCRIPTION ARGS...: runs magrains ARGS... and records a row.
try() {
  local what=$1; shift
  local rc=0 err
  err=$(timeout 300 "$bin" "$@" 2>&1 >/dev/null) || rc=$?
  # Progress lines (redrawn with \r, or "<label> [###...]" / "<label> done in ...") are not messages.
  local said
  said=$(printf '%s\n' "$err" | tr '\r' '\n' | grep -Ev '^[A-Za-z0-9_ -]* \[[#.]*\]|^[A-Za-z0-9_ -]* done in |^$' || true)
  local lines
  lines=$(printf '%s' "$said" | grep -c '' || true)
  local mark=""
  if [ "$rc" -eq 0 ] && printf '%s' "$said" | head -n 1 | grep -q '^magrains: warning:'; then
    mark=" (warned)"  # accepted on purpose, and said why it may not be what was meant
  elif [ "$rc" -eq 0 ] || [ "$rc" -gt 2 ] || [ "$lines" -ne 1 ]; then mark=" **check**"; defects=$((defects + 1)); fi
  local cmd="magrains"
  for a in "$@"; do
    case $a in *[[:space:]]*|"") cmd+=" '$a'" ;; *) cmd+=" $a" ;; esac
  done
  rows+=("| $(md_cell "$what") | \`$(md_cell "$cmd")\` | $rc$mark | $(md_cell "${said:-(nothing)}") |")
}
# config NAME TEXT: writes a config file (printf format, so \n is a newline).
file() { printf "$2" > "$1"; }

fast=(--set scene.n_grains=20 --set stop.t_max_s=0.3 --set propulsion.t_off_s=0.2)

heading "Scene configs (magrains run CONFIG)"
file unknown_key.toml '[scene]\nn_grain = 300\n'
try "unknown key (typo)" run unknown_key.toml
file unknown_section.toml '[sceen]\nn_grains = 300\n'
try "unknown section" run unknown_section.toml
file wrong_type.toml '[physics]\ndt_s = "fast"\n'
try "wrong type: string for a number" run wrong_type.toml
file float_for_int.toml '[scene]\nn_grains = 300.5\n'
try "wrong type: float for an integer" run float_for_int.toml
file bool_type.toml '[physics]\nsleep = "yes"\n'
try "wrong type: string for a boolean" run bool_type.toml
file table_for_value.toml '[scene]\nmixture = { a = 1 }\n'
try "wrong type: table for a string" run table_for_value.toml
file bad_choice.toml '[physics]\nbase_friction = "viscous"\n'
try "not one of the choices" run bad_choice.toml
file bad_mixture.toml '[scene]\nmixture = "DX"\n'
try "unknown mixture" run bad_mixture.toml
file n_zero.toml '[scene]\nn_grains = 0\n'
try "out of range: no grains" run n_zero.toml
file dt_big.toml '[physics]\ndt_s = 0.5\n'
try "out of range: time step" run dt_big.toml
file restitution.toml '[physics]\ngrain_restitution = 1.5\n'
try "out of range: restitution above 1" run restitution.toml
file negative.toml '[scene]\ndipole_ratio = -1.0\n'
try "out of range: negative dipole ratio" run negative.toml
file nan.toml '[physics]\ngrain_friction = nan\n'
try "not finite: nan" run nan.toml
file inf.toml '[stop]\nt_max_s = inf\n'
try "not finite: inf" run inf.toml
file huge_int.toml '[scene]\nseed = 99999999999999999999\n'
try "integer beyond 64 bits" run huge_int.toml
file min_time.toml '[stop]\nt_max_s = 10.0\nmin_time_s = 20.0\n'
try "keys that contradict each other" run min_time.toml
file syntax.toml '[scene\nn_grains = 300\n'
try "syntax error: unclosed table header" run syntax.toml
file syntax2.toml '[physics]\nsleep = fal\n'
try "syntax error: misspelt boolean" run syntax2.toml
file dup.toml '[scene]\nn_grains = 300\nn_grains = 200\n'
try "duplicate key" run dup.toml
file newline_in_string.toml '[scene]\nmixture = "D\\nD"\n'
try "string holding a newline" run newline_in_string.toml
printf '\xff\xfe[scene]\n' > binary.toml
try "not text (invalid UTF-8)" run binary.toml
try "missing file" run no_such_config.toml
mkdir -p a_folder
try "a folder instead of a file" run a_folder "${fast[@]}"
file dense.toml '[scene]\nn_grains = 2000\n'
try "too dense to place" run dense.toml
file grain_out.toml '[[grains]]\ntype = 1\nx_d = 100.0\n'
try "explicit grain outside the arena" run grain_out.toml
file grain_overlap.toml '[stop]\nt_max_s = 0.3\n[[grains]]\ntype = 1\n[[grains]]\ntype = 2\nx_d = 0.2\n'
try "explicit grains overlapping" run grain_overlap.toml
file grain_notype.toml '[[grains]]\nx_d = 1.0\n'
try "explicit grain without a type" run grain_notype.toml
file grain_type3.toml '[[grains]]\ntype = 3\n'
try "explicit grain of type 3" run grain_type3.toml
file grain_key.toml '[[grains]]\ntype = 1\nz_d = 1.0\n'
try "explicit grain with an unknown key" run grain_key.toml
file grains_table.toml '[grains]\ntype = 1\n'
try "[grains] as a table, not [[grains]]" run grains_table.toml

heading "--set overrides and flags (magrains run)"
try "--set without =" run --set scene.n_grains
try "--set with a key that is not section.name" run --set n_grains=10
try "--set with an unknown section" run --set sceen.n_grains=10
try "--set with an unknown key" run --set scene.n_grain=10
try "--set with a value of the wrong type" run --set scene.n_grains=many
try "--set out of range" run --set physics.dt_s=-1
try "--set of a section" run --set scene=1
try "--seed not a number" run --seed abc
try "--seed negative" run --seed -1
try "unknown flag" run --frobnicate
try "--out without a value" run --out
try "two configs" run a.toml b.toml
try "no subcommand"
try "unknown subcommand" simulate

heading "XYZ state files (magrains render STATE.xyz)"
props='Properties=id:I:1:species:S:1:pos:R:3:orientation:R:4:radius:R:1:shape:S:1:mu:R:1:cluster:I:1:degree:I:1:velo:R:3:omega:R:1:angle:R:1'
comment="Lattice=\"10 0 0 0 10 0 0 0 1\" Origin=\"-5 -5 -0.5\" $props pbc=\"F F F\" Time=0.5 step=500 arena_sides=40 arena_circumradius_d=5"
grain='0 type1 0.25 -1 0 0 0 0 1 0.5 disk 1 0 0 0 0 0 0 0'
xyz() { printf '%s\n' "$@" > "$xyzname"; }
state() { xyzname=$1; shift; xyz "$@"; try "$what" render "$xyzname" --out "${xyzname%.xyz}.png"; }
what="empty file"; : > empty.xyz; try "$what" render empty.xyz --out empty.png
what="count not a number"; state count_word.xyz "ten" "$comment" "$grain"
what="negative count"; state count_neg.xyz "-1" "$comment"
what="count larger than the grains given"; state count_big.xyz "3" "$comment" "$grain"
what="count smaller than the grains given"; state count_small.xyz "1" "$comment" "$grain" "$grain"
what="no comment line"; state no_comment.xyz "1"
what="foreign Properties= (another program's XYZ)"; state foreign.xyz "1" "Properties=species:S:1:pos:R:3" "C 0 0 0"
what="comment line without Time="; state no_time.xyz "1" "${comment/Time=0.5 /}" "$grain"
what="arena with 2 sides"; state sides.xyz "1" "${comment/arena_sides=40/arena_sides=2}" "$grain"
what="grain line with too few columns"; state few_cols.xyz "1" "$comment" "0 type1 0.25 -1 0"
what="grain line with an extra column"; state extra_col.xyz "1" "$comment" "$grain 7"
what="species not type1/type2"; state species.xyz "1" "$comment" "${grain/type1/type9}"
what="unknown shape"; state shape.xyz "1" "$comment" "${grain/disk/square}"
what="position not a number"; state nan_word.xyz "1" "$comment" "${grain/0.25/abc}"
what="position nan"; state nan.xyz "1" "$comment" "${grain/0.25/nan}"
what="position with trailing junk"; state junk.xyz "1" "$comment" "${grain/0.25/0.25x}"
what="cluster beyond int (was undefined behaviour)"; state cluster_big.xyz "1" "$comment" "0 type1 0.25 -1 0 0 0 0 1 0.5 disk 1 1e300 0 0 0 0 0 0"
what="degree not an integer"; state degree_frac.xyz "1" "$comment" "0 type1 0.25 -1 0 0 0 0 1 0.5 disk 1 0 2.5 0 0 0 0 0"
try "missing state file" render no_such_state.xyz --out x.png
mkdir -p not_a_run
try "folder that is not a run folder" render not_a_run --out x.png

heading "Output paths (magrains run --out)"
printf 'x\n' > plain_file
try "--out below a regular file" run "${fast[@]}" --out plain_file/run
try "--out naming a regular file" run "${fast[@]}" --out plain_file
mkdir -p ro
if [ "$(id -u)" -eq 0 ]; then
  if mount -t tmpfs -o ro,size=64k tmpfs ro 2>/dev/null; then mounts+=("$tmp/ro"); fi
else
  chmod 0555 ro
fi
try "read-only folder (read-only mount as root, chmod 0555 otherwise)" run "${fast[@]}" --out ro
try "folder inside a read-only folder" run "${fast[@]}" --out ro/run
mkdir -p full
if [ "$(id -u)" -eq 0 ] && mount -t tmpfs -o size=64k tmpfs full 2>/dev/null; then
  mounts+=("$tmp/full")
  try "full disk (64 KiB tmpfs; summary.json does not fit)" run --set scene.n_grains=200 --set stop.t_max_s=0.3 \
    --set propulsion.t_off_s=0.2 --out full/run
  rm -rf full/run
  try "full disk while streaming trajectory.xyz" run --set scene.n_grains=200 --set stop.t_max_s=0.3 \
    --set propulsion.t_off_s=0.2 --set output.trajectory_every_steps=10 --out full/traj
  left=$(ls -A full/traj 2>/dev/null | sed "s/\.tmp\.[0-9]*/.tmp.PID/" | tr "\n" " ")
  rows+=("| (files left in full/traj after that) | \`ls -A full/traj\` | | $(md_cell "${left:-(none)}") |")
fi

if "$bin" render --help >/dev/null 2>&1; then
  heading "Other commands: render"
  mkdir -p run1
  "$bin" run "${fast[@]}" --out run1 2>/dev/null
  try "unknown colour mode" render run1 --color rainbow --out x.png
  try "bad --size" render run1 --size 100 --out x.png
  try "zero --size" render run1 --size 0x0 --out x.png
  try "huge --size" render run1 --size 100000x100000 --out x.png
  try "--msaa 3" render run1 --msaa 3 --out x.png
  try "--out not a .png, .svg or .pdf" render run1 --out x.jpg
  try "--out below a regular file" render run1 --out plain_file/x.png
  try "--out in a read-only folder" render run1 --out ro/x.png
  try "config with an unknown key" render unknown_key.toml --out x.png
  try "--time in a run folder without trajectory.xyz" render run1 --time 1 --out x.png
  try "--time negative" render run1 --time -1 --out x.png
  try "--time and --frame together" render run1 --time 1 --frame 0 --out x.png
  try "--frame beyond the last" render run1/final.xyz --frame 5 --out x.png
  try "gallery: --cell-px 5" gallery run1 --cell-px 5 --out x.png
  try "gallery: --out not a picture" gallery run1 --out x.jpg
fi
if "$bin" movie --help >/dev/null 2>&1; then
  heading "Other commands: movie"
  fast=("${fast[@]}" --size 64x48)
  try "--fps 0" movie "${fast[@]}" --fps 0
  try "bad --size" movie "${fast[@]}" --size big
  try "--crf 99" movie "${fast[@]}" --crf 99
  try "unknown --preset" movie "${fast[@]}" --preset warp
  try "unknown --color" movie "${fast[@]}" --color degree
  try "--out not an .mp4" movie "${fast[@]}" --out x.avi
  try "--out in a read-only folder" movie "${fast[@]}" --out ro/x.mp4
  try "config with a syntax error" movie syntax.toml
  try "--from a missing trajectory" movie --from no_such.xyz --out x.mp4
  try "--from with a CONFIG" movie syntax.toml --from no_such.xyz --out x.mp4
fi
if "$bin" sweep --help >/dev/null 2>&1; then
  heading "Other commands: sweep, collect, plot"
  file sw_nosweep.toml '[scene]\nn_grains = 20\n'
  try "sweep file without [sweep]" sweep sw_nosweep.toml --dry-run
  file sw_key.toml '[sweep]\nmixtures = ["DD"]\n'
  try "unknown sweep key" sweep sw_key.toml --dry-run
  file sw_mix.toml '[sweep]\nmixture = ["DD", "XX"]\n'
  try "unknown mixture on an axis" sweep sw_mix.toml --dry-run
  file sw_empty.toml '[sweep]\ndipole_ratio = []\n'
  try "empty axis" sweep sw_empty.toml --dry-run
  file sw_dup.toml '[sweep]\ndipole_ratio = [1, 1]\n'
  try "value listed twice" sweep sw_dup.toml --dry-run
  file sw_seeds.toml '[sweep]\nseeds = 0\n'
  try "no seeds" sweep sw_seeds.toml --dry-run
  file sw_range.toml '[sweep]\nmixture = ["DD"]\ndipole_ratio = [1, 500]\nmix_ratio = [1.0]\nseeds = 1\n'
  try "axis value out of range" sweep sw_range.toml --dry-run
  file sw_extra.toml '[sweep]\n"physics.dt" = [0.001]\n'
  try "extra axis with an unknown key" sweep sw_extra.toml --dry-run
  file sw_base.toml '[sweep]\nbase = "missing.toml"\n'
  try "missing base config" sweep sw_base.toml --dry-run
  file sw_nl.toml '[sweep]\nmixture = ["DD", "\\n"]\n'
  try "string holding a newline" sweep sw_nl.toml --dry-run
  file sw_syntax.toml '[sweep]\nmixture = n\n'
  try "syntax error quoting a newline" sweep sw_syntax.toml --dry-run
  file sw_ok.toml '[sweep]\nmixture = ["DD"]\ndipole_ratio = [1]\nmix_ratio = [1.0]\nseeds = 1\n'
  try "--shard 3/2" sweep sw_ok.toml --shard 3/2 --dry-run
  try "--shard x" sweep sw_ok.toml --shard x --dry-run
  try "--jobs 0" sweep sw_ok.toml --jobs 0 --dry-run
  try "missing sweep file" sweep no_such_sweep.toml
  try "collect: missing folder" collect no_such_folder
  try "collect: folder without runs" collect a_folder
  try "plot: missing aggregate.csv" plot no_such.csv
  printf 'a,b\n1,2\n' > bad_aggregate.csv
  try "plot: a CSV that is not an aggregate" plot bad_aggregate.csv --out fig.png
  try "plot: --out not a .png, .pdf or .svg" plot bad_aggregate.csv --out fig.jpg
  try "plot: --spread wide" plot bad_aggregate.csv --spread wide
fi
if "$bin" check --help >/dev/null 2>&1; then
  heading "Other commands: check"
  try "check: missing folder" check no_such_folder
  try "check: folder without scenes" check a_folder
  try "check: --jobs 0" check a_folder --jobs 0
fi

cd "$repo"
{
  echo "# Bad inputs and what magrains says"
  echo
  echo "Generated by \`scripts/bad-inputs.sh\` (do not edit by hand): every row ran the real binary"
  echo "(magrains $("$bin" --version 2>/dev/null | awk '{print $2}')) in a scratch folder. Exit 2 is a bad input, 1 a failure of the"
  echo "environment (unwritable or full disk), as src/core/error.hpp defines. Progress lines are"
  echo "left out of the last column; ⏎ marks a line break in what the tool said. A row marked"
  echo "**check** exited 0 or above 2, or said more than one line: each is a defect to fix. A row"
  echo "marked (warned) was accepted on purpose, with a warning as its first line."
  echo
  echo "Defects marked: $defects."
  printf '%s\n' "${rows[@]}"
} > "$doc.tmp"
mv "$doc.tmp" "$doc"
echo "bad-inputs: wrote $doc ($defects rows marked check)"

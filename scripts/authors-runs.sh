#!/usr/bin/env bash
# Runs the authors' own program (selfMag 1.6, repository manuxch/granujas) over a list of
# points and seeds, for the distribution comparison of docs/reproduction.md. The program is
# built outside this repository (docs/reproduction.md says how); this script only writes its
# input files, from the facts of docs/model.md, and runs it. Resumable: a run whose final.xvc
# exists is skipped, so an interrupted batch is continued by running the same command again.
#
#   scripts/authors-runs.sh SELFMAG OUT_DIR JOBS POINTS_FILE SEED_FIRST SEED_LAST
#
# POINTS_FILE: one point per line, "MIXTURE MU_RATIO N1 N2" (e.g. "DD 5 15 285"); # comments.
# Each run goes to OUT_DIR/MIXTURE-muMU-n1N1/seedS/ with params.ini, final.xvc, energias.dat
# and cpu_seconds (user + system CPU of the process, from bash's times).
#
# DONE_CSV=runs.csv skips the runs already measured there (a metrics CSV of
# `authors-compare.py metrics`: mixture, dipole_ratio, n_type1, seed), so that a batch split
# over sessions, whose run folders are gone, runs only what is missing.
#
# NOISE_FREQ=P sets the impulse period (the program's noiseFreq, in steps; default 10, its
# example file's value); put runs of another P in another OUT_DIR.
#
# For `authors-compare.py timeline` (where in time two samples part): XVC_EVERY_STEPS=K writes
# the state every K steps (xvc_NNNNNN.xvc), and T_MAX_S=T ends every run at t = T (the energy
# test is then switched off: finEkin 0). Use another OUT_DIR for such runs.
#
#   scripts/authors-runs.sh --params MIXTURE MU N1 N2 SEED
#
# prints the params.ini of one run and exits (scripts/bench-speed.py runs the program on it).
set -euo pipefail
xvc_every=${XVC_EVERY_STEPS:-100000000}; t_max=${T_MAX_S:-1000.0}; fin_ekin=1.039
noise_freq=${NOISE_FREQ:-10}
done_csv=${DONE_CSV:-}
[ -z "${T_MAX_S:-}" ] || fin_ekin=0.0
[[ $xvc_every =~ ^[1-9][0-9]*$ ]] || { echo "authors-runs: XVC_EVERY_STEPS=$xvc_every: not a positive step count" >&2; exit 2; }
[ -z "$done_csv" ] || [ -r "$done_csv" ] || { echo "authors-runs: DONE_CSV=$done_csv: cannot read" >&2; exit 2; }
[[ $noise_freq =~ ^[1-9][0-9]*$ ]] || { echo "authors-runs: NOISE_FREQ=$noise_freq: not a positive step count" >&2; exit 2; }
[[ $t_max =~ ^[0-9]+(\.[0-9]+)?$ ]] || { echo "authors-runs: T_MAX_S=$t_max: not a time in s" >&2; exit 2; }
if [ "${1:-}" != --params ]; then
selfmag=${1:?usage: authors-runs.sh SELFMAG OUT_DIR JOBS POINTS_FILE SEED_FIRST SEED_LAST}
out=${2:?}; jobs=${3:?}; points=${4:?}; first=${5:?}; last=${6:?}
[ -x "$selfmag" ] || { echo "authors-runs: $selfmag: not an executable" >&2; exit 2; }
[ -r "$points" ] || { echo "authors-runs: $points: cannot read" >&2; exit 2; }
fi

# The input file of the program, word by word (it reads "key: value" pairs and, after
# noTipoGranos, one line per type: count, radius (a triangle's circumradius), sides, density,
# friction, restitution, dipole moment in A m^2, reverse flag).
params() {  # MIXTURE MU N1 N2 SEED
  local shape1 shape2 m1
  shape() { if [ "$1" = D ]; then echo "0.5 1"; else echo "0.77756 3"; fi; }
  shape1=$(shape "${1:0:1}"); shape2=$(shape "${1:1:1}")
  # 6447 A m^2 per unit of mu: 3e-7 m^2 / d^4 = 1.62 F_w with g = 9.8 m/s^2.
  m1=$(awk -v mu="$2" 'BEGIN { printf "%.6g", 6447 * mu }')
  cat <<P
Radio_caja: 22.5
n_vertices: 40
Caja_fric: 0.5
Caja_rest: 0.1
fricGB_static: 0.5
fricGB_dynamic: 0.5
noTipoGranos: 2
$3 $shape1 1.0 0.5 0.1 $m1 0
$4 $shape2 1.0 0.5 0.1 -6447 0
timeStep: 0.001
tMax: $t_max
finEkin: $fin_ekin
pIter: 50
vIter: 50
g: 9.8
noise: 0.04164
noiseFreq: $noise_freq
tNoiseOff: 10.0
atenuacion_rot: 0.95
Bullets: T
RandomSeed: $5
saveFrameFreq: 100000000
preFrameFile: frm
xvc_Freq: $xvc_every
xvc_File: xvc
enerFreq: 50
enerFile: energias.dat
finXVCFile: final.xvc
P
}

if [ "${1:-}" = --params ]; then
  shift
  params "${1:?MIXTURE}" "${2:?MU}" "${3:?N1}" "${4:?N2}" "${5:?SEED}"
  exit 0
fi

one_run() {  # MIXTURE MU N1 N2 SEED
  local dir="$out/$1-mu$2-n1$3/seed$5"
  [ -s "$dir/final.xvc" ] && return 0
  if [ -n "$done_csv" ] && awk -F, -v m="$1" -v mu="$2" -v n1="$3" -v s="$5" \
      'NR > 1 && $1 == m && $2 + 0 == mu + 0 && $3 + 0 == n1 + 0 && $4 + 0 == s + 0 { found = 1 } END { exit !found }' "$done_csv"; then
    return 0
  fi
  rm -rf "$dir.tmp" && mkdir -p "$dir.tmp"
  params "$@" > "$dir.tmp/params.ini"
  ( cd "$dir.tmp" && { time -p "$selfmag" params.ini > log.txt 2>&1; } 2> time.txt )
  awk '/^user|^sys/ { s += $2 } END { print s }' "$dir.tmp/time.txt" > "$dir.tmp/cpu_seconds"
  rm -rf "$dir" && mv "$dir.tmp" "$dir"
  echo "authors-runs: $1 mu $2 n1 $3 seed $5: $(cat "$dir/cpu_seconds") s CPU" >&2
}
export -f one_run params
export selfmag out xvc_every t_max fin_ekin noise_freq done_csv

# Seed-major order: a partial batch covers every point with its first seeds.
for s in $(seq "$first" "$last"); do
  grep -v '^\s*#' "$points" | grep -v '^\s*$' | while read -r mix mu n1 n2; do
    echo "$mix $mu $n1 $n2 $s"
  done
done | xargs -P "$jobs" -L 1 bash -c 'one_run "$@"' _

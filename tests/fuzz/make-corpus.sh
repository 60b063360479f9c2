#!/usr/bin/env bash
# Regenerates the seed corpus of the fuzz targets from real files:
#   config/  the repo's configs and golden scenes, and the resolved config.toml of short runs
#   xyz/     final.xyz and trajectory.xyz of short `magrains run`s (small, so fuzzing is fast)
#   sweep/   the repo's sweep files
# Usage: tests/fuzz/make-corpus.sh [MAGRAINS_BINARY]   (default build/magrains)
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${1:-build/magrains}
c=tests/fuzz/corpus
mkdir -p "$c/config" "$c/xyz" "$c/sweep"
cp configs/default.toml "$c/config/default.toml"
for f in tests/golden/scenes/*.toml; do cp "$f" "$c/config/golden_$(basename "$f")"; done
for f in configs/sweeps/*.toml; do cp "$f" "$c/sweep/$(basename "$f")"; done

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
short=(--set stop.t_max_s=0.3 --set propulsion.t_off_s=0.2 --set output.trajectory_every_steps=100)
run() {  # run NAME ARGS...: a short run; keeps its state, trajectory and resolved config
  local name=$1; shift
  "$bin" run "$@" "${short[@]}" --out "$tmp/$name" 2>/dev/null
  cp "$tmp/$name/final.xyz" "$c/xyz/$name.final.xyz"
  cp "$tmp/$name/trajectory.xyz" "$c/xyz/$name.trajectory.xyz"
  cp "$tmp/$name/config.toml" "$c/config/$name.resolved.toml"
}
run dd6 --set scene.n_grains=6 --set scene.arena_diameter_d=12
run tt5 --set scene.mixture=TT --set scene.n_grains=5 --set scene.arena_diameter_d=10 --seed 3
run dt8 --set scene.mixture=DT --set scene.n_grains=8 --set scene.mix_ratio=0.333 --set scene.arena_sides=6 \
  --set scene.arena_diameter_d=12 --set physics.base_friction=seed

# Explicit grains, and a config followed by --set overrides (the fuzz_config input format).
cat > "$c/config/two_grains.toml" <<'TOML'
[scene]
mixture = "DT"
arena_diameter_d = 10.0

[[grains]]
type = 1
x_d = -1.0
y_d = 0.0
angle_rad = 0.5

[[grains]]
type = 2
x_d = 1.5
y_d = 0.25
vx_dps = -1.0
omega_radps = 2
TOML
printf '[physics]\ndt_s = 0.002\n\n#--set\nscene.mixture=TT\nphysics.base_friction="none"\nscene.seed=7\nstop.t_max_s=5\n' \
  > "$c/config/with_sets.toml"
# Small sweeps (few points), so the fuzzer expands them into validated points too.
cat > "$c/sweep/small_axes.toml" <<'TOML'
[sweep]
mixture = ["DD", "TD"]
dipole_ratio = [1, 3.5]
mix_ratio = 1.0
seeds = [4, 9]
"physics.base_friction" = ["coulomb", "seed"]
[propulsion]
period_steps = 5
TOML
cat > "$c/sweep/dotted_extra.toml" <<'TOML'
[sweep]
mixture = "TT"
dipole_ratio = [2]
mix_ratio = [0.333]
seeds = 3
physics.grain_friction = [0.2, 0.8]
stop.min_time_s = [1.5]
[stop]
t_max_s = 20.0
TOML
echo "corpus: $(ls "$c/config" | wc -l) configs, $(ls "$c/xyz" | wc -l) states, $(ls "$c/sweep" | wc -l) sweeps"

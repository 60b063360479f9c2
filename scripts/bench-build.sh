#!/usr/bin/env bash
# Times from-scratch Release builds of two commits, one after the other, on this machine:
# first the `magrains` executable alone (what `scripts/bootstrap demo` builds), then the rest
# (the tests). Prints one line per part: wall and CPU (user + system) seconds, from
# /usr/bin/time. Each commit is checked out in a temporary worktree and built in its own
# folder, both removed at the end. docs/architecture.md ("Build time") gives figures.
#
#   scripts/bench-build.sh BASE_COMMIT [NEW_COMMIT (default HEAD)] [JOBS (default 2)]
set -euo pipefail
base=${1:?usage: bench-build.sh BASE_COMMIT [NEW_COMMIT] [JOBS]}; new=${2:-HEAD}; jobs=${3:-2}
[[ $jobs =~ ^[1-9][0-9]*$ ]] || { echo "bench-build: JOBS=$jobs: not a positive count" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "bench-build: /usr/bin/time is missing (Debian package time)" >&2; exit 2; }
repo=$(git rev-parse --show-toplevel)
for c in "$base" "$new"; do
  git -C "$repo" rev-parse --verify -q "$c^{commit}" >/dev/null || { echo "bench-build: $c: not a commit" >&2; exit 2; }
done
work=$(mktemp -d /tmp/magrains-bench-build.XXXXXX)
cleanup() {
  for w in "$work"/src-*; do [ -d "$w" ] && git -C "$repo" worktree remove --force "$w" 2>/dev/null; done
  rm -rf "$work"
}
trap cleanup EXIT
for which in base new; do
  if [ $which = base ]; then c=$base; else c=$new; fi
  src=$work/src-$which; b=$work/build-$which
  git -C "$repo" worktree add -q --detach "$src" "$c"
  cmake -S "$src" -B "$b" -DCMAKE_BUILD_TYPE=Release >"$work/$which.log" 2>&1
  for part in magrains rest; do
    target=(); [ $part = magrains ] && target=(--target magrains)
    /usr/bin/time -o "$work/time" -f "%e %U %S" cmake --build "$b" -j"$jobs" "${target[@]}" >>"$work/$which.log" 2>&1 ||
      { echo "bench-build: building $c failed: $(tail -n 3 "$work/$which.log")" >&2; exit 1; }
    read -r wall user sys <"$work/time"
    awk -v w="$which" -v c="$(git -C "$repo" rev-parse --short "$c")" -v p="$part" -v e="$wall" -v u="$user" -v s="$sys" -v l="$(cut -d' ' -f1 /proc/loadavg)" \
      'BEGIN { printf "%s %s %-8s wall %7.1f s  CPU %7.1f s  (load %s)\n", w, c, p, e, u + s, l }'
  done
done

#!/usr/bin/env bash
# Checks `cmake --install`: the executable, the library, its headers and a CMake package land
# under a prefix, with no path of the build machine in them; an outside project
# (tests/install/consumer: find_package(magrains), magrains::magrains) builds against the
# installed package through the layers that run scenes alone (COMPONENTS run, magrains::run:
# neither libpng, FreeType nor Cairo is looked for or linked, and no GL or FFmpeg header is
# needed), runs a scene and gets the analysis the installed `magrains run` writes for the same
# scene; the layers' own headers (GL and FFmpeg entry points) are not installed; and the installed binary finds its fonts at run time through
# MAGRAINS_FONT_DIR (a copy elsewhere works, a wrong folder is named in the error); and the
# Python module, when built, lands under PREFIX/lib/python3.X/dist-packages and imports from there.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
BUILD=$(realpath "$1")
SRC=$(realpath "$2")
work=$(mktemp -d /tmp/magrains-install-test.XXXXXX)
failed=1
trap '[ "$failed" = 0 ] && rm -rf "$work" || echo "install_test: files kept in $work" >&2' EXIT
fail() { echo "install_test: FAIL: $*" >&2; exit 1; }

prefix=$work/prefix
cmake --install "$BUILD" --prefix "$prefix" >"$work/install.log" || fail "cmake --install: $(tail -n 3 "$work/install.log")"
for f in bin/magrains lib/libmagrains_core.a lib/libmagrains_model.a lib/libmagrains_run.a lib/libmagrains_render.a \
  lib/libmagrains_video.a lib/libmagrains_tools.a include/magrains/run/run_scene.hpp include/magrains/analysis/analysis.hpp \
  include/magrains/render/gl/renderer.hpp lib/cmake/magrains/magrainsConfig.cmake lib/cmake/magrains/magrainsConfigVersion.cmake; do
  [ -s "$prefix/$f" ] || fail "$f not installed"
done
[ ! -e "$prefix/include/magrains/cli" ] || fail "the command line's own headers were installed"
for f in render/gl/gl_api.hpp render/gl/shader_program.hpp video/av_api.hpp physics/box2d_timers.hpp; do
  [ ! -e "$prefix/include/magrains/$f" ] || fail "the internal header $f was installed"
done
# No installed header includes GL, FFmpeg, Box2D or Eigen: an outside project needs none of theirs.
bad=$(grep -rlE '#include <(GL/|lib(avcodec|avformat|avutil|swscale)/|box2d/|Eigen/)' "$prefix/include/magrains" || true)
[ -z "$bad" ] || fail "installed headers include GL, FFmpeg, Box2D or Eigen headers: $bad"
leaks=$(grep -rlaF -e "$SRC" -e "$BUILD" "$prefix" || true)
[ -z "$leaks" ] || fail "a path of the build machine ($SRC or $BUILD) is in: $leaks"

cmake -S "$SRC/tests/install/consumer" -B "$work/consumer" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" >"$work/consumer.log" 2>&1 || fail "configuring the outside project: $(tail -n 5 "$work/consumer.log")"
cmake --build "$work/consumer" -j2 >>"$work/consumer.log" 2>&1 || fail "building the outside project: $(tail -n 5 "$work/consumer.log")"
got=$("$work/consumer/consumer") || fail "the outside project failed to run"
drawing=$({ grep -ohE 'cairo|freetype|libpng|OSMesa|avcodec|avformat|swscale' "$work/consumer/CMakeCache.txt" \
  "$work/consumer/CMakeFiles/consumer.dir/link.txt" || true; } | sort -u | tr '\n' ' ')
[ -z "$drawing" ] || fail "the outside project that only runs scenes found or linked: $drawing"

"$prefix/bin/magrains" run --set scene.n_grains=30 --set scene.arena_diameter_d=14 --set propulsion.t_off_s=0.5 \
  --out "$work/run" 2>/dev/null || fail "the installed magrains run failed"
want=$(python3 -c 'import json, sys
a = json.load(open(sys.argv[1]))["analysis"]
print(a["cluster_count"], a["edge_count"], repr(a["mean_degree"]))' "$work/run/summary.json")
# The same three figures: printed with 17 digits by the consumer, by Python's repr from JSON.
got_norm=$(python3 -c 'import sys; c, e, k = sys.argv[1:]; print(c, e, repr(float(k)))' $got)
[ "$got_norm" = "$want" ] || fail "the outside project's analysis ($got) differs from magrains run's ($want)"

# The Python module (when built): under PREFIX/lib/python3.X/dist-packages, imported from there
# through PYTHONPATH (docs/python.md), it runs the same scene to the same figures.
if [ -d "$BUILD/python/magrains" ]; then
  py=$(grep -oP '^MAGRAINS_PYTHON:FILEPATH=\K.*' "$BUILD/CMakeCache.txt")
  pydir=$(ls -d "$prefix"/lib/python3*/dist-packages 2>/dev/null | head -n 1)
  [ -n "$pydir" ] && [ -f "$pydir/magrains/__init__.py" ] || fail "the Python module was not installed under $prefix/lib/python3.X/dist-packages"
  got_py=$(cd "$work" && PYTHONPATH=$pydir "$py" -c 'import magrains
a = magrains.run(magrains.config(overrides={"scene.n_grains": 30, "scene.arena_diameter_d": 14, "propulsion.t_off_s": 0.5})).analysis
print(a["cluster_count"], a["edge_count"], repr(a["mean_degree"]))' 2>"$work/python.err") ||
    fail "the installed Python module failed: $(tail -n 3 "$work/python.err")"
  [ "$got_py" = "$want" ] || fail "the installed Python module's analysis ($got_py) differs from magrains run's ($want)"
fi

mkdir "$work/fonts"
cp /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf /usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf \
  /usr/share/fonts/truetype/dejavu/DejaVuSans-Oblique.ttf "$work/fonts/"
MAGRAINS_FONT_DIR=$work/fonts "$prefix/bin/magrains" render "$work/run" --out "$work/a.png" 2>"$work/render.err" ||
  fail "render with MAGRAINS_FONT_DIR=$work/fonts: $(cat "$work/render.err")"
[ -s "$work/a.png" ] || fail "render wrote no picture"
if MAGRAINS_FONT_DIR=$work/no-fonts "$prefix/bin/magrains" render "$work/run" --out "$work/b.png" 2>"$work/render.err"; then
  fail "render with MAGRAINS_FONT_DIR naming an empty place succeeded: the variable is not used"
fi
grep -qF "$work/no-fonts/DejaVuSans" "$work/render.err" || fail "the font error does not name MAGRAINS_FONT_DIR's folder: $(cat "$work/render.err")"

failed=0
echo "install_test: PASS (outside project: $got)"

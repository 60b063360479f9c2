#!/usr/bin/python3
"""media/ is what the current build makes: scripts/remake-media.py remakes every entry made
from committed inputs into a scratch folder (the figures of the sweeps from their committed
tables, the panels, gallery, movie and poster re-simulated), and each file must match the
committed one: pictures within the tolerances of `magrains check` (image_diff), the movie's
first, quarter and last frames as decoded the same way (its bytes depend on the libx264
build, what a viewer sees does not), the plotted data (.dat) and gnuplot scripts (.gp) byte
for byte. A failure names each file
that fell behind and says how to remake media/.
usage: media_fresh_test.py MAGRAINS IMAGE_DIFF SOURCE_DIR"""
import filecmp
import importlib.util
import os
import subprocess
import sys
import tempfile

magrains, image_diff, source = sys.argv[1:4]
spec = importlib.util.spec_from_file_location("remake_media", os.path.join(source, "scripts", "remake-media.py"))
remake = importlib.util.module_from_spec(spec)
spec.loader.exec_module(remake)

stale = []
with tempfile.TemporaryDirectory(prefix="media-fresh-") as out:
    r = subprocess.run([sys.executable, os.path.join(source, "scripts", "remake-media.py"), magrains, "--out", out],
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"media_fresh_test: FAIL: remake-media.py exited {r.returncode}: {r.stderr.strip()}")
    checked = 0
    for name, files, _ in remake.ENTRIES:
        for f in files:
            made, committed = os.path.join(out, f), os.path.join(source, "media", f)
            checked += 1
            if not os.path.isfile(committed):
                stale.append(f"{f}: not committed")
            elif f.endswith(".png") or f.endswith(".mp4"):
                movie = ["--mp4"] if f.endswith(".mp4") else []
                d = subprocess.run([image_diff] + movie + [made, committed], capture_output=True, text=True)
                if d.returncode != 0:
                    stale.append(f"{f}: {d.stdout.strip() or d.stderr.strip()}")
            elif not filecmp.cmp(made, committed, shallow=False):
                stale.append(f"{f}: differs from what the build writes")
if stale:
    print("media_fresh_test: FAIL: media/ has fallen behind the build "
          "(remake it: scripts/remake-media.py build/magrains):\n  " + "\n  ".join(stale))
    sys.exit(1)
print(f"media_fresh_test: PASS ({checked} files match what the build makes)")

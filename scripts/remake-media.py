#!/usr/bin/env python3
"""Remakes media/ from the current build: every picture, movie and figure of the repository,
each by the command recorded here (docs/figures.md, "Where the media come from").

  remake-media.py MAGRAINS [--out DIR] [--list]

MAGRAINS is the binary (build/magrains). Without --out the files are written into media/;
with --out DIR into DIR (the test `media_fresh` does that and compares DIR with media/:
pictures within the check tolerances, data and scripts byte for byte). Every command runs
in a scratch folder, so that no run folder of an earlier build is reused. Every entry is made
from committed inputs (the tables of sweeps in media/, configs), never from a folder under
out/, so what it makes depends on the repository and the build alone. --list prints the
entries and exits.
"""
import glob
import os
import shutil
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# (name, files written into the output folder, command).
# In commands, {out} is the output folder, {repo} the repository, {work} the scratch folder.
ENTRIES = [
    ("Figure 3, the clean model", ["fig3.png", "fig3.dat", "fig3.png.gp", "cluster-sizes.png", "cluster-sizes.dat",
                                   "cluster-sizes.png.gp"],
     ["plot", "{repo}/media/fig3-aggregate.csv", "--out", "{out}/fig3.png", "--sizes",
      "{repo}/media/cluster-sizes-aggregate.csv", "--clusters", "{out}/cluster-sizes.png", "--heading", "The clean model"]),
    ("Figure 3, the authors' model at P = 10", ["fig3-authors.png", "fig3-authors.dat", "fig3-authors.png.gp",
                                                "cluster-sizes-authors.png", "cluster-sizes-authors.dat",
                                                "cluster-sizes-authors.png.gp"],
     ["plot", "{repo}/media/fig3-authors-aggregate.csv", "--out", "{out}/fig3-authors.png", "--sizes",
      "{repo}/media/cluster-sizes-authors-aggregate.csv", "--clusters", "{out}/cluster-sizes-authors.png",
      "--heading", "The authors' model, P = 10"]),
    ("the style sheet", ["style-sheet.png", "style-sheet.dat", "style-sheet.png.gp"],
     ["plot", "--style-sheet", "{out}/style-sheet.png"]),
    ("the panel at mu_1/mu_2 = 1 (12 runs)", ["panel-mu1.png"],
     ["panel", "{repo}/configs/panels/fig1.toml", "--out", "{out}/panel-mu1.png", "--runs", "{work}/fig1"]),
    ("the panel at mu_1/mu_2 = 5 (12 runs)", ["panel-mu5.png"],
     ["panel", "{repo}/configs/panels/fig2.toml", "--out", "{out}/panel-mu5.png", "--runs", "{work}/fig2"]),
    ("the gallery of the panels' runs", ["gallery.png"],
     ["gallery", "{work}/fig1/*", "{work}/fig2/*", "--width", "page", "--out", "{out}/gallery.png"]),
    ("the movie of the default scene and its poster", ["assembly.mp4", "assembly-poster.png"],
     ["movie", "--color", "cluster", "--out", "{out}/assembly.mp4", "--poster", "{out}/assembly-poster.png"]),
    ("the four mixtures over time", ["series-mu5.png", "series-mu5.dat", "series-mu5.png.gp"],
     ["plot", "{repo}/media/series-mu5-series-aggregate.csv", "--out", "{out}/series-mu5.png"]),
    ("Figure 3 over P", ["fig3-calib-period.png", "fig3-calib-period.dat", "fig3-calib-period.png.gp"],
     ["plot", "{repo}/media/calib-period-aggregate.csv", "--out", "{out}/fig3-calib-period.png", "--no-clusters"]),
]
# Files of media/ that are inputs or results of sweeps, not remade by a command here.
INPUTS = ["fig3-aggregate.csv", "fig3-authors-aggregate.csv", "cluster-sizes-aggregate.csv",
          "cluster-sizes-authors-aggregate.csv", "series-mu5-series-aggregate.csv", "calib-period-aggregate.csv",
          "fig3-authors-claims.csv", "fig3-clean-claims.csv", "calib-aggregate.csv", "authors-program-runs.csv",
          "authors-preset-results.csv", "authors-program-box2d24-wall.csv", "polygon-skin-aggregate.csv",
          "panel-calib-period.png", "authors-program-p5-runs.csv", "authors-p5-lean-results.csv",
          "authors-p5-preset-results.csv", "p-scan-claims.csv", "authors-p5-dd-claims.csv"]


def fail(msg):
    print(f"remake-media: {msg}", file=sys.stderr)
    sys.exit(2)


def expand(arg, out, work):
    a = arg.replace("{out}", out).replace("{repo}", REPO).replace("{work}", work)
    return sorted(glob.glob(a)) if "*" in a else [a]


def main(argv):
    if not argv or argv[0].startswith("-"):
        fail("usage: remake-media.py MAGRAINS [--out DIR] [--list]")
    magrains = os.path.abspath(argv[0])
    out = os.path.join(REPO, "media")
    rest = argv[1:]
    if "--list" in rest:
        for name, files, _ in ENTRIES:
            print(f"{name}: {', '.join(files)}")
        return 0
    if rest[:1] == ["--out"] and len(rest) == 2:
        out = os.path.abspath(rest[1])
    elif rest:
        fail(f"unknown arguments {' '.join(rest)}")
    if not os.access(magrains, os.X_OK):
        fail(f"{magrains}: not an executable")
    os.makedirs(out, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="remake-media-") as work:
        for name, files, command in ENTRIES:
            args = [a for arg in command for a in expand(arg, out, work)]
            print(f"remake-media: {name}: magrains {' '.join(args)}", file=sys.stderr)
            r = subprocess.run([magrains] + args, cwd=work, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            if r.returncode != 0:
                fail(f"{name}: magrains {' '.join(args)} exited {r.returncode}: {r.stderr.strip().splitlines()[-1:]}")
            missing = [f for f in files if not os.path.isfile(os.path.join(out, f))]
            if missing:
                fail(f"{name}: did not write {', '.join(missing)}")
    print(f"remake-media: wrote {out} ({len(ENTRIES)} entries)",
          file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

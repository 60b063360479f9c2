#!/usr/bin/env python3
"""Tests of scripts/authors-compare.py, the distribution comparison with the authors' program.

1. metrics: a hand-made final.xvc (the authors' output format) of a type-1 disk with two
   type-2 disks touching it on either side, a lone type-2 disk, and a type-1 disk outside the
   arena, is converted and analysed by `magrains analyse`: <k_1> = (2 + 0)/2 = 1 exactly,
   <k_2> = (1 + 1 + 0)/3, 3 clusters with the largest of 3, 2 monomers of 3 clusters, the
   Box2D contact lists giving the same <k_1> (the wall id -100 dropped), 1 grain outside.
2. welch (scripts/two_sample.py): the two-sided p of Welch's t test against known values of Student's t
   (t = 2.1009, 18 dof: p = 0.05; t = 1, large dof: p = 0.3173), within 1e-3; the paired t
   of differences 1, 1, 2 is 4 (2 dof, p = 0.0572); Holm's
   correction of the smallest of 3 p values is 3 p.
3. table: two samples differing by 10 standard errors are flagged (|t| > 2, "**"), two equal
   samples are not, and the family-wise verdict (Holm) and the pooled one (Stouffer's z
   per figure and group of points) say so.
4. timeline: the same snapshot on both sides (an authors' xvc, and the magrains trajectory
   frame the converter makes of it) gives equal means and t = 0 for each figure; the
   kinetic energy of a disk at v = (0.1, 0.2) m/s, omega = 1 rad/s is
   (pi/4)/2 (0.1^2 + 0.2^2 + 1/8) J, within 1e-12.
5. ablation: a variant whose <k_1> is 1.0 above the preset's shows the shift +1.000 and is
   flagged against the program, and the family-wise verdict finds a difference; one equal to
   the program is not flagged and no difference is found; equal CPU gives 1.00; with
   `--base`, the variants after it are paired with that base instead (shift 0 against
   itself, -1.000 for the other).
usage: authors_compare_test.py MAGRAINS_BINARY SCRIPTS_DIR
"""
import csv
import io
import math
import os
import sys
import tempfile
from contextlib import redirect_stdout

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from script_check import check, failures, load_script  # noqa: E402

magrains, scripts = sys.argv[1], sys.argv[2]
ac = load_script(scripts, "authors-compare.py", "authors_compare")


XVC = """  #id       xc       yc      ang       xv       yv     angV  t nc c1 c2 ...
    5    0.000    0.000    0.100    0.000    0.000    0.000  1 2 4 3
    4    0.998    0.000    0.000    0.000    0.000    0.000  2 1 5
    3   -0.998    0.000    0.000    0.000    0.000    0.000  2 2 5 -100
    2    5.000    5.000    0.000    0.000    0.000    0.000  2 0
    1   30.000    0.000    0.000    0.000    0.000    0.000  1 0
"""

with tempfile.TemporaryDirectory() as d:
    run = os.path.join(d, "runs", "DD-mu3-n12", "seed7")
    os.makedirs(run)
    open(os.path.join(run, "final.xvc"), "w").write(XVC)
    open(os.path.join(run, "cpu_seconds"), "w").write("1.5\n")
    out = os.path.join(d, "authors.csv")
    ac.metrics(magrains, os.path.join(d, "runs"), out)
    rows = list(csv.DictReader(open(out)))
    check(len(rows) == 1, f"one run read (got {len(rows)})")
    r = rows[0]
    check((r["mixture"], float(r["dipole_ratio"]), int(r["n_type1"]), int(r["seed"])) == ("DD", 3.0, 2, 7),
          f"point and seed from the folder names (got {r})")
    check(abs(float(r["k1"]) - 1.0) < 1e-12, f"<k_1> = 1 (got {r['k1']})")
    check(abs(float(r["k2"]) - 2 / 3) < 1e-9, f"<k_2> = 2/3 (got {r['k2']})")
    check(int(r["cluster_count"]) == 3 and int(r["largest_cluster"]) == 3, f"3 clusters, largest 3 (got {r})")
    check(abs(float(r["monomer_fraction"]) - 2 / 3) < 1e-9, f"monomer fraction 2/3 (got {r['monomer_fraction']})")
    check(abs(float(r["k1_box2d_contacts"]) - 1.0) < 1e-12, f"Box2D contact <k_1> = 1 (got {r['k1_box2d_contacts']})")
    check(int(r["outside_arena"]) == 1, f"one grain outside the arena (got {r['outside_arena']})")

two_sample = sys.modules["two_sample"]  # loaded by authors-compare.py from SCRIPTS_DIR
check(abs(ac.welch([0, 0], [0, 0])[1] - 1.0) < 1e-12, "equal constant samples: p = 1")
check(abs(two_sample.t_sf2(2.1009, 18) - 0.05) < 1e-3, "t = 2.1009, 18 dof: p = 0.05")
check(abs(two_sample.t_sf2(1.0, 1e6) - 0.3173) < 1e-3, "t = 1, large dof: p = 0.3173")
check(abs(two_sample.paired([1, 2, 4], [0, 1, 2])[0] - 4.0) < 1e-12 and
      abs(two_sample.paired([1, 2, 4], [0, 1, 2])[1] - 0.0572) < 1e-3, "paired: differences 1, 1, 2: t = 4, 2 dof: p = 0.0572")
check(abs(two_sample.holm_min([0.01, 0.5, 0.9]) - 0.03) < 1e-12, "Holm: smallest of 3 p values 0.01 -> 0.03")

with tempfile.TemporaryDirectory() as d:
    def write(name, k1s, k1_column):
        """A table with the authors' columns (k1, k2, k) or the sweep's (k1_mean, ...)."""
        p = os.path.join(d, name)
        cols = ["k1", "k2", "k"] if k1_column == "k1" else ["k1_mean", "k2_mean", "k_mean"]
        with open(p, "w") as f:
            f.write("mixture,dipole_ratio,n_type1,seed," + ",".join(cols + ac.FIGURES[3:]) + ",cpu_seconds\n")
            for i, k in enumerate(k1s):
                f.write(f"DD,5,15,{i + 1},{k},0.1,0.2,200,5,0.9,2.0\n")
        return p
    theirs = write("a.csv", [1.0, 1.1, 0.9, 1.0], "k1")
    same = write("b.csv", [1.05, 0.95, 1.0, 1.0], "k1_mean")
    far = write("c.csv", [2.0, 2.1, 1.9, 2.0], "k1_mean")
    for path, flagged in ((same, False), (far, True)):
        buf = io.StringIO()
        with redirect_stdout(buf):
            ac.table(theirs, [path])
        k1_line = [l for l in buf.getvalue().splitlines() if "<k_1>" in l and l.startswith("| DD mu")]
        check(len(k1_line) == 1, f"one <k_1> row in the table ({buf.getvalue()!r})")
        check(len(k1_line) == 1 and ("**" in k1_line[0]) == flagged,
              f"{'flagged' if flagged else 'not flagged'}: {k1_line}")
        family = [l for l in buf.getvalue().splitlines() if "Holm-corrected" in l and not l.startswith("Pooled")]
        pooled = [l for l in buf.getvalue().splitlines() if l.startswith("Pooled: ")]
        check(len(pooled) == 1 and ("a difference" in pooled[0]) == flagged,
              f"pooled (Stouffer) verdict {'a difference' if flagged else 'no difference'}: {pooled}")
        check(len(family) == 1 and ("a difference" in family[0]) == flagged,
              f"family-wise verdict {'a difference' if flagged else 'no difference'}: {family}")

    buf = io.StringIO()
    with redirect_stdout(buf):
        ac.ablation(theirs, same, [f"near={same}", f"far={far}"])
    rows = {l.split(" |")[0].strip("| ").split(" (")[0]: l for l in buf.getvalue().splitlines() if " mu 5," in l}
    check(set(rows) == {"near", "far"}, f"one row per variant ({buf.getvalue()!r})")
    check("+0.000 (" in rows.get("near", "") and "*" not in rows.get("near", ""), f"near: no shift, not flagged: {rows}")
    check("+1.000 (" in rows.get("far", "") and "*" in rows.get("far", ""), f"far: shift +1.000, flagged: {rows}")
    verdicts = {l.split("**")[1]: l for l in buf.getvalue().splitlines() if l.startswith("- **")}
    check("against the program, " in verdicts.get("far", "") and "(a difference" in verdicts.get("far", ""),
          f"far: a family-wise difference from the program: {verdicts}")
    check("(a difference" not in verdicts.get("near", "x(a difference"), f"near: no family-wise difference: {verdicts}")
    check(rows.get("far", "").rstrip().endswith("| 1.00 |"), f"equal CPU: ratio 1.00: {rows}")

    # With --base, the variants after it are paired with that base: "far" against itself
    # shifts by nothing, "near" against "far" by -1.000.
    buf = io.StringIO()
    with redirect_stdout(buf):
        ac.ablation(theirs, same, ["--base", f"farbase={far}", f"far={far}", f"near={same}"])
    rows = {l.split(" |")[0].strip("| ").split(" (")[0]: l for l in buf.getvalue().splitlines() if " mu 5," in l}
    check("+0.000 (" in rows.get("far", "") and "against farbase" in rows.get("far", ""),
          f"--base: far against itself: no shift, the base named: {rows}")
    check("-1.000 (" in rows.get("near", ""), f"--base: near against far: -1.000: {rows}")
    verdicts = [l for l in buf.getvalue().splitlines() if l.startswith("- **")]
    check(all("of farbase's" in l and "against farbase, " in l for l in verdicts) and len(verdicts) == 2,
          f"--base: the verdicts name the base: {verdicts}")

with tempfile.TemporaryDirectory() as d:
    moving = XVC.replace("    5    0.000    0.000    0.100    0.000    0.000    0.000",
                         "    5    0.000    0.000    0.100    0.100    0.200    1.000")
    theirs, ours = os.path.join(d, "authors"), os.path.join(d, "magrains")
    for seed in (1, 2):
        run = os.path.join(theirs, "DD-mu5-n115", f"seed{seed}")
        os.makedirs(run)
        for name in ("final.xvc", "xvc_000000.xvc"):
            open(os.path.join(run, name), "w").write(moving)
        folder = os.path.join(ours, f"DD_mu5_phi0.053_seed{seed:02d}")
        os.makedirs(folder)
        open(os.path.join(folder, "summary.json"), "w").write("{}\n")
        frame = ac.xyz_text(ac.read_xvc(os.path.join(run, "final.xvc")), "DD", 5.0)
        open(os.path.join(folder, "trajectory.xyz"), "w").write(frame)
    ke = ac.kinetic_energy_J(ac.read_xvc(os.path.join(theirs, "DD-mu5-n115", "seed1", "final.xvc")), "DD")
    expect = math.pi / 8 * (0.1 ** 2 + 0.2 ** 2 + 0.125)
    check(abs(ke - expect) < 1e-12, f"kinetic energy {ke} = {expect}")
    buf = io.StringIO()
    with redirect_stdout(buf):
        ac.timeline(magrains, theirs, ours)
    rows = [l for l in buf.getvalue().splitlines() if l.startswith("| 0 |")]
    check(len(rows) == 1, f"one row, at t = 0 ({buf.getvalue()!r})")
    cells = rows[0].split(" | ") if rows else []
    check(len(cells) == 8 and cells[3] == "2.00 \\| 2.00" and cells[4] == "+0.00" and cells[6] == "+0.00",
          f"2 clusters with type-1 grains on both sides, t = 0: {cells}")

print("authors_compare_test:", "FAILED" if failures else "ok", f"({len(failures)} failures)")
sys.exit(1 if failures else 0)

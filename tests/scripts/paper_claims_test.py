#!/usr/bin/env python3
"""Tests of scripts/paper-claims.py, the paper's claims checked on a Figure 3 sweep.

1. collect: a run whose summary.json holds a linear cluster of 4 grains (2 of type 1), a
   dimer (1 of type 1) and 4 monomers (1 of type 1) gives, weighted by grains (10 in all),
   0.4 linear, 0.2 dimer, 0.4 monomer, a mean cluster size per grain of (16 + 4 + 4)/10 =
   2.4, and 2 of its 4 type-1 grains alone in their cluster (0.5), exactly (to 6 digits).
2. check: on a made-up grid (4 mixtures x mu 1..5 x phi 0.053, 0.333, 1 x 3 seeds) where
   <k_1> = 3 + 0.5 (mu - 1) for DD, TD and DT and a constant 3 for TT, with seed noise of
   +-0.01, "<k_1> grows with mu at phi 0.053" holds for 3 of 4 mixtures ("in part (3/4)"),
   "TT and DT never above 4" holds in part (TT does, DT reaches 5: "in part (1/2)") and "TD nearly 3 at mu 1" holds (3.0);
   the last row counts the 21 verdicts of the rows above it.
3. check refuses a grid with a missing point, naming the file.
4. pscan: on made-up DD runs at P = 4 and 5 (10 seeds, seed noise +-0.01) where P = 5 has
   <k_1> 3.0 -> 6.0 from mu 1 to 5 at phi 0.053 and 2.5 -> 2.0 at phi 1, and P = 4 the same
   but rising at phi 1 (2.5 -> 3.0), P = 5 scores one statement more ("reversed at phi 1")
   and is named best; a copy of P = 5 as P = 6 with <k_1>(mu 5) = 5.6 ties it on score and
   loses on the tie-break distance (0.16 against 0); a P whose point lacks seed 10 is refused.
   collect carries a sweep's extra-axis column (propulsion.period_steps) into its rows.
usage: paper_claims_test.py SCRIPTS_DIR
"""
import csv
import io
import json
import os
import sys
import tempfile
from contextlib import redirect_stdout

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from script_check import check, failures, load_script  # noqa: E402

scripts = sys.argv[1]
pc = load_script(scripts, "paper-claims.py", "paper_claims")


def result_row(mix, mu, phi, seed, k1):
    return {"mixture": mix, "dipole_ratio": mu, "mix_ratio": phi, "seed": seed, "n_type1": 15, "k1_mean": k1,
            "contacts": 10, "mixed_contacts": 10, "cluster_count": 6, "largest_cluster": 4,
            "psi4_local": 0.5, "psi6_local": 0.5, "run": f"{mix}_mu{mu}_phi{phi}_seed{seed:02d}"}


with tempfile.TemporaryDirectory() as d:
    clusters = ([{"size": 4, "n_type1": 2, "shape": "linear"}, {"size": 2, "n_type1": 1, "shape": "dimer"}]
                + [{"size": 1, "n_type1": int(i == 0), "shape": "monomer"} for i in range(4)])
    row = result_row("DD", 1, 0.053, 1, 1.0)
    os.makedirs(os.path.join(d, "runs", row["run"]))
    with open(os.path.join(d, "runs", row["run"], "summary.json"), "w") as f:
        json.dump({"analysis": {"clusters": clusters}}, f)
    with open(os.path.join(d, "results.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, list(row), lineterminator="\n")
        w.writeheader()
        w.writerow(row)
    pc.collect(os.path.join(d, "results.csv"), os.path.join(d, "runs"), os.path.join(d, "claims.csv"))
    with open(os.path.join(d, "claims.csv"), newline="") as f:
        got = next(csv.DictReader(f))
    expect = {"grains_linear": 0.4, "grains_dimer": 0.2, "grains_monomer": 0.4, "grains_globular": 0.0,
              "cluster_size_by_grain": 2.4, "type1_alone": 0.5}
    for k, v in expect.items():
        check(abs(float(got[k]) - v) < 1e-6, f"collect: {k} = {v} (got {got[k]})")

    rows = []
    for mix in pc.MIXTURES:
        for mu in range(1, 6):
            for phi in (0.053, 0.333, 1.0):
                for seed, noise in ((1, -0.01), (2, 0.0), (3, 0.01)):
                    k1 = (3.0 if mix == "TT" else 3 + 0.5 * (mu - 1)) + noise
                    r = {k: v for k, v in result_row(mix, mu, phi, seed, k1).items() if k != "run"}
                    r.update({c: 0.2 for c in pc.COLUMNS if c.startswith("grains_")})
                    r.update({"cluster_size_by_grain": 2.0, "type1_alone": 0.8})
                    rows.append(r)
    grid = os.path.join(d, "grid.csv")
    with open(grid, "w", newline="") as f:
        w = csv.DictWriter(f, pc.COLUMNS, lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    buf = io.StringIO()
    with redirect_stdout(buf):
        pc.check([f"m={grid}"])
    lines = {l.split(" | ")[0].lstrip("| "): l for l in buf.getvalue().splitlines()}
    check(lines.get("1 <k_1> grows with mu at phi 0.053", "").rstrip().endswith("| in part (3/4) |"),
          f"grows at 0.053: in part (3/4): {lines.get('1 <k_1> grows with mu at phi 0.053')}")
    check(lines.get("3 TT and DT never above 4", "").rstrip().endswith("| TT 3.00; DT 5.00 | in part (1/2) |"),
          f"TT and DT never above 4: in part (1/2): {lines.get('3 TT and DT never above 4')}")
    check(lines.get("4 TD nearly 3 at phi 0.053, mu 1", "").rstrip().endswith("| 3.00 | holds |"),
          f"TD nearly 3: holds: {lines.get('4 TD nearly 3 at phi 0.053, mu 1')}")
    verdicts = [l.rstrip(" |").rsplit(" | ", 1)[1].split(" (")[0] for l in buf.getvalue().splitlines()[2:-1]]
    want = f"| {verdicts.count('holds')} / {verdicts.count('in part')} / {verdicts.count('fails')} | of {len(verdicts)} |"
    check(len(verdicts) == 21 and lines.get("all", "").endswith(want), f"the last row counts the verdicts {want}: {lines.get('all')}")

    with open(grid, "w", newline="") as f:
        w = csv.DictWriter(f, pc.COLUMNS, lineterminator="\n")
        w.writeheader()
        w.writerows(r for r in rows if not (r["mixture"] == "TT" and r["dipole_ratio"] == 2))
    err = io.StringIO()
    sys.stderr, saved = err, sys.stderr
    try:
        pc.check([f"m={grid}"])
        check(False, "a grid with missing points is refused")
    except SystemExit as e:
        check(e.code == 2 and "grid.csv: no runs at 3 points" in err.getvalue(),
              f"missing points refused naming the file: {err.getvalue()!r}")
    finally:
        sys.stderr = saved

    def dd_rows(period, k1_of):
        out = []
        for mu in (1, 3, 5):
            for phi in (0.053, 1.0):
                for seed in range(1, 11):
                    r = {k: v for k, v in result_row("DD", mu, phi, seed, k1_of(mu, phi) + 0.01 * (seed % 3 - 1)).items() if k != "run"}
                    r.update({c: 0.2 for c in pc.COLUMNS if c.startswith("grains_")})
                    r.update({"cluster_size_by_grain": 2.0, "type1_alone": 0.8, "propulsion.period_steps": period})
                    out.append(r)
        return out

    def k1_p5(mu, phi):
        return 3 + 0.75 * (mu - 1) if phi < 0.5 else 2.5 - 0.125 * (mu - 1)
    scan = os.path.join(d, "scan.csv")
    with open(scan, "w", newline="") as f:
        w = csv.DictWriter(f, pc.COLUMNS + ["propulsion.period_steps"], lineterminator="\n")
        w.writeheader()
        w.writerows(dd_rows(4, lambda mu, phi: k1_p5(mu, phi) if phi < 0.5 else 2.5 + 0.125 * (mu - 1)))
        w.writerows(dd_rows(5, k1_p5))
        w.writerows(dd_rows(6, lambda mu, phi: k1_p5(mu, phi) - (0.4 if (mu, phi) == (5, 0.053) else 0)))
    buf = io.StringIO()
    with redirect_stdout(buf):
        pc.pscan([scan])
    out = buf.getvalue()
    lines = {l.split(" | ")[0].lstrip("| "): l for l in out.splitlines()}
    check(lines.get("2 reversed at phi 1", "").startswith("| 2 reversed at phi 1 | fails: ") and
          " | holds: " in lines.get("2 reversed at phi 1", ""), f"pscan: reversed fails at P 4, holds at 5: {lines.get('2 reversed at phi 1')}")
    score = lines.get("score (statements that hold, of 10)", "")
    s4, s5, s6 = (int(x) for x in score.rstrip(" |").split(" | ")[1:])
    check(s5 == s4 + 1 and s6 == s5, f"pscan: P 5 scores one more than P 4, P 6 ties P 5: {score}")
    check("| 0.00 | 0.16 |" in lines.get("tie-break: (<k_1>(mu 1) - 3)^2 + (<k_1>(mu 5) - 6)^2 at phi 0.053", ""),
          f"pscan: tie-break distances: {out}")
    check("Best by the rule: P = 5 " in out, f"pscan: P = 5 named best: {out}")

    with open(scan, "w", newline="") as f:
        w = csv.DictWriter(f, pc.COLUMNS + ["propulsion.period_steps"], lineterminator="\n")
        w.writeheader()
        w.writerows(r for r in dd_rows(5, k1_p5) if not (r["seed"] == 10 and r["dipole_ratio"] == 3))
    err = io.StringIO()
    sys.stderr, saved = err, sys.stderr
    try:
        pc.pscan([scan])
        check(False, "pscan: a point without seed 10 is refused")
    except SystemExit as e:
        check(e.code == 2 and "P = 5: 9 runs at ('DD', 3.0, 0.053), need seeds 1 to 10" in err.getvalue(),
              f"pscan: missing seed refused: {err.getvalue()!r}")
    finally:
        sys.stderr = saved

    row = dict(result_row("DD", 1, 0.053, 1, 1.0))
    results = {**{k: row[k] for k in ("mixture", "dipole_ratio", "mix_ratio")}, "propulsion.period_steps": 4,
               **{k: v for k, v in row.items() if k not in ("mixture", "dipole_ratio", "mix_ratio")}}
    with open(os.path.join(d, "results.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, list(results), lineterminator="\n")
        w.writeheader()
        w.writerow(results)
    pc.collect(os.path.join(d, "results.csv"), os.path.join(d, "runs"), os.path.join(d, "claims.csv"))
    with open(os.path.join(d, "claims.csv"), newline="") as f:
        got = next(csv.DictReader(f))
    check(got.get("propulsion.period_steps") == "4", f"collect carries the extra axis: {got}")

print("paper_claims_test:", "FAILED" if failures else "ok")
sys.exit(1 if failures else 0)

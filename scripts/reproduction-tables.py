#!/usr/bin/env python3
"""Markdown tables of docs/reproduction.md and of its log docs/reproduction-log.md (the
calibration: period, periodshape, friction), from an aggregate.csv written by `magrains
sweep` or `magrains collect` (docs/sweeps.md). Nothing in those tables is typed by hand.

    scripts/reproduction-tables.py AGGREGATE.csv MODE

MODE: period      <k_1> of the DD calibration, one row per impulse period P and phi_1/phi_2
      periodshape cluster statistics of the same runs
      friction    <k_1>, Coulomb against the authors' seed base friction, min_time 0 and 100 s
      fig3        <k_1> of Figure 3: a table per phi_1/phi_2, a row per mixture
      fig3shape   cluster statistics of Figure 3 at phi_1/phi_2 = 1

Cells are "mean ± standard error (number of seeds)". Rows are picked by the extra-axis
columns propulsion.period_steps, physics.base_friction and stop.min_time_s; an empty
column, or none, means the scene default (P = 5, Coulomb, min_time 0): a sweep of one model
with no extra axis, such as configs/sweeps/fig3-authors.toml, gives the tables of that model.
"""
import csv
import os
import sys

# The authors' program's own runs (docs/reproduction.md section 0), beside the aggregate.
AUTHORS_RUNS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "media", "authors-program-runs.csv")


def authors_dd_rows():
    """<k_1> of the authors' program at the DD points: mean ± standard error (seeds)."""
    try:
        runs = list(csv.DictReader(open(AUTHORS_RUNS)))
    except OSError as e:
        sys.exit(f"reproduction-tables: {AUTHORS_RUNS}: {e.strerror}")
    out = []
    for n1, phi in ((15, "0.053"), (150, "1")):
        cells = []
        for mu in (1, 3, 5):
            k = [float(r["k1"]) for r in runs
                 if r["mixture"] == "DD" and int(r["n_type1"]) == n1 and float(r["dipole_ratio"]) == mu]
            if len(k) < 2:
                cells.append("-")
                continue
            m = sum(k) / len(k)
            se = (sum((x - m) ** 2 for x in k) / (len(k) - 1) / len(k)) ** 0.5
            cells.append("%.2f ± %.2f (%d)" % (m, se, len(k)))
        out.append((phi, cells))
    return out

COLUMN = {"P": "propulsion.period_steps", "fr": "physics.base_friction", "mt": "stop.min_time_s"}


def main(path, mode):
    rows = list(csv.DictReader(open(path)))

    def num(r, k):
        return float(r[k])

    def pick(mix, phi, mu, **extra):
        for r in rows:
            if r["mixture"] != mix or abs(num(r, "mix_ratio") - phi) > 1e-6 or abs(num(r, "dipole_ratio") - mu) > 1e-6:
                continue
            if all(r.get(COLUMN[k], "") in v for k, v in extra.items()):
                return r
        return None

    def cell(r, k="k1"):
        if r is None:
            return "-"
        se = r[k + "_se"]
        return "%.2f ± %s (%s)" % (num(r, k + "_mean"), "%.2f" % float(se) if se != "nan" else "-", r["n"])

    coulomb, seed = ("", "coulomb"), ("seed",)
    no_min_time = ("", "0")
    out = []
    if mode == "period":
        out += ["| P (steps) | F_imp/P in F_w | phi_1/phi_2 | mu=1 | mu=3 | mu=5 |", "|---|---|---|---|---|---|"]
        for P in ["1", "5", "10", "20"]:
            for phi in [0.053, 1.0]:
                cells = [cell(pick("DD", phi, mu, P=(P,), fr=coulomb, mt=no_min_time)) for mu in [1, 3, 5]]
                out.append("| %s | %.3f | %g | %s |" % (P, 5.41 / int(P), phi, " | ".join(cells)))
        for phi, k1 in authors_dd_rows():
            out.append("| the authors' program (section 0) | 0.541 | %s | %s |" % (phi, " | ".join(k1)))
    elif mode == "periodshape":
        out += ["| P | phi_1/phi_2 | mu | clusters | largest | monomer frac. | linear frac. | globular frac. |",
                "|---|---|---|---|---|---|---|---|"]
        for P in ["1", "5", "10", "20"]:
            for phi in [0.053, 1.0]:
                for mu in [1, 5]:
                    r = pick("DD", phi, mu, P=(P,), fr=coulomb, mt=no_min_time)
                    if r:
                        out.append("| %s | %g | %g | %.0f | %.1f | %.2f | %.2f | %.2f |" % (
                            P, phi, mu, num(r, "cluster_count_mean"), num(r, "largest_cluster_mean"),
                            num(r, "monomer_fraction_mean"), num(r, "frac_linear_mean"), num(r, "frac_globular_mean")))
    elif mode == "friction":
        out += ["| base friction | min_time (s) | phi_1/phi_2 | mu=1 | mu=3 | mu=5 |", "|---|---|---|---|---|---|"]
        for label, fr in [("coulomb", coulomb), ("seed", seed)]:
            for mt, mts in [("0", no_min_time), ("100", ("100",))]:
                for phi in [0.053, 1.0]:
                    cells = [cell(pick("DD", phi, mu, P=("10",), fr=fr, mt=mts)) for mu in [1, 3, 5]]
                    out.append("| %s | %s | %g | %s |" % (label, mt, phi, " | ".join(cells)))
    elif mode == "fig3":
        for phi in [0.053, 0.333, 1.0]:
            out += ["", "phi_1/phi_2 = %g" % phi, "", "| mixture | mu=1 | mu=2 | mu=3 | mu=4 | mu=5 |", "|---|---|---|---|---|---|"]
            for mix in ["DD", "TT", "DT", "TD"]:
                cells = [cell(pick(mix, phi, mu, P=("5", ""), fr=coulomb, mt=no_min_time)) for mu in [1, 2, 3, 4, 5]]
                out.append("| %s | %s |" % (mix, " | ".join(cells)))
    elif mode == "fig3shape":
        out += ["| mixture | mu_1/mu_2 | clusters | largest | monomer frac. | linear frac. | globular frac. | branched frac. | psi4 | psi6 | local psi4 | local psi6 |",
                "|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for mix in ["DD", "TT", "DT", "TD"]:
            for mu in [1, 3, 5]:
                r = pick(mix, 1.0, mu, P=("5", ""), fr=coulomb, mt=no_min_time)
                if r:
                    keys = ["cluster_count", "largest_cluster", "monomer_fraction", "frac_linear", "frac_globular",
                            "frac_branched", "psi4", "psi6", "psi4_local", "psi6_local"]
                    fmt = ["%.0f", "%.1f"] + ["%.2f"] * 8
                    out.append("| %s | %g | %s |" % (mix, mu, " | ".join(f % num(r, k + "_mean") for f, k in zip(fmt, keys))))
    else:
        sys.exit("reproduction-tables: unknown mode %r (period, periodshape, friction, fig3, fig3shape)" % mode)
    print("\n".join(out).strip("\n"))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    try:
        main(sys.argv[1], sys.argv[2])
    except OSError as e:
        sys.exit("reproduction-tables: %s: %s" % (sys.argv[1], e.strerror))
    except (KeyError, ValueError) as e:
        sys.exit("reproduction-tables: %s: not an aggregate.csv of magrains (%s: %s)" % (sys.argv[1], type(e).__name__, e))

#!/usr/bin/env python3
"""The paper's claims checked on a Figure 3 sweep, with numbers (docs/reproduction.md, "The paper
from the authors' model", prints the table).

  paper-claims.py collect RESULTS.csv RUNS_DIR OUT.csv [MAGRAINS]
      One row per run of a sweep (its --tables results.csv, its --out folder of run folders):
      the point, the seed, <k_1>, the contacts, and from each run's summary.json the figures
      the claims need that results.csv lacks: the fraction of grains (not of clusters) in
      monomers, dimers, globular, linear and branched clusters; the mean size of the cluster
      a grain is in (grain-weighted, sum of s^2 / N); the fraction of type-1 grains that are
      the only type-1 grain of their cluster. With MAGRAINS (a magrains binary) the clusters
      come from `MAGRAINS analyse --json` of each final state instead, so that a changed
      cluster classifier applies to old runs. Commit OUT.csv: `check` needs nothing else.
  paper-claims.py pscan [--seeds N] [P=]CLAIMS.csv...
      The scan of the impulse period P (docs/reproduction.md, "Which model made the paper's
      figures"): the DD statements that the six DD points decide, per P, with the score, the
      tie-break distance and the best P by the rule written there before the runs. A file
      with a propulsion.period_steps column is split by it; P=CLAIMS.csv names the P of a
      file without one. Only seeds 1 to N (default 10) are used, the same at every P.
  paper-claims.py check NAME=CLAIMS.csv...
      Prints the markdown table of the claims: per claim the measure, its value for every
      named model (mean over seeds, with the standard error where a comparison is made), and
      the verdict "holds", "in part" or "fails" by the rule written beside the claim; a last
      row counts each model's verdicts.

The claims are read as the paper writes them (Results and Conclusions):
  1  phi_1/phi_2 = 0.053: mainly monomers or dimers ("one grain of type 1 surrounded by grains
     of type 2"); <k_1> grows with mu_1/mu_2; the same tendency at 0.333.
  2  phi_1/phi_2 -> 1: the dependence on mu_1/mu_2 is reversed, "because clusters become larger
     but linear"; at mu_1/mu_2 = 1 "globular with a square arrangement". Larger means larger
     than at small phi_1/phi_2 ("Bigger clusters are obtained if this ratio is increased").
  3  DD can reach k_1 = 6; for TT and DT <k_1> is never greater than 4, DT varying least; for
     TT and DT <k_1> "remains roughly constant, independently of phi_1/phi_2 and mu_1/mu_2".
  4  TD, small phi_1/phi_2: <k_1> nearly 3 at mu_1/mu_2 = 1, rising sharply above 3; the disks
     attached to a triangle are not in contact with each other.
  5  mu_1/mu_2 -> 1: <k_1> next to 3 for all mixtures; -> 5: rises up to 6 (judged per phi).
A difference "grows" or "falls" when it exceeds two combined standard errors (Welch's t).
"""
import csv
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from two_sample import mean_se, welch

SHAPES = ["monomer", "dimer", "globular", "linear", "branched"]
MIXTURES = ["DD", "TT", "DT", "TD"]
RESULT_COLUMNS = ["mixture", "dipole_ratio", "mix_ratio", "seed", "n_type1", "k1_mean", "contacts",
                  "mixed_contacts", "cluster_count", "largest_cluster", "psi4_local", "psi6_local"]
COLUMNS = RESULT_COLUMNS + [f"grains_{s}" for s in SHAPES] + ["cluster_size_by_grain", "type1_alone"]
NEAR_3 = 0.5        # "nearly 3", "next to 3": within 3 +- 0.5
UP_TO_6 = 5.5       # "rises up to 6": a mean of at least 5.5
ROUGHLY_CONSTANT = 0.5  # "roughly constant": range of the point means at most 0.5


def fail(msg):
    print(f"paper-claims: {msg}", file=sys.stderr)
    sys.exit(2)


def read_csv(path):
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except OSError as e:
        fail(f"{path}: {e.strerror}")


def run_clusters(run_dir, magrains):
    """The cluster list of one run: its summary.json's, or a fresh analysis by MAGRAINS."""
    path = os.path.join(run_dir, "summary.json")
    try:
        if magrains:
            out = subprocess.run([magrains, "analyse", "--json", run_dir], capture_output=True, text=True)
            if out.returncode != 0:
                fail(f"{run_dir}: {out.stderr.strip()}")
            return json.loads(out.stdout)["clusters"]
        with open(path) as f:
            return json.load(f)["analysis"]["clusters"]
    except (OSError, ValueError, KeyError) as e:
        fail(f"{path}: {e}")


def extra_axes(results):
    """The sweep's extra-axis columns of a results.csv: those between mix_ratio and seed."""
    if not results:
        return []
    names = list(results[0])
    return names[names.index("mix_ratio") + 1:names.index("seed")]


def collect(results_csv, runs_dir, out_csv, magrains=None):
    rows = []
    results = read_csv(results_csv)
    axes = extra_axes(results)
    for r in results:
        clusters = run_clusters(os.path.join(runs_dir, r["run"]), magrains)
        n = sum(c["size"] for c in clusters)
        n1 = sum(c["n_type1"] for c in clusters)
        row = {k: r[k] for k in RESULT_COLUMNS + axes}
        for s in SHAPES:
            row[f"grains_{s}"] = f"{sum(c['size'] for c in clusters if c['shape'] == s) / n:.6g}"
        row["cluster_size_by_grain"] = f"{sum(c['size'] ** 2 for c in clusters) / n:.6g}"
        row["type1_alone"] = f"{sum(1 for c in clusters if c['n_type1'] == 1) / n1:.6g}" if n1 else "nan"
        rows.append(row)
    tmp = out_csv + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, COLUMNS + axes, lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, out_csv)
    print(f"paper-claims: wrote {out_csv} ({len(rows)} runs)", file=sys.stderr)


class Model:
    """One sweep's runs, grouped by point (mixture, mu_1/mu_2, phi_1/phi_2)."""

    def __init__(self, path, rows=None):
        self.points = {}
        for r in read_csv(path) if rows is None else rows:
            key = (r["mixture"], float(r["dipole_ratio"]), float(r["mix_ratio"]))
            self.points.setdefault(key, []).append(r)
        self.mus = sorted({k[1] for k in self.points})
        self.phis = sorted({k[2] for k in self.points})

    def values(self, mix, mu, phi, column):
        return [float(r[column]) for r in self.points.get((mix, mu, phi), [])]

    def mean(self, mix, mu, phi, column):
        v = self.values(mix, mu, phi, column)
        return mean_se(v)[0] if v else float("nan")

    def same_type_per_type1(self, mix, mu, phi):
        """Same-type contacts per type-1 grain (mean over seeds)."""
        rows = self.points.get((mix, mu, phi), [])
        if not rows:
            return float("nan")
        return sum((float(r["contacts"]) - float(r["mixed_contacts"])) / float(r["n_type1"]) for r in rows) / len(rows)


def trend(m, mix, phi, column="k1_mean"):
    """Welch's t of the value at the largest mu_1/mu_2 against the smallest."""
    t, _ = welch(m.values(mix, m.mus[-1], phi, column), m.values(mix, m.mus[0], phi, column))
    return t


def fmt_pair(m, mix, phi, column, dec=2):
    return f"{m.mean(mix, m.mus[0], phi, column):.{dec}f} -> {m.mean(mix, m.mus[-1], phi, column):.{dec}f}"


def verdict(oks):
    n = sum(oks)
    return "holds" if n == len(oks) else ("fails" if n == 0 else f"in part ({n}/{len(oks)})")


def claims(models, mixtures=MIXTURES, only=None):
    """Yields (claim, measure, {name: text}, {name: verdict}) rows; with `only`, just the
    claims named there (the others are not evaluated, so their points may be missing)."""
    lo, mid, hi = 0.053, 0.333, 1.0

    def row(claim, measure, per_model):
        if only is not None and claim not in only:
            return None
        texts, verdicts = {}, {}
        for name, m in models.items():
            texts[name], verdicts[name] = per_model(m)
        return claim, measure, texts, verdicts

    def per_mixture(m, text_of, ok_of):
        return "; ".join(f"{mix} {text_of(m, mix)}" for mix in mixtures), verdict([ok_of(m, mix) for mix in mixtures])

    yield row("1 mainly monomers or dimers at phi 0.053",
              "fraction of type-1 grains alone in their cluster, lowest over mu (> 0.5)",
              lambda m: per_mixture(m, lambda m, x: f"{min(m.mean(x, mu, lo, 'type1_alone') for mu in m.mus):.2f}",
                                    lambda m, x: min(m.mean(x, mu, lo, 'type1_alone') for mu in m.mus) > 0.5))
    for phi, label in ((lo, "0.053"), (mid, "0.333")):
        yield row(f"1 <k_1> grows with mu at phi {label}", "<k_1> at mu 1 -> 5 (t > 2)",
                  lambda m, phi=phi: per_mixture(m, lambda m, x: f"{fmt_pair(m, x, phi, 'k1_mean')} (t {trend(m, x, phi):+.0f})",
                                                 lambda m, x: trend(m, x, phi) > 2))
    yield row("2 reversed at phi 1", "<k_1> at mu 1 -> 5 (t < -2)",
              lambda m: per_mixture(m, lambda m, x: f"{fmt_pair(m, x, hi, 'k1_mean')} (t {trend(m, x, hi):+.0f})",
                                    lambda m, x: trend(m, x, hi) < -2))

    def larger(m, x):
        return welch(m.values(x, m.mus[-1], hi, "cluster_size_by_grain"), m.values(x, m.mus[-1], lo, "cluster_size_by_grain"))[0]
    yield row("2 larger at phi 1 (mu 5) than at phi 0.053",
              "grain-weighted mean cluster size, phi 0.053 -> 1 at mu 5 (t > 2)",
              lambda m: per_mixture(m, lambda m, x: f"{m.mean(x, m.mus[-1], lo, 'cluster_size_by_grain'):.1f} -> "
                                                     f"{m.mean(x, m.mus[-1], hi, 'cluster_size_by_grain'):.1f}",
                                    lambda m, x: larger(m, x) > 2))
    yield row("2 but linear at phi 1, mu 5",
              "grains in linear clusters, mu 1 -> 5 (rises, t > 2, and is the largest class at mu 5)",
              lambda m: per_mixture(m, lambda m, x: f"{fmt_pair(m, x, hi, 'grains_linear')} (t {trend(m, x, hi, 'grains_linear'):+.0f})",
                                    lambda m, x: trend(m, x, hi, "grains_linear") > 2 and
                                    max(SHAPES, key=lambda s: m.mean(x, m.mus[-1], hi, f"grains_{s}")) == "linear"))
    yield row("2 globular at phi 1, mu 1",
              "grains in globular clusters, mu 1 -> 5 (falls, t < -2)",
              lambda m: per_mixture(m, lambda m, x: f"{fmt_pair(m, x, hi, 'grains_globular')} (t {trend(m, x, hi, 'grains_globular'):+.0f})",
                                    lambda m, x: trend(m, x, hi, "grains_globular") < -2))
    yield row("2 square arrangement at phi 1, mu 1",
              "local psi_4 - psi_6 at mu 1 (> 0, t > 2)",
              lambda m: per_mixture(m, lambda m, x: f"{m.mean(x, m.mus[0], hi, 'psi4_local') - m.mean(x, m.mus[0], hi, 'psi6_local'):+.2f}",
                                    lambda m, x: welch(m.values(x, m.mus[0], hi, "psi4_local"),
                                                       m.values(x, m.mus[0], hi, "psi6_local"))[0] > 2))

    def point_means(m, x):
        return [m.mean(x, mu, phi, "k1_mean") for mu in m.mus for phi in m.phis]
    yield row("3 DD reaches k_1 = 6", "highest point mean of <k_1>; highest single run (mean >= 5.5)",
              lambda m: (f"{max(point_means(m, 'DD')):.2f}; {max(max(m.values('DD', mu, phi, 'k1_mean')) for mu in m.mus for phi in m.phis):.2f}",
                         verdict([max(point_means(m, "DD")) >= UP_TO_6])))
    yield row("3 TT and DT never above 4", "highest point mean of <k_1> (< 4)",
              lambda m: (f"TT {max(point_means(m, 'TT')):.2f}; DT {max(point_means(m, 'DT')):.2f}",
                         verdict([max(point_means(m, x)) < 4 for x in ("TT", "DT")])))

    def spread(m, x, phi):
        v = [m.mean(x, mu, phi, "k1_mean") for mu in m.mus]
        return max(v) - min(v)
    yield row("3 DT varies least", "range of <k_1> over mu, per phi (DT the smallest)",
              lambda m: ("; ".join(f"phi {phi:g}: " + ", ".join(f"{x} {spread(m, x, phi):.2f}" for x in MIXTURES) for phi in m.phis),
                         verdict([min(MIXTURES, key=lambda x: spread(m, x, phi)) == "DT" for phi in m.phis])))
    yield row("3 TT and DT roughly constant in phi and mu", f"range of <k_1> over all points (<= {ROUGHLY_CONSTANT})",
              lambda m: ("; ".join(f"{x} {max(point_means(m, x)) - min(point_means(m, x)):.2f}" for x in MIXTURES),
                         verdict([max(point_means(m, x)) - min(point_means(m, x)) <= ROUGHLY_CONSTANT for x in ("TT", "DT")])))
    yield row("4 TD nearly 3 at phi 0.053, mu 1", f"<k_1> (3 +- {NEAR_3})",
              lambda m: (f"{m.mean('TD', m.mus[0], lo, 'k1_mean'):.2f}", verdict([abs(m.mean("TD", m.mus[0], lo, "k1_mean") - 3) <= NEAR_3])))

    def steps(m):
        v = [m.mean("TD", mu, lo, "k1_mean") for mu in m.mus]
        return [b - a for a, b in zip(v, v[1:])]
    yield row("4 TD rises sharply above mu 3", "<k_1> steps between successive mu (the steps above 3 the largest)",
              lambda m: (", ".join(f"{s:+.2f}" for s in steps(m)),
                         verdict([min(s for mu, s in zip(m.mus[1:], steps(m)) if mu > 3) >
                                  max(s for mu, s in zip(m.mus[1:], steps(m)) if mu <= 3)])))
    yield row("4 disks on a triangle do not touch each other (TD, phi 0.053)",
              "same-type contacts per type-1 grain, mu 1 and 5 (< 0.1)",
              lambda m: (f"{m.same_type_per_type1('TD', m.mus[0], lo):.3f}, {m.same_type_per_type1('TD', m.mus[-1], lo):.3f}",
                         verdict([m.same_type_per_type1("TD", mu, lo) < 0.1 for mu in (m.mus[0], m.mus[-1])])))
    for phi in (lo, mid, hi):
        yield row(f"5 next to 3 at mu 1, phi {phi:g}", f"<k_1> of the four mixtures (3 +- {NEAR_3})",
                  lambda m, phi=phi: per_mixture(m, lambda m, x: f"{m.mean(x, m.mus[0], phi, 'k1_mean'):.2f}",
                                                 lambda m, x: abs(m.mean(x, m.mus[0], phi, "k1_mean") - 3) <= NEAR_3))
        yield row(f"5 up to 6 at mu 5, phi {phi:g}", f"highest <k_1> of the mixtures (>= {UP_TO_6})",
                  lambda m, phi=phi: (f"{max(m.mean(x, m.mus[-1], phi, 'k1_mean') for x in MIXTURES):.2f}",
                                      verdict([max(m.mean(x, m.mus[-1], phi, "k1_mean") for x in MIXTURES) >= UP_TO_6])))


# The statements about DD that the six DD points of the validation decide (mu_1/mu_2 = 1, 3,
# 5 by phi_1/phi_2 = 0.053, 1): the score of the P scan, all of weight 1.
DD_STATEMENTS = [
    "1 mainly monomers or dimers at phi 0.053",
    "1 <k_1> grows with mu at phi 0.053",
    "2 reversed at phi 1",
    "2 larger at phi 1 (mu 5) than at phi 0.053",
    "2 but linear at phi 1, mu 5",
    "2 globular at phi 1, mu 1",
    "2 square arrangement at phi 1, mu 1",
    "3 DD reaches k_1 = 6",
    "5 next to 3 at mu 1, phi 0.053",
    "5 next to 3 at mu 1, phi 1",
]
DD_POINTS = {("DD", mu, phi) for mu in (1.0, 3.0, 5.0) for phi in (0.053, 1.0)}


def scan_models(specs, max_seed):
    """{P: Model} of the DD points, seeds 1..max_seed, from [P=]CLAIMS.csv specs."""
    by_p = {}
    for spec in specs:
        p, sep, path = spec.partition("=")
        if not sep:
            p, path = None, spec
        for r in read_csv(path):
            key = (r["mixture"], float(r["dipole_ratio"]), float(r["mix_ratio"]))
            if key not in DD_POINTS or int(r["seed"]) > max_seed:
                continue
            period = p if p is not None else r.get("propulsion.period_steps")
            if period is None:
                fail(f"pscan: {path}: no propulsion.period_steps column; name its P as P={path}")
            by_p.setdefault(float(period), []).append(r)
    models = {}
    for period in sorted(by_p):
        m = Model(None, by_p[period])
        for point in sorted(DD_POINTS):
            n = len(m.points.get(point, []))
            if n != max_seed:
                fail(f"pscan: P = {period:g}: {n} runs at {point}, need seeds 1 to {max_seed}")
        models[f"P = {period:g}"] = m
    return models


def pscan(args):
    max_seed = 10
    if len(args) >= 2 and args[0] == "--seeds":
        try:
            max_seed = int(args[1])
        except ValueError:
            fail(f"pscan: --seeds {args[1]}: not a whole number")
        args = args[2:]
    if not args:
        fail("usage: paper-claims.py pscan [--seeds N] [P=]CLAIMS.csv...")
    models = scan_models(args, max_seed)
    names = list(models)
    print("| statement | " + " | ".join(names) + " |")
    print("|---|" + "---|" * len(names))
    score = {n: 0 for n in names}
    for claim, _, texts, verdicts in filter(None, claims(models, ["DD"], DD_STATEMENTS)):
        print(f"| {claim} | " + " | ".join(f"{verdicts[n]}: {texts[n].removeprefix('DD ')}" for n in names) + " |")
        for n in names:
            score[n] += verdicts[n] == "holds"
    dist = {n: (models[n].mean("DD", 1.0, 0.053, "k1_mean") - 3) ** 2 +
               (models[n].mean("DD", 5.0, 0.053, "k1_mean") - 6) ** 2 for n in names}
    print("| score (statements that hold, of %d) | " % len(DD_STATEMENTS) + " | ".join(str(score[n]) for n in names) + " |")
    print("| tie-break: (<k_1>(mu 1) - 3)^2 + (<k_1>(mu 5) - 6)^2 at phi 0.053 | " +
          " | ".join(f"{dist[n]:.2f}" for n in names) + " |")
    best = min(names, key=lambda n: (-score[n], dist[n], abs(float(n.split()[-1]) - 10)))
    print(f"\nBest by the rule: {best} ({score[best]} of {len(DD_STATEMENTS)} statements hold; seeds 1 to {max_seed}).")


def check(specs):
    models = {}
    for spec in specs:
        name, _, path = spec.partition("=")
        if not path:
            fail(f"check: {spec}: expected NAME=CLAIMS.csv")
        models[name] = Model(path)
        need = {(x, mu, phi) for x in MIXTURES for mu in models[name].mus for phi in models[name].phis}
        if missing := sorted(need - set(models[name].points)):
            fail(f"{path}: no runs at {len(missing)} points of the grid, e.g. {missing[0]}")
        seeds = sorted({len(v) for v in models[name].points.values()})
        print(f"{name}: {sum(len(v) for v in models[name].points.values())} runs, "
              f"{seeds[0]} to {seeds[-1]} seeds per point", file=sys.stderr)
    print("| claim | measure | " + " | ".join(f"{n}: value | {n}: verdict" for n in models) + " |")
    print("|---|---|" + "---|---|" * len(models))
    tally = {n: {"holds": 0, "in part": 0, "fails": 0} for n in models}
    for claim, measure, texts, verdicts in filter(None, claims(models)):
        print(f"| {claim} | {measure} | " + " | ".join(f"{texts[n]} | {verdicts[n]}" for n in models) + " |")
        for n in models:
            tally[n][verdicts[n].split(" (")[0]] += 1
    print("| all | statements that hold / in part / fail | " +
          " | ".join(f"{t['holds']} / {t['in part']} / {t['fails']} | of {sum(t.values())}" for t in tally.values()) + " |")


def main(argv):
    if len(argv) in (4, 5) and argv[0] == "collect":
        collect(*argv[1:])
    elif len(argv) >= 2 and argv[0] == "pscan":
        pscan(argv[1:])
    elif len(argv) >= 2 and argv[0] == "check":
        check(argv[1:])
    else:
        fail("usage: paper-claims.py collect RESULTS.csv RUNS_DIR OUT.csv [MAGRAINS] | pscan [--seeds N] [P=]CLAIMS.csv... "
             "| check NAME=CLAIMS.csv...")


if __name__ == "__main__":
    main(sys.argv[1:])

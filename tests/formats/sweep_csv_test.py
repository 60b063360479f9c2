#!/usr/bin/python3
"""Checks results.csv, aggregate.csv, cluster_sizes.csv and series_aggregate.csv of a sweep read
with Python's csv module, not the project's reader, for their content: the header
docs/sweeps.md lists, one row per run equal to that run folder's summary.json and point.json,
one aggregate row per point whose means, sample standard deviations and standard errors are
recomputed here from the result rows, cluster-size fractions that add up to all the grains,
and the series over seeds recomputed here from every run's series.csv (the union of their
times, each run taken at its latest row at or before t, so held at its final state).
Usage: sweep_csv_test.py MAGRAINS WORK_DIR"""
import csv
import json
import math
import shutil
import statistics
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

BIN, WORK = sys.argv[1], Path(sys.argv[2])
# 2 mixtures x 2 dipole ratios x an extra axis of 2 x 3 seeds = 24 runs of 8 grains.
SWEEP = """[sweep]
mixture = ["DD", "TD"]
dipole_ratio = [1, 5]
mix_ratio = [0.333]
seeds = 3
"physics.base_friction" = ["coulomb", "seed"]
[scene]
n_grains = 8
arena_diameter_d = 8.0
[propulsion]
t_off_s = 0.2
"""
SHAPES = ["monomer", "dimer", "globular", "linear", "branched"]
STATS = ["k1", "k", "k2", "cluster_count", "largest_cluster", "monomer_fraction", "dimer_fraction",
         "frac_globular", "frac_linear", "frac_branched", "psi4", "psi6", "psi4_local", "psi6_local"]
POINT_COLS = ["point", "mixture", "dipole_ratio", "mix_ratio", "physics.base_friction"]  # extra axis: its key
RESULT_COLS = POINT_COLS + [
    "seed", "n_grains", "n_type1", "k_mean", "k1_mean", "k2_mean", "contacts", "mixed_contacts", "cluster_count",
    "largest_cluster", "monomer_fraction", "dimer_fraction", *[f"n_{s}" for s in SHAPES], "psi4", "psi6",
    "psi4_local", "psi6_local", "steps", "simulated_time_s", "stop_reason", "wall_seconds", "cpu_seconds", "run"]
AGGREGATE_COLS = POINT_COLS + ["point_hash", "n", "n_unstable"] + [
    f"{s}_{x}" for s in STATS for x in ("mean", "sd", "se")] + [
    "simulated_time_s_mean", "wall_seconds_mean", "cpu_seconds_mean"]


def fail(what):
    sys.exit(f"sweep_csv_test: FAIL: {what}")


def close(a, b, what, scale=0.0):
    """Equal to the 10 significant digits the tables print (of `scale` too: a standard
    deviation recomputed from printed values is only as exact as the values)."""
    a, b = float(a), float(b)
    if math.isnan(a) and math.isnan(b):
        return
    if not abs(a - b) <= 1e-9 * max(abs(a), abs(b), scale) + 1e-12:
        fail(f"{what}: {a} vs {b}")


def read(path, header):
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        if reader.fieldnames != header:
            fail(f"{path.name}: header {reader.fieldnames} differs from docs/sweeps.md's {header}")
        return list(reader)


def main():
    shutil.rmtree(WORK, ignore_errors=True)
    WORK.mkdir(parents=True)
    (WORK / "sweep.toml").write_text(SWEEP)
    out = WORK / "out"
    subprocess.run([BIN, "sweep", str(WORK / "sweep.toml"), "--out", str(out), "--jobs", "2"], check=True,
                   stderr=subprocess.DEVNULL)

    results = read(out / "results.csv", RESULT_COLS)
    if len(results) != 24 or len({r["run"] for r in results}) != 24:
        fail(f"results.csv: {len(results)} rows, {len({r['run'] for r in results})} distinct runs; expected 24")
    for r in results:
        s = json.loads((out / r["run"] / "summary.json").read_text())
        p = json.loads((out / r["run"] / "point.json").read_text())
        a, w = s["analysis"], f"results.csv run {r['run']}"
        exact = {"mixture": s["mixture"], "seed": str(s["seed"]), "n_grains": str(s["n_grains"]),
                 "n_type1": str(s["n_type1"]), "contacts": str(a["edge_count"]), "physics.base_friction": s["base_friction"],
                 "mixed_contacts": str(a["mixed_contacts"]), "cluster_count": str(a["cluster_count"]),
                 "largest_cluster": str(a["largest_cluster"]), "steps": str(s["steps"]),
                 "stop_reason": s["stop_reason"], **{f"n_{x}": str(a["shape_counts"][x]) for x in SHAPES}}
        for col, want in exact.items():
            if r[col] != want:
                fail(f"{w}: {col} is {r[col]}, summary.json says {want}")
        if (r["point"], r["run"], r["seed"]) != (p["point"], p["run"], str(p["seed"])):
            fail(f"{w}: point, run or seed differ from point.json's {p['point']}, {p['run']}, {p['seed']}")
        near = {"dipole_ratio": s["dipole_ratio"], "mix_ratio": s["mix_ratio"], "k_mean": a["mean_degree"],
                "k1_mean": a["mean_degree_type1"], "k2_mean": a["mean_degree_type2"],
                "monomer_fraction": a["monomer_fraction"], "dimer_fraction": a["dimer_fraction"],
                "psi4": a["psi4"], "psi6": a["psi6"], "psi4_local": a["psi4_local"], "psi6_local": a["psi6_local"],
                "simulated_time_s": s["simulated_time_s"], "wall_seconds": s["wall_seconds"],
                "cpu_seconds": s["cpu_seconds"]}
        for col, want in near.items():
            close(r[col], want, f"{w}: {col}")
        if not r["run"].startswith(r["point"] + "_seed"):
            fail(f"{w}: folder name does not start with its point {r['point']}")

    by_point = defaultdict(list)
    for r in results:
        by_point[r["point"]].append(r)
    aggregate = read(out / "aggregate.csv", AGGREGATE_COLS)
    if sorted(g["point"] for g in aggregate) != sorted(by_point) or len(aggregate) != 8:
        fail(f"aggregate.csv: points {sorted(g['point'] for g in aggregate)}, results.csv has {sorted(by_point)}")
    per_run = {
        "k1": lambda r: float(r["k1_mean"]), "k": lambda r: float(r["k_mean"]), "k2": lambda r: float(r["k2_mean"]),
        **{c: (lambda c: lambda r: float(r[c]))(c) for c in ("cluster_count", "largest_cluster", "monomer_fraction",
                                                             "dimer_fraction", "psi4", "psi6", "psi4_local",
                                                             "psi6_local")},
        **{f"frac_{x}": (lambda x: lambda r: int(r[f"n_{x}"]) / int(r["cluster_count"]))(x)
           for x in ("globular", "linear", "branched")},
    }
    for g in aggregate:
        rows = [r for r in by_point[g["point"]] if r["stop_reason"] != "unstable"]
        w = f"aggregate.csv point {g['point']}"
        if g["n"] != str(len(rows)) or g["n"] != "3" or g["n_unstable"] != "0":
            fail(f"{w}: n {g['n']}, n_unstable {g['n_unstable']}; expected 3 runs, none unstable")
        for col in ("mixture", "dipole_ratio", "mix_ratio", "physics.base_friction"):
            if g[col] != rows[0][col]:
                fail(f"{w}: {col} {g[col]} vs results.csv {rows[0][col]}")
        for stat, f in per_run.items():
            values = [f(r) for r in rows]
            sd, scale = statistics.stdev(values), max(map(abs, values))
            close(g[f"{stat}_mean"], statistics.fmean(values), f"{w}: {stat}_mean")
            close(g[f"{stat}_sd"], sd, f"{w}: {stat}_sd", scale)
            close(g[f"{stat}_se"], sd / math.sqrt(len(values)), f"{w}: {stat}_se", scale)
        close(g["simulated_time_s_mean"], statistics.fmean(float(r["simulated_time_s"]) for r in rows),
              f"{w}: simulated_time_s_mean")

    with open(out / "cluster_sizes.csv", newline="") as f:
        sizes = list(csv.DictReader(f))
    grains = defaultdict(float)
    for row in sizes:
        n_grains = int(by_point[row["point"]][0]["n_grains"])
        close(row["grain_fraction"], float(row["clusters_per_run"]) * int(row["size"]) / n_grains,
              f"cluster_sizes.csv {row['point']} size {row['size']}: grain_fraction")
        grains[row["point"]] += float(row["grain_fraction"])
    for point, total in grains.items():
        if abs(total - 1) > 1e-8:
            fail(f"cluster_sizes.csv {point}: grain fractions add up to {total}, not 1")
    if sorted(grains) != sorted(by_point):
        fail("cluster_sizes.csv: not every point has cluster sizes")
    series_rows = check_series(out, by_point)
    print(f"sweep_csv_test: PASS ({len(results)} runs, {len(aggregate)} points, {len(sizes)} cluster-size rows, "
          f"{series_rows} series rows)")


SERIES = ["kinetic_energy_J", "k1_mean", "k_mean", "clusters", "monomers", "largest_cluster", "monomer_fraction"]


def check_series(out, by_point):
    """series_aggregate.csv against the runs' own series.csv, recomputed here."""
    header = POINT_COLS + ["point_hash", "t_s", "n", "n_running"] + [
        f"{m}_{x}" for m in SERIES + ["kinetic_energy_fwd"] for x in ("mean", "sd", "se")]
    table = read(out / "series_aggregate.csv", header)
    for point, runs in by_point.items():
        series = []
        for r in runs:
            with open(out / r["run"] / "series.csv", newline="") as f:
                series.append([{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)])
        grid = sorted({row["t_s"] for s in series for row in s})
        # F_w d of the point, J: its first run's final kinetic energy in J (the last row of its
        # series.csv) over the same in F_w d (summary.json).
        summary = json.loads((out / runs[0]["run"] / "summary.json").read_text())
        fw_d = series[0][-1]["kinetic_energy_J"] / summary["final_kinetic_energy_fwd"]
        mine = [row for row in table if row["point"] == point]
        if [float(row["t_s"]) for row in mine] != grid:
            fail(f"series_aggregate.csv {point}: times {[row['t_s'] for row in mine]}, the runs' union {grid}")
        for row, t in zip(mine, grid):
            held = [[x for x in s if x["t_s"] <= t][-1] for s in series]
            w = f"series_aggregate.csv {point} t {t}"
            if int(row["n"]) != len(series) or int(row["n_running"]) != sum(s[-1]["t_s"] >= t for s in series):
                fail(f"{w}: n {row['n']}, n_running {row['n_running']}")
            for m in SERIES:
                values = [h[m] for h in held]
                sd, scale = statistics.stdev(values), max(map(abs, values))
                close(row[f"{m}_mean"], statistics.fmean(values), f"{w}: {m}_mean", scale)
                close(row[f"{m}_sd"], sd, f"{w}: {m}_sd", scale)
                close(row[f"{m}_se"], sd / math.sqrt(len(values)), f"{w}: {m}_se", scale)
            for x in ("mean", "sd", "se"):  # the kinetic energy in F_w d: the same figures over F_w d
                got, want = float(row[f"kinetic_energy_fwd_{x}"]), float(row[f"kinetic_energy_J_{x}"]) / fw_d
                # fw_d is known to series.csv's 6 digits
                if not (math.isnan(got) and math.isnan(want)) and not math.isclose(got, want, rel_tol=1e-5, abs_tol=1e-12):
                    fail(f"{w}: kinetic_energy_fwd_{x} is {got}, kinetic_energy_J_{x} / F_w d is {want}")
    if sorted({row["point"] for row in table}) != sorted(by_point):
        fail("series_aggregate.csv: not every point has a series")
    return len(table)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""The distribution comparison of magrains with the authors' program (docs/reproduction.md).

  authors-compare.py metrics MAGRAINS AUTHORS_RUNS_DIR OUT.csv
      Converts every finished run of the authors' program under AUTHORS_RUNS_DIR (folders
      MIXTURE-muMU-n1N1/seedS/ with final.xvc, as scripts/authors-runs.sh writes them) into the
      project's XYZ state and analyses it with `MAGRAINS analyse`, so that both programs'
      final states are measured by the same code. Writes one row per run: the point, the
      seed, <k_1>, <k_2>, <k>, cluster count, largest cluster, monomer fraction, the <k_1>
      of the authors' own Box2D contact lists, grains outside the arena, CPU seconds. Rows
      already in OUT.csv for runs not found under AUTHORS_RUNS_DIR are kept.
  authors-compare.py bridges MAGRAINS AUTHORS_RUNS_DIR MAGRAINS_RUNS_DIR
      Per point of the authors' runs: how many clusters hold type-1 grains, and the most
      type-1 grains in one cluster (mean over seeds), on both sides, from `MAGRAINS analyse
      --json` of every final state (magrains run folders named MIX_muMU_phiPHI_seedS).
  authors-compare.py table AUTHORS.csv RESULTS.csv...
      Prints the markdown table: per point and figure, mean +- standard error on each side,
      the difference in combined standard errors (Welch's two-sample t) and its p value;
      then how many of the comparisons have p < 0.05 against the number chance alone gives,
      and the smallest p corrected for the number of comparisons (Holm).
  authors-compare.py timeline MAGRAINS AUTHORS_RUNS_DIR MAGRAINS_RUNS_DIR
      Where in time the two samples part, if they do: per snapshot time, over seeds, the
      kinetic energy, the number of clusters holding type-1 grains, the monomer fraction and
      <k_1> on both sides, with Welch's t of the two structure figures. The authors' side are
      runs with snapshots (XVC_EVERY_STEPS of authors-runs.sh: seedS/xvc_NNNNNN.xvc), the
      magrains side run folders with trajectory.xyz (docs/reproduction-log.md, "The lean of the
      monomer fraction", gives the runs).
  authors-compare.py ablation AUTHORS.csv PRESET.csv NAME=RESULTS.csv... [--base NAME=RESULTS.csv NAME=RESULTS.csv...]
      The ablation of the preset: per variant (NAME, its sweep's results.csv) and point, the
      shift of <k_1>, the cluster count and the monomer fraction from the preset's runs
      (PRESET.csv, one or more comma-separated results.csv) with the paired t over the seeds
      both ran, the Welch t of the variant against the authors' program for each, and the variant's CPU time per run as a
      fraction of the preset's; per variant, the family-wise (Holm) verdict against the program
      and against the preset. `--base NAME=RESULTS.csv` before some variants pairs those with
      another base instead of the preset (the lean preset, equal to it seed by seed).

final.xvc has a header line, then per grain: id x y angle vx vy omega type n_contacts ids...
(positions in m = d, angle in rad, 3 decimals; the contact ids include the wall, id -100).
"""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from two_sample import holm_min, mean_se, paired, welch

TRIANGLE_SIDE = math.sqrt(math.pi / math.sqrt(3.0))
RADIUS = {"D": 0.5, "T": TRIANGLE_SIDE / math.sqrt(3.0)}
SHAPE = {"D": "disk", "T": "triangle"}
ARENA_SIDES, ARENA_R = 40, 22.5
FIGURES = ["k1", "k2", "k", "cluster_count", "largest_cluster", "monomer_fraction"]
LABELS = {"k1": "<k_1>", "k2": "<k_2>", "k": "<k>", "cluster_count": "clusters",
          "largest_cluster": "largest", "monomer_fraction": "monomer frac."}


def fail(msg):
    print(f"authors-compare: {msg}", file=sys.stderr)
    sys.exit(2)


def read_xvc(path):
    grains = []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            if line.lstrip().startswith("#") or not line.strip():
                continue
            w = line.split()
            try:
                nc = int(w[8])
                grains.append({"id": int(w[0]), "x": float(w[1]), "y": float(w[2]), "a": float(w[3]),
                               "vx": float(w[4]), "vy": float(w[5]), "w": float(w[6]), "type": int(w[7]),
                               "contacts": [int(c) for c in w[9:9 + nc]]})
            except (IndexError, ValueError):
                fail(f"{path}:{n}: not a final.xvc grain line")
    if not grains:
        fail(f"{path}: no grains")
    return grains


def xyz_text(grains, mixture, mu):
    """The project's extended XYZ (src/io/xyz.hpp), grains in id order."""
    L = 2 * ARENA_R
    props = ("id:I:1:type:S:1:pos:R:3:orientation:R:4:radius:R:1:shape:S:1:mu:R:1:cluster:I:1:"
             "degree:I:1:velo:R:3:omega:R:1:angle:R:1")
    out = [str(len(grains)),
           f'Lattice="{L} 0 0 0 {L} 0 0 0 1" Origin="{-ARENA_R} {-ARENA_R} -0.5" Properties={props} '
           f'pbc="F F F" Time=0 step=0 arena_sides={ARENA_SIDES} arena_circumradius_d={ARENA_R}']
    for i, g in enumerate(sorted(grains, key=lambda g: g["id"])):
        s = mixture[g["type"] - 1]
        m = mu if g["type"] == 1 else -1.0
        a = g["a"]
        out.append(f'{i} type{g["type"]} {g["x"]!r} {g["y"]!r} 0 0 0 {math.sin(a / 2)!r} {math.cos(a / 2)!r} '
                   f'{RADIUS[s]!r} {SHAPE[s]} {m!r} -1 0 {g["vx"]!r} {g["vy"]!r} 0 {g["w"]!r} {a!r}')
    return "\n".join(out) + "\n"


def box2d_k1(grains):
    """<k_1> from the authors' own contact lists (Box2D IsTouching), walls dropped."""
    t1 = [g for g in grains if g["type"] == 1]
    return sum(len([c for c in g["contacts"] if c > 0]) for g in t1) / len(t1) if t1 else float("nan")


def authors_runs(root):
    """(mixture, mu, N_1, seed, path of final.xvc) of every finished run under root."""
    for point in sorted(os.listdir(root)):
        try:
            mixture, mu, n1 = point.split("-")
            mu, n1 = float(mu[2:]), int(n1[2:])
        except ValueError:
            continue
        for seed in sorted(os.listdir(os.path.join(root, point))):
            xvc = os.path.join(root, point, seed, "final.xvc")
            if seed.startswith("seed") and not seed.endswith(".tmp") and os.path.exists(xvc):
                yield mixture, mu, n1, int(seed[4:]), xvc


def analyse(magrains, args, source):
    """stdout of `magrains analyse ARGS`; a failure is one line naming source."""
    res = subprocess.run([magrains, "analyse", *args], capture_output=True, text=True)
    if res.returncode != 0:
        fail(f"{source}: magrains analyse failed: {res.stderr.strip()}")
    return res.stdout


def analyse_text(magrains, text, source, json_out=True):
    """`magrains analyse` of an XYZ text, through a temporary file."""
    with tempfile.NamedTemporaryFile("w", suffix=".xyz", delete=False) as f:
        f.write(text)
    try:
        return analyse(magrains, (["--json"] if json_out else []) + [f.name], source)
    finally:
        os.unlink(f.name)


def analyse_grains(magrains, grains, mixture, mu, source, json_out=False):
    """`magrains analyse` of the authors' final state."""
    return analyse_text(magrains, xyz_text(grains, mixture, mu), source, json_out)


def magrains_run_prefix(mixture, mu, n1):
    """The sweep's run-folder name of a point, up to its seed (MIX_muMU_phiPHI_seed)."""
    return f"{mixture}_mu{mu:g}_phi{ {15: '0.053', 75: '0.333', 150: '1'}.get(n1)}_seed"


def metrics(magrains, root, out_csv):
    rows = []
    for mixture, mu, n1, seed, xvc in authors_runs(root):
        grains = read_xvc(xvc)
        a = next(csv.DictReader(analyse_grains(magrains, grains, mixture, mu, xvc).splitlines()))
        outside = sum(1 for g in grains if math.hypot(g["x"], g["y"]) > ARENA_R)
        cpu = open(os.path.join(os.path.dirname(xvc), "cpu_seconds")).read().strip()
        rows.append({"mixture": mixture, "dipole_ratio": mu, "n_type1": n1, "seed": seed,
                     **{k: a[k] for k in FIGURES},
                     "k1_box2d_contacts": box2d_k1(grains), "outside_arena": outside, "cpu_seconds": cpu})
    if not rows:
        fail(f"{root}: no finished runs (MIXTURE-muMU-n1N1/seedS/final.xvc)")
    # Runs of earlier sessions already in OUT.csv are kept (the run folders need not be), so
    # a batch can be continued with new seeds on another machine.
    key = lambda r: (r["mixture"], float(r["dipole_ratio"]), int(r["n_type1"]), int(r["seed"]))
    have = {key(r) for r in rows}
    if os.path.exists(out_csv):
        with open(out_csv, newline="") as f:
            old = [r for r in csv.DictReader(f) if key(r) not in have]
        rows = sorted(old + rows, key=key)
    tmp = out_csv + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, out_csv)
    print(f"authors-compare: {len(rows)} runs -> {out_csv}", file=sys.stderr)


def type1_clusters(analysis_json):
    with1 = [c for c in json.loads(analysis_json)["clusters"] if c["n_type1"] > 0]
    return len(with1), max((c["n_type1"] for c in with1), default=0)


def bridges(magrains, root, ours_root):
    print("| point | clusters with type-1 grains: authors' program | magrains | most type-1 grains in a cluster: authors' | magrains |")
    print("|---|---|---|---|---|")
    theirs = {}
    for mixture, mu, n1, _, xvc in authors_runs(root):
        out = analyse_grains(magrains, read_xvc(xvc), mixture, mu, xvc, json_out=True)
        theirs.setdefault((mixture, mu, n1), []).append(type1_clusters(out))
    for (mixture, mu, n1), their in sorted(theirs.items()):
        prefix = magrains_run_prefix(mixture, mu, n1)
        ours = [type1_clusters(analyse(magrains, ["--json", os.path.join(ours_root, d)], d))
                for d in sorted(os.listdir(ours_root))
                if d.startswith(prefix) and os.path.exists(os.path.join(ours_root, d, "summary.json"))]
        if not ours:
            continue
        m = lambda rows, i: sum(r[i] for r in rows) / len(rows)
        print(f"| {point_label((mixture, mu, n1))} | {m(their, 0):.2f} ({len(their)}) | "
              f"{m(ours, 0):.2f} ({len(ours)}) | {m(their, 1):.2f} | {m(ours, 1):.2f} |")


# Grain mass pi/4 kg (area pi/4 d^2, density 1 kg/m^2) and moment of inertia per mass, d^2.
GRAIN_MASS_KG = math.pi / 4
INERTIA_PER_MASS = {"D": 0.125, "T": TRIANGLE_SIDE ** 2 / 12}


def kinetic_energy_J(grains, mixture):
    return sum(0.5 * GRAIN_MASS_KG * (g["vx"] ** 2 + g["vy"] ** 2 + INERTIA_PER_MASS[mixture[g["type"] - 1]] * g["w"] ** 2)
               for g in grains)


def trajectory_frames(path):
    """(step, XYZ text of the frame, grains as read_xvc gives them) of a magrains trajectory.xyz."""
    with open(path) as f:
        lines = f.read().splitlines()
    i = 0
    while i < len(lines):
        try:
            n = int(lines[i])
            header = lines[i + 1]
            fields = dict(w.split("=", 1) for w in header.replace('"', "").split() if "=" in w)
            props, col, cols = fields["Properties"].split(":"), 0, {}
            for k in range(0, len(props), 3):
                cols[props[k]] = col
                col += int(props[k + 2])
            grains = []
            for line in lines[i + 2:i + 2 + n]:
                w = line.split()
                grains.append({"type": 1 if w[cols.get("type", cols.get("species"))] == "type1" else 2, "vx": float(w[cols["velo"]]),
                               "vy": float(w[cols["velo"] + 1]), "w": float(w[cols["omega"]])})
        except (IndexError, KeyError, ValueError):
            fail(f"{path}:{i + 1}: not a magrains XYZ frame")
        yield int(fields["step"]), "\n".join(lines[i:i + n + 2]) + "\n", grains
        i += n + 2


def structure(analysis_json):
    """(clusters holding type-1 grains, monomer fraction, <k_1>) of `magrains analyse --json`."""
    j = json.loads(analysis_json)
    return type1_clusters(analysis_json)[0], j["monomer_fraction"], j["mean_degree_type1"]



def timeline(magrains, root, ours_root):
    theirs, ours = {}, {}  # step -> [(KE, type-1 clusters, monomer fraction, <k_1>)]
    points = set()
    for mixture, mu, n1, _, xvc in authors_runs(root):
        points.add((mixture, mu, n1))
        d = os.path.dirname(xvc)
        for name in sorted(os.listdir(d)):
            if name.startswith("xvc_") and name.endswith(".xvc"):
                path = os.path.join(d, name)
                grains = read_xvc(path)
                fig = structure(analyse_grains(magrains, grains, mixture, mu, path, json_out=True))
                theirs.setdefault(int(name[4:-4]), []).append((kinetic_energy_J(grains, mixture), *fig))
    if len(points) != 1:
        fail(f"{root}: expected the runs of one point (MIXTURE-muMU-n1N1), found {len(points)}")
    mixture, mu, n1 = points.pop()
    prefix = magrains_run_prefix(mixture, mu, n1)
    for d in sorted(os.listdir(ours_root)):
        path = os.path.join(ours_root, d, "trajectory.xyz")
        if d.startswith(prefix) and os.path.exists(os.path.join(ours_root, d, "summary.json")) and os.path.exists(path):
            for step, text, grains in trajectory_frames(path):
                fig = structure(analyse_text(magrains, text, f"{path} step {step}"))
                ours.setdefault(step, []).append((kinetic_energy_J(grains, mixture), *fig))
    if not ours:
        fail(f"{ours_root}: no finished magrains runs {prefix}NN with trajectory.xyz")
    print(f"{mixture} mu_1/mu_2 = {mu:g}, N_1/N_2 = {n1}/{300 - n1}; mean over seeds (authors' program | magrains)\n")
    print("| t, s | seeds | kinetic energy, J | clusters with type-1 grains | t | monomer fraction | t | <k_1> |")
    print("|---|---|---|---|---|---|---|---|")
    for step in sorted(set(theirs) & set(ours)):
        a, b = theirs[step], ours[step]
        if len(a) < 2 or len(b) < 2:
            continue
        col = lambda rows, i: [r[i] for r in rows]
        m = lambda rows, i: mean_se(col(rows, i))[0]
        t1, t2 = welch(col(a, 1), col(b, 1))[0], welch(col(a, 2), col(b, 2))[0]
        print(f"| {step / 1000:g} | {len(a)} \\| {len(b)} | {m(a, 0):.1f} \\| {m(b, 0):.1f} | "
              f"{m(a, 1):.2f} \\| {m(b, 1):.2f} | {t1:+.2f} | {m(a, 2):.4f} \\| {m(b, 2):.4f} | {t2:+.2f} | "
              f"{m(a, 3):.2f} \\| {m(b, 3):.2f} |")


def load(path, key_of):
    groups = {}
    try:
        with open(path, newline="") as f:
            for r in csv.DictReader(f):
                groups.setdefault(key_of(r), []).append(r)
    except (OSError, KeyError, ValueError) as e:
        fail(f"{path}: {e}")
    return groups


def point_label(key):
    mix, mu, n1 = key
    return f"{mix} mu {mu:g}, N_1/N_2 {n1}/{300 - n1}"


def point_key(r):
    return (r["mixture"], float(r["dipole_ratio"]), int(r["n_type1"]))


def load_all(paths):
    groups = {}
    for p in paths:
        for k, v in load(p, point_key).items():
            groups.setdefault(k, []).extend(v)
    return groups


def table(authors_csv, results_csvs):
    theirs = load(authors_csv, point_key)
    ours = load_all(results_csvs)
    column = {"k1": "k1_mean", "k2": "k2_mean", "k": "k_mean"}
    print("| point | figure | authors' program | magrains | t | p |")
    print("|---|---|---|---|---|---|")
    worst, ps, pooled = 0.0, [], {}  # pooled[(figure, N_1)][side][seed]: standardised values
    for key in sorted(theirs):
        if key not in ours:
            continue
        n1 = key[2]
        for fig in FIGURES:
            a = [float(r[fig]) for r in theirs[key]]
            b = [float(r[column.get(fig, fig)]) for r in ours[key]]
            if len(a) < 2 or len(b) < 2:
                continue
            t, p = welch(a, b)
            worst = max(worst, abs(t))
            ps.append(p)
            # Standardised by the point's mean and sd over both sides, so that points can be averaged.
            both = a + b
            m_all, _, sd_all, _ = mean_se(both)
            sides = pooled.setdefault((fig, n1), ({}, {}))
            for side, rows, col in ((0, theirs[key], fig), (1, ours[key], column.get(fig, fig))):
                for r in rows:
                    sides[side].setdefault(r["seed"], []).append((float(r[col]) - m_all) / (sd_all or 1.0))
            ma, sa, _, na = mean_se(a)
            mb, sb, _, nb = mean_se(b)
            flag = " **" if abs(t) > 2 else ""
            dec = 1 if fig in ("cluster_count", "largest_cluster") else 3
            print(f"| {point_label(key)} | {LABELS[fig]} | {ma:.{dec}f} ± {sa:.{dec}f} ({na}) | "
                  f"{mb:.{dec}f} ± {sb:.{dec}f} ({nb}) | {t:+.2f}{flag} | {p:.3f} |")
    if ps:
        # Many figures are tested at once: chance alone puts about 5% of them beyond |t| = 2.
        # Holm's step-down correction of the smallest p (N p_min) is the family-wise test.
        print("\n" + family_verdict(ps) + ".")
        # A difference too small for any one point may still push every point the same way. The
        # points of one N_1 are not independent samples: a seed gives the same start at each of
        # them (the same draws for the same grain counts), on each side. So pool per seed: each
        # seed's standardised figure averaged over the points, then Welch's t over the seeds.
        print("\n| figure | points pooled | seeds | mean standardised difference | t | p |")
        print("|---|---|---|---|---|---|")
        pz = []
        for (fig, n1), (sa_, sb_) in sorted(pooled.items(), key=lambda kv: (FIGURES.index(kv[0][0]), kv[0][1])):
            a = [sum(v) / len(v) for v in sa_.values()]
            b = [sum(v) / len(v) for v in sb_.values()]
            t, p = welch(a, b)
            pz.append(p)
            npts = max(len(v) for v in list(sa_.values()) + list(sb_.values()))
            print(f"| {LABELS[fig]} | {npts} with N_1 = {n1} | {len(a)} \\| {len(b)} | "
                  f"{mean_se(a)[0] - mean_se(b)[0]:+.2f} sd | {t:+.2f} | {p:.3f} |")
        print("\nPooled: " + family_verdict(pz) + ".")
    print("\n| point | CPU s per run, authors' program | magrains | ratio |")
    print("|---|---|---|---|")
    for key in sorted(theirs):
        if key not in ours:
            continue
        a = mean_se([float(r["cpu_seconds"]) for r in theirs[key]])[0]
        b = mean_se([float(r["cpu_seconds"]) for r in ours[key]])[0]
        print(f"| {point_label(key)} | {a:.1f} | {b:.1f} | {a / b:.2f} |")
    print(f"\nLargest |t|: {worst:.2f}", file=sys.stderr)


def family_verdict(ps):
    """One line: how many of the p values are below 0.05 against chance, and Holm's verdict."""
    n, flagged, p_holm = len(ps), sum(1 for p in ps if p < 0.05), holm_min(ps)
    return (f"{n} comparisons; {flagged} with p < 0.05, where chance alone gives {0.05 * n:.1f} on average; "
            f"smallest p {min(ps):.3f}, Holm-corrected {p_holm:.2f} "
            f"({'a difference' if p_holm < 0.05 else 'no difference'} at the 5% family-wise level)")


def ablation(authors_csv, preset_csvs, variants):
    """Per variant and point: the shift from the preset with the paired t against the preset's
    runs of the same seeds (same model but for one ingredient, so the sharper test of what
    the ingredient moves; Welch's t if fewer than 2 seeds match), and
    Welch's t against the authors' program. A variant is equal to the program when the
    family-wise (Holm) test over all its comparisons with the program finds no difference.
    `--base NAME=CSV` among the variants pairs the variants after it with another base (a
    preset found equal to the first, e.g. the lean one) instead of the preset."""
    theirs = load(authors_csv, point_key)
    preset = load_all(preset_csvs.split(","))
    base_name = ""
    figs = [("k1", "k1_mean", "<k_1>", 3), ("cluster_count", "cluster_count", "clusters", 1),
            ("monomer_fraction", "monomer_fraction", "monomer frac.", 3)]
    print("| variant | point | " + " | ".join(f"{lab}: shift (t vs preset), t vs program" for _, _, lab, _ in figs)
          + " | CPU / preset's |")
    # (With --base, "preset" in the columns is that base.)
    print("|---|---|" + "---|" * len(figs) + "---|")
    verdicts = []
    specs = iter(variants)
    for spec in specs:
        if spec == "--base":
            base_spec = next(specs, "")
            base_name, _, base_path = base_spec.partition("=")
            if not base_path:
                fail(f"ablation: --base {base_spec}: expected NAME=RESULTS.csv")
            preset = load(base_path, point_key)
            continue
        name, _, path = spec.partition("=")
        if not path:
            fail(f"ablation: {spec}: expected NAME=RESULTS.csv")
        ours = load(path, point_key)
        against = f", against {base_name}" if base_name else ""
        p_program, p_preset, cpu = [], [], []
        for key in sorted(ours):
            if key not in theirs or key not in preset or len(ours[key]) < 2:
                continue
            cells = []
            # The same seed starts both variants from the same state, and the damped dynamics
            # keep them close (seed by seed the final states often agree): pair them by seed.
            base = {r["seed"]: r for r in preset[key]}
            pairs = [(r, base[r["seed"]]) for r in ours[key] if r["seed"] in base]
            for fig, col, _, dec in figs:
                a = [float(r[fig]) for r in theirs[key]]
                b = [float(r[col]) for r in ours[key]]
                c = [float(r[col]) for r in preset[key]]
                t, p = welch(a, b)
                t_pre, p_pre = paired([float(v[col]) for v, _ in pairs], [float(w[col]) for _, w in pairs]) \
                    if len(pairs) >= 2 else welch(b, c)
                p_program.append(p)
                p_preset.append(p_pre)
                cells.append(f"{mean_se(b)[0] - mean_se(c)[0]:+.{dec}f} ({t_pre:+.1f}{'*' if p_pre < 0.05 else ''}), "
                             f"{t:+.1f}{'*' if p < 0.05 else ''}")
            ratio = mean_se([float(r["cpu_seconds"]) for r in ours[key]])[0] / \
                mean_se([float(r["cpu_seconds"]) for r in preset[key]])[0]
            cpu.append(ratio)
            print(f"| {name} ({len(ours[key])}{against}) | {point_label(key)} | "
                  + " | ".join(cells) + f" | {ratio:.2f} |")
        if cpu:
            base = base_name or "the preset"
            verdicts.append(f"- **{name}** (CPU {sum(cpu) / len(cpu):.2f} of {base}'s): against the program, "
                            f"{family_verdict(p_program)}; against {base}, {family_verdict(p_preset)}.")
    print("\n(* p < 0.05 for that one comparison.)\n")
    print("\n".join(verdicts))


def main(argv):
    if len(argv) >= 4 and argv[0] == "metrics":
        metrics(argv[1], argv[2], argv[3])
    elif len(argv) == 4 and argv[0] == "bridges":
        bridges(argv[1], argv[2], argv[3])
    elif len(argv) >= 3 and argv[0] == "table":
        table(argv[1], argv[2:])
    elif len(argv) == 4 and argv[0] == "timeline":
        timeline(argv[1], argv[2], argv[3])
    elif len(argv) >= 4 and argv[0] == "ablation":
        ablation(argv[1], argv[2], argv[3:])
    else:
        fail("usage: authors-compare.py metrics MAGRAINS AUTHORS_RUNS_DIR OUT.csv | "
             "bridges MAGRAINS AUTHORS_RUNS_DIR MAGRAINS_RUNS_DIR | table AUTHORS.csv RESULTS.csv... | "
             "timeline MAGRAINS AUTHORS_RUNS_DIR MAGRAINS_RUNS_DIR | ablation AUTHORS.csv PRESET.csv[,...] NAME=RESULTS.csv... "
             "[--base NAME=RESULTS.csv NAME=RESULTS.csv...]")


if __name__ == "__main__":
    main(sys.argv[1:])

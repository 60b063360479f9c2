#!/usr/bin/python3
"""Checks final.xyz and trajectory.xyz with an independent reader, ASE's extended-XYZ reader,
called plainly, as a user types it first (ase.io.read(path), index=":" for a trajectory):
the number of frames, positions, species, orientation quaternions, radii and the per-grain
columns (cluster, degree, velocities) must agree with summary.json and with the project's own
reader (xyz_dump); and the other way round, a state written by ASE is read by magrains render
and drawn as the original state is.
Usage: xyz_ase_test.py MAGRAINS XYZ_DUMP WORK_DIR"""
import collections
import json
import math
import shutil
import subprocess
import sys
from pathlib import Path

import ase.io
import matplotlib.image
import numpy as np
from ase import Atoms

BIN, DUMP, WORK = sys.argv[1], sys.argv[2], Path(sys.argv[3])
EVERY = 250  # output.trajectory_every_steps


def fail(what):
    sys.exit(f"xyz_ase_test: FAIL: {what}")


def check(cond, what):
    if not cond:
        fail(what)


def read_ase(path):
    """Every frame, by the plain call: no format, no properties parser."""
    return ase.io.read(str(path), index=":")


def own_reader(path):
    return json.loads(subprocess.run([DUMP, str(path)], check=True, capture_output=True, text=True).stdout)


def same_frame(atoms, own, where):
    """ASE's view of a frame equals the project's reader's, grain for grain."""
    g = own["grains"]
    check(len(atoms) == len(g), f"{where}: ASE reads {len(atoms)} grains, magrains {len(g)}")
    check(atoms.info["step"] == own["step"] and atoms.info["Time"] == own["time_s"], f"{where}: step or Time differ")
    pos = atoms.get_positions()
    q = atoms.arrays["orientation"]
    for i, x in enumerate(g):
        w = f"{where}: grain {i}"
        check(atoms.arrays["type"][i] == f"type{x['type']}", f"{w}: species")
        check(atoms.arrays["shape"][i] == x["shape"], f"{w}: shape")
        check(pos[i, 0] == x["x_d"] and pos[i, 1] == x["y_d"] and pos[i, 2] == 0, f"{w}: position")
        half = x["angle_rad"] / 2
        check(abs(q[i, 2] - math.sin(half)) < 1e-12 and abs(q[i, 3] - math.cos(half)) < 1e-12
              and q[i, 0] == 0 and q[i, 1] == 0, f"{w}: orientation quaternion {q[i]} vs angle {x['angle_rad']}")
        check(abs(np.linalg.norm(q[i]) - 1) < 1e-12, f"{w}: quaternion not of unit length")
        check(atoms.arrays["radius"][i] == x["radius_d"], f"{w}: radius")
        check(atoms.arrays["mu"][i] == x["mu"], f"{w}: mu")
        check(atoms.arrays["cluster"][i] == x["cluster"] and atoms.arrays["degree"][i] == x["degree"],
              f"{w}: cluster or degree")
        v = atoms.arrays["velo"][i]
        check(v[0] == x["vx_dps"] and v[1] == x["vy_dps"] and v[2] == 0, f"{w}: velocity")
        check(atoms.arrays["omega"][i] == x["omega_radps"], f"{w}: omega")


def main():
    shutil.rmtree(WORK, ignore_errors=True)
    WORK.mkdir(parents=True)
    run = WORK / "run"
    # A TD scene: triangles of type 1 and disks of type 2, so both shapes and radii appear.
    subprocess.run([BIN, "run", "--set", "scene.mixture=TD", "--set", "scene.n_grains=40",
                    "--set", "scene.arena_diameter_d=16", "--set", "propulsion.t_off_s=1",
                    "--set", f"output.trajectory_every_steps={EVERY}", "--out", str(run)],
                   check=True, stderr=subprocess.DEVNULL)
    summary = json.loads((run / "summary.json").read_text())
    an = summary["analysis"]

    final = read_ase(run / "final.xyz")
    check(len(final) == 1, f"final.xyz: ASE reads {len(final)} frames, expected 1")
    f = ase.io.read(str(run / "final.xyz"))  # the plainest call: one Atoms
    check(isinstance(f, Atoms) and len(f) == len(final[0]), "ase.io.read(final.xyz) is not one state")
    same_frame(f, own_reader(run / "final.xyz"), "final.xyz")
    # Against summary.json.
    n = summary["n_grains"]
    check(len(f) == n, f"final.xyz: {len(f)} grains, summary.json says {n}")
    types = collections.Counter(f.arrays["type"])
    check(types["type1"] == summary["n_type1"] and types["type2"] == n - summary["n_type1"], f"species counts {types}")
    check(set(f.arrays["shape"][f.arrays["type"] == "type1"]) == {"triangle"}
          and set(f.arrays["shape"][f.arrays["type"] == "type2"]) == {"disk"}, "TD: type 1 triangles, type 2 disks")
    check(f.info["step"] == summary["steps"], "final.xyz step differs from summary.json steps")
    sizes = collections.Counter(f.arrays["cluster"])
    check(min(sizes) >= 0, "final.xyz: a grain without a cluster")
    check(len(sizes) == an["cluster_count"], f"{len(sizes)} cluster labels, summary.json cluster_count {an['cluster_count']}")
    check(max(sizes.values()) == an["largest_cluster"], "largest cluster differs from summary.json")
    hist = collections.Counter(sizes.values())
    check([hist.get(s, 0) for s in range(1, len(an["size_histogram"]))] == an["size_histogram"][1:],
          f"cluster sizes {dict(hist)} vs size_histogram {an['size_histogram']}")
    deg = f.arrays["degree"]
    check(deg.sum() == 2 * an["edge_count"], f"degrees sum to {deg.sum()}, summary.json edge_count {an['edge_count']}")
    check(abs(deg.mean() - an["mean_degree"]) < 1e-12, "mean degree differs from summary.json")
    check(list(np.bincount(deg, minlength=len(an["degree_histogram"]))) == an["degree_histogram"], "degree histogram")
    check(np.any(f.arrays["velo"] != 0), "final.xyz: all velocities zero (the columns would not be tested)")

    traj = read_ase(run / "trajectory.xyz")
    expected = summary["steps"] // EVERY + 1
    check(len(traj) == expected, f"trajectory.xyz: ASE reads {len(traj)} frames, expected {expected}")
    for k, a in enumerate(traj):
        check(a.info["step"] == k * EVERY and len(a) == n, f"trajectory.xyz frame {k}: step {a.info['step']}")
    same_frame(traj[-1], own_reader(run / "trajectory.xyz"), "trajectory.xyz (last frame)")
    check(np.any(traj[0].get_positions() != traj[-1].get_positions()), "trajectory: the grains never moved")

    # The other way round: a state built and written by ASE, its own column order (species, here
    # ASE's chemical symbols "X", and pos first), with only the columns magrains requires plus
    # one of ASE's own: magrains takes the grain type from the type column, not from species.
    out = Atoms(positions=f.get_positions(), cell=f.cell, pbc=False)
    out.new_array("type", f.arrays["type"])
    for key in ("shape", "mu", "orientation", "cluster"):
        out.new_array(key, f.arrays[key])
    out.new_array("masses_of_ase", np.ones(len(f)))
    out.info.update({k: f.info[k] for k in ("Time", "step", "arena_sides", "arena_circumradius_d")})
    written = WORK / "by-ase.xyz"
    ase.io.write(written, out, format="extxyz",
                 columns=["symbols", "positions", "type", "orientation", "shape", "mu", "cluster", "masses_of_ase"])
    header = written.read_text().splitlines()[1]
    check("Properties=species:S:1:pos:R:3:type:S:1:orientation:R:4:shape:S:1:mu:R:1:cluster:I:1" in header,
          f"ASE wrote another layout than meant: {header}")
    own = own_reader(written)
    for i, x in enumerate(own["grains"]):
        check(abs(x["angle_rad"] - f.arrays["angle"][i]) < 1e-6 or
              abs(abs(x["angle_rad"] - f.arrays["angle"][i]) - 2 * math.pi) < 1e-6, f"by-ase.xyz grain {i}: angle")
    images = {}
    for name, state in (("original", run / "final.xyz"), ("by-ase", written)):
        png = WORK / f"{name}.png"
        r = subprocess.run([BIN, "render", str(state), "--color", "cluster", "--size", "400x400", "--out", str(png)],
                           capture_output=True, text=True)
        check(r.returncode == 0, f"magrains render {state}: {r.stderr.strip()}")
        images[name] = matplotlib.image.imread(str(png))
    a, b = images["original"], images["by-ase"]
    check(a.shape == b.shape, "the two pictures differ in size")
    background = np.all(a == a[0, 0], axis=-1).mean()
    check(background < 0.95, f"the original picture is {background:.0%} background: nothing drawn?")
    diff = np.abs(a - b).max(axis=-1)
    check((diff > 0.1).mean() < 0.001, f"the state written by ASE is drawn differently: {(diff > 0.1).mean():.2%} of pixels")
    polygon_types(WORK / "types")
    print(f"xyz_ase_test: PASS ({n} grains, {len(traj)} trajectory frames, ASE {ase.__version__})")


def polygon_types(work):
    """A [[types]] scene of hexagons, vertex-list quadrilaterals and small disks: ASE reads its
    shape columns plainly, the sizes in radius and the quadrilateral's vertices in vertex_x and
    vertex_y (body frame, centroid at the origin: their shoelace area is the polygon's)."""
    work.mkdir(parents=True)
    config = work / "types.toml"
    config.write_text('[scene]\nn_grains = 30\narena_diameter_d = 16\n[propulsion]\nt_off_s = 0.5\n'
                      '[[types]]\nfraction = 0.3\nshape = "hexagon"\ncircumradius_d = 0.7\nmoment = 2\n'
                      '[[types]]\nfraction = 0.3\nvertices = [[0, 0], [1, 0], [1.2, 0.6], [0, 0.8]]\nmoment = -1\n'
                      '[[types]]\nfraction = 0.4\nshape = "disk"\ndiameter_d = 0.7\n')
    subprocess.run([BIN, "run", str(config), "--out", str(work / "run")], check=True, stderr=subprocess.DEVNULL)
    f = ase.io.read(str(work / "run" / "final.xyz"))
    shapes = collections.Counter(f.arrays["shape"])
    check(shapes == {"hexagon": 9, "polygon4": 9, "disk": 12}, f"types: shapes {dict(shapes)}")
    check(set(f.arrays["type"]) == {"type1", "type2", "type3"}, "types: the three types")
    radius = {s: set(f.arrays["radius"][f.arrays["shape"] == s]) for s in shapes}
    check(radius["hexagon"] == {0.7} and radius["disk"] == {0.35}, f"types: radii {radius}")
    vx, vy = f.arrays["vertex_x"], f.arrays["vertex_y"]
    check(vx.shape == (30, 8) and vy.shape == (30, 8), f"types: vertex columns of shape {vx.shape}")
    for i in np.flatnonzero(f.arrays["shape"] == "polygon4"):
        x, y = vx[i, :4], vy[i, :4]
        area = 0.5 * sum(x[j] * y[(j + 1) % 4] - x[(j + 1) % 4] * y[j] for j in range(4))
        centroid = (x.mean(), y.mean())
        check(abs(area - 0.78) < 1e-12 and np.all(vx[i, 4:] == 0), f"types: grain {i}'s vertices {x} {y}")
        check(abs(centroid[0]) < 0.1 and abs(centroid[1]) < 0.1, f"types: grain {i} not about its centroid")
    check(np.all(vx[f.arrays["shape"] != "polygon4"] == 0), "types: vertex columns of regular shapes not 0")


if __name__ == "__main__":
    main()

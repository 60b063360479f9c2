#!/usr/bin/env python3
"""Paired speed benchmark of two magrains builds (and the authors' program) on one machine.

  bench-speed.py run BASE NEW [--authors SELFMAG] [--reps 3] [--seed 11] [--work DIR]
      `magrains run configs/reference.toml --seed S` with the old build BASE and the new
      build NEW, interleaved (BASE, NEW, BASE, NEW, ...), REPS times each; with --authors,
      the authors' program (selfMag) on the same scene (DD, mu_1/mu_2 = 5, 150 + 150 disks,
      its input from scripts/authors-runs.sh --params) in the same interleaved order, on
      the first --authors-reps repeats (default 1: it needs many times the CPU; the ratio
      measured is in docs/speed-vs-error.md, "The speed-up"). CPU time is the process's
      user + system time (getrusage of the child, all its threads), robust to the load
      other programs put on the machine.
  bench-speed.py movie BASE NEW [--reps 3] [--size 1280x720] [--work DIR]
      `magrains movie` of the default scene, interleaved as above; wall time and CPU time,
      and the per-stage line each build prints.

Prints a markdown report on stdout: the machine (lscpu model name, cores, load), the
commands, every repeat, the medians and the ratios. Only the ratios carry over to another
machine (docs/speed-vs-error.md, docs/video.md).
"""
import argparse
import os
import shutil
import statistics
import subprocess
import sys
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def machine():
    model = "unknown CPU"
    try:
        for line in subprocess.run(["lscpu"], capture_output=True, text=True).stdout.splitlines():
            if line.startswith("Model name:"):
                model = line.split(":", 1)[1].strip()
    except OSError:
        pass
    return f"{model}, {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}"


def timed(cmd, cwd, stdout=None):
    """Runs cmd; returns (wall s, CPU s of the child and its threads, stderr text)."""
    t0 = time.monotonic()
    with open(os.path.join(cwd, "stderr.txt"), "w") as err:
        p = subprocess.Popen(cmd, cwd=cwd, stdout=stdout or subprocess.DEVNULL, stderr=err)
        _, status, ru = os.wait4(p.pid, 0)
    wall = time.monotonic() - t0
    text = open(os.path.join(cwd, "stderr.txt")).read()
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"bench-speed: {' '.join(cmd)} failed in {cwd}:\n{text[-2000:]}")
    return wall, ru.ru_utime + ru.ru_stime, text


def fresh(path):
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def authors_params(seed):
    return subprocess.run([os.path.join(REPO, "scripts", "authors-runs.sh"), "--params", "DD", "5", "150", "150",
                           str(seed)], capture_output=True, text=True, check=True).stdout


def median(xs):
    return statistics.median(xs) if xs else float("nan")


def paired(rows, key):
    return ", ".join("%.2f" % (r["base"][key] / r["new"][key]) for r in rows)


def cell(row, name, key):
    return f"{row[name][key]:.2f}" if name in row else "-"


def report(title, commands, rows, columns):
    print(f"## {title}\n")
    print(f"Machine: {machine()}.\n")
    for name, cmd in commands:
        print(f"- {name}: `{cmd}`")
    print()
    names = [n for n, _ in commands]
    print("| repeat | " + " | ".join(f"{n} {c}" for n in names for c, _ in columns) + " |")
    print("|---" * (1 + len(names) * len(columns)) + "|")
    for i, row in enumerate(rows):
        print(f"| {i + 1} | " + " | ".join(cell(row, n, k) for n in names for _, k in columns) + " |")
    med = {n: {k: median([r[n][k] for r in rows if n in r]) for _, k in columns} for n in names}
    print("| median | " + " | ".join(f"{med[n][k]:.2f}" for n in names for _, k in columns) + " |\n")
    return med


def bench_run(a):
    config = os.path.join(REPO, "configs", "reference.toml")
    progs = [("base", a.base), ("new", a.new)]
    commands = [(n, f"{b} run {config} --seed {a.seed}") for n, b in progs]
    if a.authors:
        commands.append(("authors", f"{a.authors} params.ini  (scripts/authors-runs.sh --params DD 5 150 150 {a.seed})"))
    rows = []
    for rep in range(a.reps):
        row = {}
        for name, binary in progs:
            d = fresh(os.path.join(a.work, f"{name}-{rep}"))
            wall, cpu, _ = timed([binary, "run", config, "--seed", str(a.seed), "--out", d], d)
            row[name] = {"cpu": cpu, "wall": wall}
            print(f"bench-speed: {name} repeat {rep + 1}: {cpu:.2f} s CPU", file=sys.stderr)
        if a.authors and rep < a.authors_reps:
            d = fresh(os.path.join(a.work, f"authors-{rep}"))
            with open(os.path.join(d, "params.ini"), "w") as f:
                f.write(authors_params(a.seed))
            wall, cpu, _ = timed([a.authors, "params.ini"], d)
            row["authors"] = {"cpu": cpu, "wall": wall}
            print(f"bench-speed: authors repeat {rep + 1}: {cpu:.2f} s CPU", file=sys.stderr)
        rows.append(row)
    med = report("One run of the reference scene", commands, rows, [("CPU s", "cpu"), ("wall s", "wall")])
    print(f"CPU ratio base / new: **{med['base']['cpu'] / med['new']['cpu']:.2f}** "
          f"(paired repeats: {paired(rows, 'cpu')})")
    if a.authors:
        print(f"CPU ratio authors / base: {med['authors']['cpu'] / med['base']['cpu']:.1f}; "
              f"authors / new: **{med['authors']['cpu'] / med['new']['cpu']:.1f}**")


def bench_movie(a):
    progs = [("base", a.base), ("new", a.new)]
    commands = [(n, f"{b} movie --size {a.size} --out movie.mp4") for n, b in progs]
    rows, stages = [], {}
    for rep in range(a.reps):
        row = {}
        for name, binary in progs:
            d = fresh(os.path.join(a.work, f"movie-{name}-{rep}"))
            wall, cpu, err = timed([binary, "movie", "--size", a.size, "--out", os.path.join(d, "movie.mp4")], d)
            row[name] = {"cpu": cpu, "wall": wall}
            stages[name] = [l for l in err.splitlines() if "per frame" in l][-1:]
            print(f"bench-speed: movie {name} repeat {rep + 1}: {wall:.2f} s wall, {cpu:.2f} s CPU", file=sys.stderr)
        rows.append(row)
    med = report(f"Movie of the default scene at {a.size}", commands, rows, [("wall s", "wall"), ("CPU s", "cpu")])
    print(f"Wall ratio base / new: **{med['base']['wall'] / med['new']['wall']:.2f}** "
          f"(paired repeats: {paired(rows, 'wall')}); "
          f"CPU ratio {med['base']['cpu'] / med['new']['cpu']:.2f}\n")
    for name, lines in stages.items():
        for line in lines:
            print(f"{name}, last repeat: `{line}`\n")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="what", required=True)
    for what in ("run", "movie"):
        s = sub.add_parser(what)
        s.add_argument("base")
        s.add_argument("new")
        s.add_argument("--reps", type=int, default=3)
        s.add_argument("--work", default="/tmp/bench-speed")
        if what == "run":
            s.add_argument("--authors")
            s.add_argument("--authors-reps", type=int, default=1, help="repeats of the authors' program (each many times a magrains run's CPU)")
            s.add_argument("--seed", type=int, default=11)
        else:
            s.add_argument("--size", default="1280x720")
    a = p.parse_args()
    a.base, a.new = os.path.abspath(a.base), os.path.abspath(a.new)
    if getattr(a, "authors", None):
        a.authors = os.path.abspath(a.authors)
    os.makedirs(a.work, exist_ok=True)
    (bench_run if a.what == "run" else bench_movie)(a)


if __name__ == "__main__":
    main()

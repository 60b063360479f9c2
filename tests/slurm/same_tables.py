#!/usr/bin/env python3
"""Checks that two CSV tables hold the same rows, read with Python's csv module (not the
project's reader): same header, same number of rows, no row twice, and cell for cell the same
text in every column but the ignored ones. Usage:
    same_tables.py A.csv B.csv [--key COLUMN] [--ignore COL,COL...]
Rows are matched by --key (default: the first column); order may differ. Exit 1 with one
line naming the first difference."""
import csv
import sys


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        sys.exit(f"same_tables: {path}: empty")
    return rows[0], rows[1:]


def main(argv):
    args, key, ignore = [], None, set()
    it = iter(argv)
    for a in it:
        if a == "--key":
            key = next(it)
        elif a == "--ignore":
            ignore = set(next(it).split(","))
        else:
            args.append(a)
    if len(args) != 2:
        sys.exit(__doc__)
    (ha, ra), (hb, rb) = read(args[0]), read(args[1])
    if ha != hb:
        sys.exit(f"same_tables: {args[0]} and {args[1]}: headers differ")
    missing = ignore - set(ha)
    if missing:
        sys.exit(f"same_tables: {args[0]}: no column {sorted(missing)[0]} to ignore")
    k = ha.index(key) if key else 0
    tables = []
    for path, rows in ((args[0], ra), (args[1], rb)):
        by_key = {}
        for n, r in enumerate(rows, start=2):
            if len(r) != len(ha):
                sys.exit(f"same_tables: {path}:{n}: {len(r)} cells, header has {len(ha)}")
            if r[k] in by_key:
                sys.exit(f"same_tables: {path}:{n}: {ha[k]} {r[k]} twice")
            by_key[r[k]] = r
        tables.append(by_key)
    a, b = tables
    for name in sorted(a.keys() ^ b.keys()):
        where = args[1] if name in a else args[0]
        sys.exit(f"same_tables: {where}: no row with {ha[k]} {name}")
    for name in sorted(a):
        for col, x, y in zip(ha, a[name], b[name]):
            if col not in ignore and x != y:
                sys.exit(f"same_tables: {ha[k]} {name}: {col} is {x} in {args[0]}, {y} in {args[1]}")
    print(f"same_tables: {len(a)} rows equal ({args[0]}, {args[1]}; ignored: {','.join(sorted(ignore)) or 'none'})")


if __name__ == "__main__":
    main(sys.argv[1:])

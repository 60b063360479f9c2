#!/usr/bin/python3
"""Checks real summary.json files against the JSON Schema committed in the repository
(docs/schemas/summary.schema.json), with the jsonschema package, not the project's code: runs
of all four mixtures, both friction models, the three ways a run stops, and a sweep's run
folder. Also checks that the schema can fail: a document with a key missing, a key of the
wrong type or an unknown key is refused.
Usage: summary_schema_test.py MAGRAINS SOURCE_DIR WORK_DIR"""
import copy
import json
import shutil
import subprocess
import sys
from pathlib import Path

import jsonschema

BIN, SRC, WORK = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
SMALL = ["--set", "scene.n_grains=20", "--set", "scene.arena_diameter_d=12", "--set", "propulsion.t_off_s=0.3"]
RUNS = {  # name: extra --set values
    "DD": ["scene.mixture=DD"],
    "TT": ["scene.mixture=TT"],
    "DT-seed-friction": ["scene.mixture=DT", "physics.base_friction=seed"],
    "TD-t_max": ["scene.mixture=TD", "stop.t_max_s=0.2"],
}


def fail(what):
    sys.exit(f"summary_schema_test: FAIL: {what}")


def main():
    shutil.rmtree(WORK, ignore_errors=True)
    WORK.mkdir(parents=True)
    schema = json.loads((SRC / "docs/schemas/summary.schema.json").read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)

    files = []
    for name, sets in RUNS.items():
        args = [BIN, "run", *SMALL, *[x for s in sets for x in ("--set", s)], "--out", str(WORK / name)]
        subprocess.run(args, check=True, stderr=subprocess.DEVNULL)
        files.append(WORK / name / "summary.json")
    (WORK / "sweep.toml").write_text('[sweep]\nmixture = ["TD"]\ndipole_ratio = [5]\nmix_ratio = [0.333]\nseeds = 1\n'
                                     "[scene]\nn_grains = 20\narena_diameter_d = 12.0\n[propulsion]\nt_off_s = 0.3\n")
    subprocess.run([BIN, "sweep", str(WORK / "sweep.toml"), "--out", str(WORK / "sweep")], check=True,
                   stderr=subprocess.DEVNULL)
    files += sorted((WORK / "sweep").glob("*/summary.json"))
    if len(files) != len(RUNS) + 1:
        fail(f"expected {len(RUNS) + 1} summary.json files, found {len(files)}")

    reasons = set()
    for f in files:
        doc = json.loads(f.read_text())
        errors = sorted(validator.iter_errors(doc), key=lambda e: list(e.path))
        if errors:
            e = errors[0]
            fail(f"{f}: {'/'.join(map(str, e.path)) or '(top)'}: {e.message}")
        reasons.add(doc["stop_reason"])
    if "t_max" not in reasons or not reasons & {"kinetic_energy", "at_rest"}:
        fail(f"the runs did not stop in the ways meant: {sorted(reasons)}")

    good = json.loads(files[0].read_text())
    broken = {
        "a key missing": lambda d: d["analysis"].pop("mean_degree_type1"),
        "a count of the wrong type": lambda d: d["analysis"].__setitem__("cluster_count", "11"),
        "an unknown key": lambda d: d.__setitem__("frobnicate", 1),
        "an unknown stop reason": lambda d: d.__setitem__("stop_reason", "bored"),
        "a cluster without a shape": lambda d: d["analysis"]["clusters"][0].pop("shape"),
    }
    for what, breaks in broken.items():
        doc = copy.deepcopy(good)
        breaks(doc)
        if validator.is_valid(doc):
            fail(f"the schema accepts a summary.json with {what}")
    print(f"summary_schema_test: PASS ({len(files)} files valid; stop reasons {sorted(reasons)}; "
          f"{len(broken)} broken ones refused)")


if __name__ == "__main__":
    main()

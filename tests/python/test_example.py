"""docs/examples/dipole_ratio.py, the notebook-style example, runs to the end (well under a
minute) and writes its two figures: <k_1> against mu_1/mu_2, and a final state."""

import os
import subprocess
import sys

from conftest import SOURCE

EXAMPLE = SOURCE / "docs" / "examples" / "dipole_ratio.py"


def test_example_runs_and_writes_its_figures(tmp_path):
    env = {**os.environ, "MAGRAINS_EXAMPLE_OUT": str(tmp_path), "MPLBACKEND": "Agg"}
    r = subprocess.run([sys.executable, str(EXAMPLE)], capture_output=True, text=True, env=env, timeout=60)
    assert r.returncode == 0, r.stderr
    assert "mu_1/mu_2 = 5: <k_1> =" in r.stdout
    for name in ("k1-vs-dipole-ratio.png", "final-state.png"):
        assert (tmp_path / name).read_bytes().startswith(b"\x89PNG"), name

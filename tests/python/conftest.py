"""Fixtures of the Python module's tests (tests/python/CMakeLists.txt runs each file under
CTest, label python, with PYTHONPATH naming the build tree's package and MAGRAINS_BINARY the
command line they are compared with)."""

import os
import pathlib
import subprocess

import pytest

BINARY = os.environ.get("MAGRAINS_BINARY", "build/magrains")
SOURCE = pathlib.Path(os.environ.get("MAGRAINS_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))

# 40 grains on a 14 d platform, propelled for 0.3 s: a whole run in well under a second.
SMALL_SCENE = """[scene]
mixture = "DT"
n_grains = 40
arena_diameter_d = 14.0
dipole_ratio = 3.0
[propulsion]
t_off_s = 0.3
[output]
series_every_steps = 50
"""


@pytest.fixture
def small_scene(tmp_path):
    path = tmp_path / "small.toml"
    path.write_text(SMALL_SCENE)
    return path


def cli(*args, check=True):
    """Runs the magrains command; returns the CompletedProcess (text)."""
    r = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"magrains {' '.join(map(str, args))}: exit {r.returncode}: {r.stderr}")
    return r


def cli_error_line(*args):
    """The one line the command prints for a bad input, without "magrains: " (exit status 2)."""
    r = cli(*args, check=False)
    assert r.returncode == 2, (args, r.returncode, r.stderr)
    lines = [l for l in r.stderr.splitlines() if l.startswith("magrains: ") and "warning" not in l]
    assert len(lines) == 1, r.stderr
    return lines[0][len("magrains: "):]

"""sweep() runs a sweep file as `magrains sweep` does and returns its results.csv (the same
rows and figures as the command's, as a pandas DataFrame, or a dict of numpy arrays without
pandas); panel() draws the command's panel from the sweep's run folders."""

import csv
import sys

import numpy as np
import pytest

import magrains
from magrains import _convert
from conftest import cli

# Two dipole ratios and two impulse periods (an extra axis, a column of its own), two seeds
# each: eight runs of eight grains.
TINY_SWEEP = """[sweep]
mixture = ["TD"]
dipole_ratio = [1, 5]
mix_ratio = [0.5]
"propulsion.period_steps" = [5, 10]
seeds = 2
[scene]
n_grains = 8
arena_diameter_d = 9.0
[propulsion]
t_off_s = 0.05
"""
TIMING = {"wall_seconds", "cpu_seconds"}


@pytest.fixture(scope="module")
def swept(tmp_path_factory):
    d = tmp_path_factory.mktemp("sweep")
    spec = d / "sweep.toml"
    spec.write_text(TINY_SWEEP)
    table = magrains.sweep(spec, out=d / "py", jobs=2)
    cli("sweep", spec, "--out", d / "cli", "--jobs", "2")
    return d, spec, table


def test_sweep_table_is_the_commands_results_csv(swept):
    pandas = pytest.importorskip("pandas")
    d, _, table = swept
    assert isinstance(table, pandas.DataFrame)
    with open(d / "cli" / "results.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(table) == len(rows) == 8
    for name in rows[0]:
        if name in TIMING or name == "dir":
            continue
        ours = [str(v) for v in table[name]]
        theirs = [r[name] for r in rows]
        if table[name].dtype.kind in "if":
            assert np.allclose(table[name].to_numpy(dtype=float), [float(v) for v in theirs], rtol=1e-9,
                               equal_nan=True), name
        else:
            assert ours == theirs, name


def test_without_pandas_the_table_is_numpy_columns(swept, monkeypatch):
    d, _, _ = swept
    monkeypatch.setitem(sys.modules, "pandas", None)  # import pandas now raises ImportError
    cols = _convert.read_table(d / "py" / "results.csv")
    assert isinstance(cols, dict) and len(cols["seed"]) == 8
    # Numbers as int64 or float64 as their cells read (pandas' rule), text as str.
    assert cols["seed"].dtype == np.int64 and cols["simulated_time_s"].dtype == np.float64
    assert cols["stop_reason"].dtype.kind == "U"


def test_panel_from_the_sweep_writes_its_picture(swept, tmp_path):
    d, spec, _ = swept
    out = tmp_path / "panel.png"
    pictures = magrains.panel(from_sweep=spec, rows="scene.dipole_ratio", cols="propulsion.period_steps",
                              sweep_out=d / "py", out=out, cell_px=120)
    assert pictures == [str(out)]
    assert out.read_bytes().startswith(b"\x89PNG")


def test_panel_bad_axis_is_the_commands_message(swept, tmp_path):
    from conftest import cli_error_line
    d, spec, _ = swept
    args = dict(from_sweep=spec, rows="scene.nope", cols="scene.dipole_ratio", sweep_out=d / "py", out=tmp_path / "p.png")
    with pytest.raises(magrains.InputError) as e:
        magrains.panel(**args)
    assert str(e.value) == cli_error_line("panel", "--from-sweep", spec, "--rows", "scene.nope", "--cols",
                                          "scene.dipole_ratio", "--sweep-out", d / "py", "--out", tmp_path / "p.png")

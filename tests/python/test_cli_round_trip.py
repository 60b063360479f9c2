"""The module's run of a config and seed is the command's run: the same final state bit for
bit (final.xyz byte for byte), the same figures in summary.json, the same series.csv; and a
Simulation stepped to its stop reaches that same state."""

import json

import numpy as np

import magrains
from conftest import cli

# What differs from one run to the next of the same scene: how long it took.
TIMING_KEYS = {"wall_seconds", "cpu_seconds", "steps_per_second", "timings_s", "files"}


def run_both(scene, seed, tmp_path, sets=()):
    cli_dir, py_dir = tmp_path / "cli", tmp_path / "py"
    args = ["run", scene, "--seed", seed, "--out", cli_dir]
    for s in sets:
        args += ["--set", s]
    cli(*args)
    overrides = dict(s.split("=", 1) for s in sets)
    result = magrains.run(magrains.config(scene, seed=seed, overrides=overrides))
    result.write(py_dir)
    return cli_dir, py_dir, result


def test_final_state_and_files_are_the_commands_bit_for_bit(small_scene, tmp_path):
    cli_dir, py_dir, result = run_both(small_scene, 7, tmp_path, sets=["scene.mix_ratio=0.5"])
    for name in ("final.xyz", "config.toml", "series.csv"):
        assert (py_dir / name).read_bytes() == (cli_dir / name).read_bytes(), name
    a = json.loads((cli_dir / "summary.json").read_text())
    b = json.loads((py_dir / "summary.json").read_text())
    assert {k: v for k, v in a.items() if k not in TIMING_KEYS} == {k: v for k, v in b.items() if k not in TIMING_KEYS}
    summary = result.summary
    assert summary["analysis"] == a["analysis"]
    assert result.analysis.figures == a["analysis"]
    assert result.stop_reason == a["stop_reason"]


def test_arrays_equal_the_commands_final_xyz_exactly(small_scene, tmp_path):
    cli_dir, _, result = run_both(small_scene, 3, tmp_path)
    saved = magrains.read_state(cli_dir / "final.xyz")
    for name in ("positions_d", "angles_rad", "velocities_dps", "omegas_radps", "mu"):
        assert np.array_equal(getattr(saved, name), getattr(result.state, name)), name
    assert np.array_equal(saved.types, result.state.types)
    assert list(saved.shapes) == list(result.state.shapes)
    assert saved.time_s == result.state.time_s and saved.step == result.state.step
    # The analysis of the state read back is the run's.
    assert magrains.analyse(saved).figures == json.loads((cli_dir / "summary.json").read_text())["analysis"]


def test_series_columns_are_series_csv(small_scene, tmp_path):
    cli_dir, _, result = run_both(small_scene, 2, tmp_path)
    lines = (cli_dir / "series.csv").read_text().splitlines()
    header = lines[0].split(",")
    assert list(result.series) == header
    rows = [l.split(",") for l in lines[1:]]
    for j, name in enumerate(header):
        assert np.array_equal(result.series[name], np.array([float(r[j]) for r in rows])), name


def test_simulation_stepped_to_its_stop_is_run(small_scene):
    cfg = magrains.config(small_scene, seed=5)
    result = magrains.run(cfg)
    sim = magrains.Simulation(cfg)
    assert sim.stop_reason is None and sim.steps == 0
    while sim.stop_reason is None:
        sim.step(37)
    assert sim.stop_reason == result.stop_reason
    assert sim.steps == result.state.step and sim.time_s == result.state.time_s
    assert sim.state.xyz() == result.state.xyz()


def test_the_default_scene_is_configs_default_toml():
    from conftest import SOURCE
    text = (SOURCE / "configs" / "default.toml").read_text()
    assert magrains.config().toml == magrains.config(toml=text).toml
    assert magrains.config().n_grains == 300

"""Each bad input raises magrains.InputError (a ValueError) whose message is the one line the
command prints after "magrains: " for the same bad config, override, seed or flag."""

import pytest

import magrains
from conftest import cli_error_line


@pytest.fixture
def bad_toml(tmp_path):
    p = tmp_path / "bad.toml"
    p.write_text("[scene]\nn_grains = 30\nnot_a_key = 1\n")
    return p


@pytest.fixture
def broken_toml(tmp_path):
    p = tmp_path / "broken.toml"
    p.write_text("[scene\nn_grains = 30\n")
    return p


def same_line(call, *cli_args):
    with pytest.raises(magrains.InputError) as e:
        call()
    assert isinstance(e.value, ValueError)
    assert str(e.value) == cli_error_line(*cli_args)
    assert "\n" not in str(e.value)


def test_unknown_key_in_a_file(bad_toml):
    same_line(lambda: magrains.config(bad_toml), "run", bad_toml, "--out", bad_toml.parent / "o")


def test_toml_syntax_error(broken_toml):
    same_line(lambda: magrains.config(broken_toml), "run", broken_toml, "--out", broken_toml.parent / "o")


def test_missing_file(tmp_path):
    missing = tmp_path / "nope.toml"
    same_line(lambda: magrains.config(missing), "run", missing, "--out", tmp_path / "o")


@pytest.mark.parametrize("key, value", [("scene.n_grains", "-3"), ("scene.no_such_key", "1"),
                                        ("physics.dt_s", "fast"), ("scene.mixture", "XX"), ("nosection", "1")])
def test_bad_override(small_scene, key, value):
    same_line(lambda: magrains.config(small_scene, overrides={key: value}),
              "run", small_scene, "--set", f"{key}={value}", "--out", small_scene.parent / "o")


def test_bad_override_as_a_python_value(small_scene):
    same_line(lambda: magrains.config(small_scene, **{"scene.n_grains": -3}),
              "run", small_scene, "--set", "scene.n_grains=-3", "--out", small_scene.parent / "o")


@pytest.mark.parametrize("seed", [-1, 2**62 + 1])
def test_seed_out_of_range(small_scene, seed):
    same_line(lambda: magrains.config(small_scene, seed=seed), "run", small_scene, "--seed", seed, "--out",
              small_scene.parent / "o")


@pytest.mark.parametrize("kwargs, flags", [({"color": "rainbow"}, ["--color", "rainbow"]),
                                           ({"size": "10x10"}, ["--size", "10x10"]),
                                           ({"msaa": 3}, ["--msaa", "3"]), ({"dpi": 5}, ["--dpi", "5"])])
def test_bad_render_options(small_scene, tmp_path, kwargs, flags):
    s = magrains.State([[0.0, 0.0]], [1])
    same_line(lambda: magrains.render(s, tmp_path / "x.png", **kwargs), "render", small_scene, *flags, "--out",
              tmp_path / "x.png")


def test_bad_render_output(small_scene, tmp_path):
    s = magrains.State([[0.0, 0.0]], [1])
    for out in (tmp_path / "x.jpg", tmp_path / "no" / "x.png", tmp_path):
        same_line(lambda: magrains.render(s, out), "render", small_scene, "--out", out)


def test_unreadable_state(tmp_path):
    p = tmp_path / "bad.xyz"
    p.write_text("2\nnot a header\n")
    same_line(lambda: magrains.read_state(p), "analyse", p)


def test_bad_arrays_name_the_array():
    with pytest.raises(magrains.InputError, match=r"^State: types: expected shape \(2,\)"):
        magrains.State([[0.0, 0.0], [1.0, 0.0]], [1])
    with pytest.raises(magrains.InputError, match=r"^State: types: row 1: expected 1 or 2 \(got 3\)$"):
        magrains.State([[0.0, 0.0], [1.0, 0.0]], [1, 3])
    with pytest.raises(magrains.InputError, match=r"^State: shapes: row 0: expected \"disk\" or \"triangle\""):
        magrains.State([[0.0, 0.0]], [1], ["square"])
    with pytest.raises(magrains.InputError, match=r"^State: positions_d: not a finite number at row 0$"):
        magrains.State([[float("nan"), 0.0]], [1])


def test_bad_sweep_file(tmp_path):
    p = tmp_path / "sweep.toml"
    p.write_text("[sweep]\nmixture = [\"QQ\"]\nseeds = 1\n")
    same_line(lambda: magrains.sweep(p, out=tmp_path / "out"), "sweep", p, "--out", tmp_path / "out")

"""The module's numpy arrays: the shapes and dtypes docs/python.md gives, a State built from
arrays analysed like the state it came from, the contact graph's edges as an (E, 2) array
and as a networkx graph of the same edges, and pictures as (H, W, 4) uint8 RGBA."""

import numpy as np
import pytest

import magrains


@pytest.fixture(scope="module")
def result(tmp_path_factory):
    from conftest import SMALL_SCENE
    return magrains.run(magrains.config(toml=SMALL_SCENE, seed=4))


def test_state_arrays_have_one_row_per_grain(result):
    s = result.state
    n = s.n
    assert n == len(s) == 40
    for name, shape, dtype in [("positions_d", (n, 2), np.float64), ("velocities_dps", (n, 2), np.float64),
                               ("angles_rad", (n,), np.float64), ("omegas_radps", (n,), np.float64),
                               ("mu", (n,), np.float64), ("types", (n,), np.int64)]:
        a = getattr(s, name)
        assert a.shape == shape and a.dtype == dtype, name
    assert s.shapes.shape == (n,) and s.shapes.dtype.kind == "U"
    assert set(s.shapes) == {"disk", "triangle"}  # DT: type 1 disks, type 2 triangles
    assert set(s.shapes[s.types == 1]) == {"disk"}
    assert set(s.types) == {1, 2}


def test_analysis_arrays(result):
    a = result.analysis
    n = result.state.n
    assert a.edges.ndim == 2 and a.edges.shape[1] == 2 and a.edges.dtype == np.int64
    assert np.all(a.edges[:, 0] < a.edges[:, 1])
    assert a.degree.shape == (n,) and a.degree.dtype == np.int64
    assert a.cluster.shape == (n,) and a.cluster.dtype == np.int64
    # Each contact adds one to the degree of both grains.
    assert np.array_equal(np.bincount(a.edges.ravel(), minlength=n), a.degree)
    assert a["mean_degree"] == pytest.approx(2 * len(a.edges) / n)
    assert np.array_equal(result.edges, a.edges)


def test_state_from_arrays_is_analysed_like_the_original(result):
    s = result.state
    rebuilt = magrains.State(s.positions_d, s.types, s.shapes, angles_rad=s.angles_rad, mu=s.mu,
                             velocities_dps=s.velocities_dps, omegas_radps=s.omegas_radps,
                             arena_sides=s.arena_sides, arena_diameter_d=s.arena_diameter_d,
                             time_s=s.time_s, step=s.step)
    assert rebuilt.xyz() == s.xyz()
    assert magrains.analyse(rebuilt).figures == result.analysis.figures


def test_two_touching_disks_are_one_contact():
    # Disks of diameter d whose centres are 1 d apart touch; a third 3 d away touches neither.
    s = magrains.State(np.array([[0.0, 0.0], [1.0, 0.0], [4.0, 0.0]]), [1, 2, 1])
    a = magrains.analyse(s)
    assert a.edges.tolist() == [[0, 1]]
    assert a.degree.tolist() == [1, 1, 0]
    assert a["cluster_count"] == 2


def test_graph_has_the_edges_and_grain_attributes(result):
    networkx = pytest.importorskip("networkx")
    g = result.graph()
    assert isinstance(g, networkx.Graph)
    assert g.number_of_nodes() == result.state.n
    assert sorted(tuple(sorted(e)) for e in g.edges) == [tuple(e) for e in result.edges.tolist()]
    assert g.nodes[0]["type"] == int(result.state.types[0])
    assert networkx.number_connected_components(g) == result.analysis["cluster_count"]


def test_render_returns_rgba_of_the_size_asked(result):
    image = magrains.render(result, size=(320, 240), color="cluster", contacts=True)
    assert image.shape == (240, 320, 4) and image.dtype == np.uint8
    assert np.all(image[..., 3] == 255)           # an opaque background
    assert len(np.unique(image.reshape(-1, 4), axis=0)) > 10  # something is drawn
    clear = magrains.render(result.state, size="64x48", transparent=True, msaa=1)
    assert clear.shape == (48, 64, 4) and clear[0, 0, 3] == 0


@pytest.mark.parametrize("ext, magic", [(".png", b"\x89PNG"), (".svg", b"<?xml"), (".pdf", b"%PDF")])
def test_render_writes_the_format_of_the_extension(result, tmp_path, ext, magic):
    out = tmp_path / ("state" + ext)
    assert magrains.render(result, out, size=(200, 150)) == out
    assert out.read_bytes().startswith(magic)

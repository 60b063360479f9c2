"""magrains from Python: scenes, runs, analysis, pictures, sweeps and panels of self-propelled
magnetic grains, built from the same C++ libraries as the ``magrains`` command (docs/python.md).

    import magrains
    cfg = magrains.config("configs/quick.toml", seed=3, overrides={"scene.n_grains": 60})
    result = magrains.run(cfg)
    result.state.positions_d          # (N, 2) float64, in d
    result.analysis["mean_degree_type1"]
    image = magrains.render(result, color="cluster", contacts=True, size=(800, 600))

Bad input raises magrains.InputError (a ValueError) with the line the command prints after
"magrains: "; Ctrl-C during a long call raises KeyboardInterrupt.
"""

import os
import warnings

from ._magrains import (  # noqa: F401  (the module's API)
    Analysis,
    Config,
    InputError,
    RunResult,
    RuntimeFailure,
    Simulation,
    State,
    __version__,
    analyse,
    read_state,
)
from . import _magrains
from ._convert import graph_of, override_text, read_table, series_of

__all__ = ["Analysis", "Config", "InputError", "RunResult", "RuntimeFailure", "Simulation", "State",
           "analyse", "config", "panel", "read_state", "render", "run", "sweep"]


def config(path=None, *, toml=None, seed=None, overrides=None, **kw):
    """A validated scene: the TOML file `path`, or the TOML text `toml`, or the default scene;
    `seed` overrides scene.seed; `overrides` (a dict) and keyword arguments set keys by their
    --set names: config(overrides={"scene.n_grains": 30}) or config(**{"scene.n_grains": 30}).
    Values are bool, int, float or str (a str as typed after --set key=)."""
    if path is not None and toml is not None:
        raise InputError("config: give path or toml, not both")
    sets = [override_text(k, v) for k, v in {**(overrides or {}), **kw}.items()]
    return _magrains._resolve_config(os.fspath(path) if path is not None else "", toml, "<toml>",
                                     seed, sets)


def _config_of(scene):
    if isinstance(scene, Config):
        return scene
    return config(scene)  # a path, or None: the default scene


def run(scene=None, *, progress=False, trajectory=None):
    """Runs a scene (a Config, a TOML path, or None for the default scene) to its stop, as
    `magrains run` does, and returns a RunResult. `progress` prints the progress line on
    stderr; `trajectory` (a path) streams trajectory.xyz when output.trajectory_every_steps > 0."""
    return _magrains._run(_config_of(scene), progress, os.fspath(trajectory) if trajectory else "")


def _add_result_helpers():
    RunResult.series = property(lambda r: series_of(r.series_csv),
                                doc="series.csv: a dict of its columns as numpy arrays")
    RunResult.graph = lambda r: graph_of(r.state, r.edges)
    RunResult.graph.__doc__ = "The contact graph of the final state as a networkx.Graph"
    Analysis.graph = lambda a: graph_of(a.state, a.edges)
    Analysis.graph.__doc__ = "The contact graph as a networkx.Graph (nodes carry type, shape, x_d, y_d)"


_add_result_helpers()


def _size_text(size):
    if isinstance(size, str):
        return size
    w, h = size
    return f"{w}x{h}"


def render(what, out=None, *, color="type", contacts=False, markers=True, headings=True, transparent=False,
           size=(1600, 1200), msaa=4, title=None, caption=None, dpi=0):
    """Draws a State, a RunResult, a Simulation or an Analysis as `magrains render` does. With
    `out` (.png, .svg or .pdf) writes the file and returns its path; without, returns the
    picture as an (H, W, 4) uint8 RGBA array. color: type, cluster or degree; size: (W, H)
    or "WxH" in pixels; msaa: 1, 2, 4, 8 or 16; title: default the scene's (a RunResult's or
    Simulation's config), caption: default "t = ... s"."""
    cfg = getattr(what, "config", None)
    state = what.state if hasattr(what, "state") else what
    result = _magrains._render(state, cfg, os.fspath(out) if out is not None else None, color, contacts, markers,
                               headings, transparent, _size_text(size), msaa, title, caption, float(dpi))
    return out if out is not None else result


def sweep(path, out="out/sweep", *, jobs=None, shard=None, tables=None):
    """Runs the sweep file `path` as `magrains sweep` does (resumable: finished run folders
    under `out` are kept) and returns its results.csv: a pandas DataFrame when pandas is
    installed, else a dict of numpy arrays. With `shard` ("I/N") no tables are written and
    None is returned (`magrains collect` merges the shards)."""
    r = _magrains._sweep(os.fspath(path), os.fspath(out), jobs or 0, shard or "",
                         os.fspath(tables) if tables else "", False)
    return None if r["tables"] is None else read_table(os.path.join(r["tables"], "results.csv"))


def panel(grid=None, *, from_sweep=None, rows="", cols="", pages="", fix=(), seed=None, sweep_out="out/sweep",
          out=None, runs=None, reuse=(), jobs=2, simulate=True, cell_px=None, font_scale=None, dpi=0):
    """Draws a panel as `magrains panel` does: from the grid file `grid`, or from the sweep file
    `from_sweep` with the axes `rows` and `cols` (and `pages`, `fix` = ["KEY=VALUE", ...]).
    Missing cells are simulated (simulate=False: drawn as "not run", with a warning). Returns
    the paths of the pictures written, one per page."""
    req = _magrains._PanelRequest()
    req.grid = os.fspath(grid) if grid is not None else ""
    req.from_sweep = os.fspath(from_sweep) if from_sweep is not None else ""
    req.rows, req.cols, req.pages = rows, cols, pages
    req.fixes = list(fix)
    req.seed = "" if seed is None else str(seed)
    req.sweep_out = os.fspath(sweep_out)
    req.out = os.fspath(out) if out is not None else ""
    req.runs = os.fspath(runs) if runs is not None else ""
    req.reuse = [os.fspath(r) for r in reuse]
    req.jobs, req.no_simulate = jobs, not simulate
    req.cell_px, req.font_scale, req.dpi = cell_px, font_scale, float(dpi)
    pictures, empty, partial = _magrains._panel(req)
    if empty or partial:
        warnings.warn(f"panel: {empty} cell(s) not run, {partial} drawn from some of their seeds (simulate=False)")
    return [str(p) for p in pictures]

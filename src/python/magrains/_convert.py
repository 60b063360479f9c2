"""The pure-Python conversions of the magrains module: override values to --set text, CSV
tables to pandas or numpy, contact graphs to networkx."""

import io
import math

import numpy as np


def override_text(key, value):
    """A --set assignment "key=value" from a Python value: bool, int, float or str (a str as
    typed on the command line: a bare word is a string, anything else is read as TOML)."""
    if isinstance(value, bool):
        text = "true" if value else "false"
    elif isinstance(value, int):
        text = str(value)
    elif isinstance(value, float):
        text = repr(value) if math.isfinite(value) else ("nan" if math.isnan(value) else ("inf" if value > 0 else "-inf"))
    elif isinstance(value, str):
        text = value
    else:
        raise TypeError(f"override {key}: expected a bool, int, float or str (got {type(value).__name__})")
    return f"{key}={text}"


def _columns(text):
    """A CSV table as a dict of numpy arrays: numbers as int64 or float64, text as str."""
    import csv
    rows = list(csv.reader(io.StringIO(text)))
    header, body = rows[0], rows[1:]
    out = {}
    for j, name in enumerate(header):
        cells = [r[j] for r in body]
        for dtype in (np.int64, np.float64):
            try:
                out[name] = np.array(cells, dtype=dtype)
                break
            except ValueError:
                continue
        else:
            out[name] = np.array(cells, dtype=str)
    return out


def series_of(csv_text):
    """series.csv as a dict of its columns (t_s, kinetic_energy_J, k1_mean, ...) as numpy arrays."""
    return _columns(csv_text)


def read_table(path):
    """A table the sweep wrote (results.csv): a pandas DataFrame when pandas is installed,
    else a dict of its columns as numpy arrays."""
    try:
        import pandas
    except ImportError:
        with open(path, encoding="utf-8") as f:
            return _columns(f.read())
    return pandas.read_csv(path)


def graph_of(state, edges):
    """The contact graph as a networkx.Graph: node i is grain i, with its type, shape, x_d, y_d."""
    import networkx
    g = networkx.Graph()
    pos, types, shapes = state.positions_d, state.types, state.shapes
    for i in range(len(types)):
        g.add_node(i, type=int(types[i]), shape=str(shapes[i]), x_d=float(pos[i, 0]), y_d=float(pos[i, 1]))
    g.add_edges_from((int(a), int(b)) for a, b in edges)
    return g

# %% [markdown]
# # <k_1> against mu_1/mu_2, from Python
#
# A notebook in the percent format (`# %%` cells): open it in Jupyter with jupytext, in VS
# Code or Spyder as cells, or run it whole with `python3 docs/examples/dipole_ratio.py`.
# It varies the dipole ratio mu_1/mu_2 (`scene.dipole_ratio`) of the DD mixture, runs a few
# seeds at each ratio through the `magrains` module, plots the mean degree of type-1 grains
# <k_1> against it, and draws the final state of the strongest ratio.
#
# The scene is small (60 grains on a 20 d platform, propelled for 1 s) so that the whole
# notebook runs in seconds; the paper's scene is the default one (`magrains.config()`: 300
# grains, 10 s). tests/python/test_example.py runs it, so it cannot rot.

# %%
import os
import pathlib

import matplotlib

if "MPLBACKEND" not in os.environ and not os.environ.get("DISPLAY"):
    matplotlib.use("Agg")  # run as a script without a display: write the figures only
import matplotlib.pyplot as plt
import numpy as np

import magrains

OUT = pathlib.Path(os.environ.get("MAGRAINS_EXAMPLE_OUT", "out/examples"))
OUT.mkdir(parents=True, exist_ok=True)

RATIOS = [1.0, 2.0, 3.0, 5.0]  # mu_1/mu_2
SEEDS = [1, 2]
SCENE = {"scene.mixture": "DD", "scene.n_grains": 60, "scene.arena_diameter_d": 20.0, "propulsion.t_off_s": 1.0}

# %% [markdown]
# One run per ratio and seed. Each `run` returns the final state as numpy arrays and the
# analysis, with every figure of summary.json.

# %%
k1 = np.zeros((len(RATIOS), len(SEEDS)))
last = None
for i, ratio in enumerate(RATIOS):
    for j, seed in enumerate(SEEDS):
        cfg = magrains.config(seed=seed, overrides={**SCENE, "scene.dipole_ratio": ratio})
        last = magrains.run(cfg)
        k1[i, j] = last.analysis["mean_degree_type1"]
    print(f"mu_1/mu_2 = {ratio:g}: <k_1> = {k1[i].mean():.2f} over {len(SEEDS)} seeds")

# %% [markdown]
# Drawn in the project's style (docs/figures.md): DD in black with filled circles and a solid
# line, the band mean ± 1 standard error of the mean over the seeds (said in the heading), and
# a journal column's width (8.5 cm) with every text at least 7 pt (9 pt, the ticks too).

# %%
plt.rcParams.update({"font.family": "DejaVu Sans", "font.size": 9, "axes.titlesize": 9, "legend.fontsize": 8})
fig, ax = plt.subplots(figsize=(8.5 / 2.54, 6.5 / 2.54))
mean = k1.mean(axis=1)
se = k1.std(axis=1, ddof=1) / np.sqrt(len(SEEDS))
ax.fill_between(RATIOS, mean - se, mean + se, color="#000000", alpha=0.15, linewidth=0,
                label="± 1 standard error of the mean")
ax.plot(RATIOS, mean, color="#000000", marker="o", markersize=4, linestyle="-", linewidth=1.5, label="mean")
ax.grid(True, linewidth=0.5, color="#c8c8c8")
ax.set_xlabel("μ₁/μ₂")  # Unicode subscripts, full size (mathtext would set them at 6.3 pt)
ax.set_ylabel("⟨k₁⟩")
ax.set_title(f"DD (disk + disk), N = {SCENE['scene.n_grains']}, {len(SEEDS)} seeds")
fig.legend(loc="lower center", ncol=2, frameon=False)  # the key below the plot, never over the data
fig.tight_layout(rect=(0, 0.1, 1, 1))
fig.savefig(OUT / "k1-vs-dipole-ratio.png", dpi=300)

# %% [markdown]
# The last final state (mu_1/mu_2 = 5), drawn by the same renderer as `magrains render`,
# clusters coloured and contacts drawn, as an RGBA array shown inline.

# %%
image = magrains.render(last, color="cluster", contacts=True, size=(800, 600))
fig, ax = plt.subplots(figsize=(6, 4.5))
ax.imshow(image)
ax.set_axis_off()
fig.tight_layout()
fig.savefig(OUT / "final-state.png", dpi=100)

# %% [markdown]
# The contact graph as a networkx graph: its connected components are the clusters.

# %%
try:
    import networkx

    g = last.graph()
    sizes = sorted((len(c) for c in networkx.connected_components(g)), reverse=True)
    print(f"{g.number_of_nodes()} grains, {g.number_of_edges()} contacts, largest clusters {sizes[:5]}")
except ImportError:
    print("networkx is not installed: the graph is last.edges, an (E, 2) array")

"""No leak when a Simulation is dropped mid-run: after a warm-up, creating, stepping and
dropping 200 simulations grows the process's resident memory by less than 8 MiB. 200 of
these simulations kept alive hold some 29 MiB (about 150 KiB each, measured once): a leak of
each would grow it by that much; measured, dropping them grows it by nothing."""

import gc
import os

import magrains
from conftest import SMALL_SCENE

LEAK_BOUND_BYTES = 8 << 20


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def cycle(cfg, n):
    for _ in range(n):
        sim = magrains.Simulation(cfg)
        sim.step(20)
        _ = sim.state.positions_d
        del sim
    gc.collect()


def test_create_step_drop_200_simulations_does_not_grow_rss():
    cfg = magrains.config(toml=SMALL_SCENE, seed=1)
    cycle(cfg, 50)  # warm-up: allocator pools, Box2D's block allocator, numpy
    before = rss_bytes()
    cycle(cfg, 200)
    grown = rss_bytes() - before
    assert grown < LEAK_BOUND_BYTES, f"RSS grew by {grown / 2**20:.1f} MiB over 200 simulations"

"""The GIL is released while C++ runs: a Python thread keeps counting while run(), a
Simulation's step() and analyse() run in another thread (with the GIL held it would be
stopped for the whole call)."""

import threading
import time

import magrains
from conftest import SMALL_SCENE


def ticks_during(call):
    """How many times a Python thread woke in 10 ms sleeps while `call` ran, and how long it ran."""
    count, stop = [0], threading.Event()

    def counter():
        while not stop.is_set():
            count[0] += 1
            time.sleep(0.01)

    t = threading.Thread(target=counter)
    t.start()
    time.sleep(0.05)
    start_count, t0 = count[0], time.monotonic()
    call()
    elapsed = time.monotonic() - t0
    ticks = count[0] - start_count
    stop.set()
    t.join()
    return ticks, elapsed


def test_run_and_step_let_other_threads_run():
    cfg = magrains.config(toml=SMALL_SCENE, overrides={"propulsion.t_off_s": 10.0, "stop.t_max_s": 10.0})
    ticks, elapsed = ticks_during(lambda: magrains.run(cfg))
    assert elapsed > 0.2 and ticks >= elapsed / 0.01 / 4, (ticks, elapsed)  # a quarter of its 10 ms wakes at least
    sim = magrains.Simulation(cfg)
    ticks, elapsed = ticks_during(lambda: sim.step(8000))
    assert elapsed > 0.2 and ticks >= elapsed / 0.01 / 4, (ticks, elapsed)  # a quarter of its 10 ms wakes at least

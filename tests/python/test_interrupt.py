"""Ctrl-C during run() raises KeyboardInterrupt promptly: a subprocess running a long run()
(300 grains for up to 1000 s of simulated time: minutes) gets SIGINT once it has started,
and exits within a few seconds, having caught KeyboardInterrupt from run() itself."""

import os
import signal
import subprocess
import sys
import time

CHILD = r"""
import sys, magrains
cfg = magrains.config(overrides={"propulsion.t_off_s": 1000.0, "stop.t_max_s": 1000.0})
print("started", flush=True)
try:
    magrains.run(cfg)
except KeyboardInterrupt:
    print("KeyboardInterrupt", flush=True)
    sys.exit(0)
print("run returned", flush=True)
sys.exit(1)
"""

PROMPT_S = 5.0  # from SIGINT to exit: one 50 ms slice, the step in progress, the worker joined


def test_sigint_during_run_raises_keyboard_interrupt():
    child = subprocess.Popen([sys.executable, "-c", CHILD], stdout=subprocess.PIPE, text=True, env=os.environ)
    assert child.stdout.readline().strip() == "started"
    time.sleep(1.0)  # inside run(): the config is made, the stepping under way
    assert child.poll() is None
    t0 = time.monotonic()
    child.send_signal(signal.SIGINT)
    try:
        out, _ = child.communicate(timeout=30)
    finally:
        child.kill()
    elapsed = time.monotonic() - t0
    assert out.strip() == "KeyboardInterrupt"
    assert child.returncode == 0
    assert elapsed < PROMPT_S, f"exit took {elapsed:.1f} s after SIGINT"

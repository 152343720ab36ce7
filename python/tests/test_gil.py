"""Every computation releases the GIL (issue 27: Python binds the library, no std::cout capture):
while a terramech call runs over and over in a worker thread, a pure-Python loop in the main
thread keeps at least half its rate.

Its rate to compare with is the loop's beside a worker thread that does the same kind of work
without the GIL (zlib compressing a few MB, which releases it): on a loaded machine (ctest -j2
runs other tests beside this one) the worker's CPU alone slows the loop, and that is not what
is tested. Alone on this 2-core machine the two rates are the same."""

import os
import threading
import time
import zlib

import numpy as np
import pytest

import terramech
from conftest import SOURCE_DIR

DATA = os.path.join(SOURCE_DIR, "tests", "data", "ding2011-smooth.csv")
BIG = terramech.terrain_generate(size=32.0, resolution=0.05, seed=3)

# One call of each kind of binding: library documents (drive, fit, mfp, terrain; compare takes
# the same path as mfp but lasts 0.3 ms, too short to tell), the report, the calculators over an
# array. Each lasts tens of milliseconds or more, so that a
# call holding the GIL leaves the main loop far below half its rate (0.1-0.2 measured), not
# near it as a call much shorter than the interpreter's 5 ms switch interval would.
CALLS = {
    "drive": lambda: terramech.drive("curiosity", BIG, soil="marssim-sand", start=(4.0, 16.0),
                                     distance=8.0),
    "fit": lambda: terramech.fit("ding2011-simulant", DATA, ["shear.friction_angle", "bekker.k_phi"],
                                 model="wong-reece", starts=4),
    "mfp": lambda: terramech.mfp(diagonal=3.0, max_rock_height=0.3, monte_carlo=2000000),
    "terrain_generate": lambda: terramech.terrain_generate(size=32.0, resolution=0.05, seed=1),
    "terrain_stats": lambda: terramech.terrain_stats(BIG),
    "terrain_traversability": lambda: terramech.terrain_traversability(
        BIG, "curiosity", "marssim-sand"),
    "report": lambda: terramech.report("curiosity", "marssim-sand",
                                       np.radians(np.arange(0.0, 30.0, 1.0))),
    "wheel": lambda: terramech.wheel("marssim-sand", 0.5, 0.4, 1000.0,
                                     np.linspace(0.01, 0.6, 20000)),
}


def loop_rate(seconds):
    """Iterations per second of a pure-Python loop over `seconds`."""
    n = 0
    end = time.perf_counter() + seconds
    while time.perf_counter() < end:
        n += 1
    return n / seconds


BYTES = os.urandom(1 << 22)


def without_gil():
    """CPU work of a few tens of milliseconds that releases the GIL."""
    zlib.compress(BYTES, 6)


def rate_while(call, seconds):
    """The loop's rate while `call` runs again and again in a worker thread."""
    stop = threading.Event()
    errors = []

    def work():
        try:
            while not stop.is_set():
                call()
        except Exception as e:  # reported below, not lost in the thread
            errors.append(e)

    worker = threading.Thread(target=work)
    worker.start()
    time.sleep(0.02)  # the worker is inside its first call
    try:
        return loop_rate(seconds)
    finally:
        stop.set()
        worker.join()
        assert not errors, errors


@pytest.mark.parametrize("name", sorted(CALLS))
def test_a_call_in_a_worker_thread_leaves_the_main_thread_at_least_half_its_rate(name):
    call = CALLS[name]
    call()  # warm: files read once, tables built
    ratios = []
    for _ in range(3):  # the best of three: another test may load the machine for a moment
        free = (rate_while(without_gil, 0.2) + rate_while(without_gil, 0.2)) / 2
        busy = rate_while(call, 0.4)
        ratios.append(busy / free)
        if ratios[-1] >= 0.5:
            break
    assert max(ratios) >= 0.5, f"{name}: the main loop ran at {ratios} of its rate"


def test_the_module_holds_no_symbol_of_the_cli_parser():
    # issue 27: the module binds the library; CLI11 (the CLI's parser) is not linked into it
    import shutil
    import subprocess
    nm = shutil.which("nm")
    if nm is None:
        pytest.skip("no nm (binutils)")
    symbols = subprocess.run([nm, "-C", terramech._terramech.__file__], capture_output=True,
                             text=True, check=True).stdout
    assert "CLI::" not in symbols

"""A seeded fuzz of the module's conversions: quick valid calls of synth, report, wheel, track,
drive, terrain_stats and mfp, with one argument at a time replaced by hostile Python data
(nested and self-containing dicts and lists, NumPy arrays of every kind and shape, odd scalars).
Every call must return or raise a one-line ValueError or TypeError: never crash, hang or raise
anything else. The calls run in a child Python, so that a crash fails this test with the call
that crashed instead of ending the test run."""

import os
import subprocess
import sys

import pytest

CHILD = r'''
import math, random, reprlib, sys, warnings
import numpy as np
import terramech

warnings.simplefilter("ignore")
rng = random.Random(int(sys.argv[1]))
FLAT = np.zeros((24, 24))


class Odd:
    """An object that is no number, string or container."""
    def __str__(self):
        return "odd"


def scalar():
    return rng.choice([
        None, True, False, 0, -1, 1, 2 ** 63, -2 ** 63 - 1, 10 ** 400, 0.0, -0.0, 1e-320, 1e308,
        math.nan, math.inf, -math.inf, 0.3, 2.5, "", "x", "0 deg", "1e400", "\x00", "\u2028",
        "--help", "-o", "a" * 300, b"bytes", 1 + 2j, Odd(), object(), np.float64(0.2),
        np.int64(3), np.bool_(True), np.float32(np.nan), np.complex128(1j), np.str_("5"),
        np.uint8(255), (), [], {}, set(), range(3), slice(1), Ellipsis])


def array():
    shape = rng.choice([(), (0,), (1,), (3,), (2, 2), (24, 24), (2, 3, 4), (1, 1, 1, 1)])
    kind = rng.choice([float, np.float32, int, np.int8, np.uint64, bool, complex, str, object])
    try:
        return np.zeros(shape, dtype=kind)
    except (TypeError, ValueError):
        return np.zeros(shape)


def value(depth=0):
    roll = rng.random()
    if depth > 3 or roll < 0.45:
        return scalar()
    if roll < 0.6:
        return array()
    if roll < 0.75:
        return [value(depth + 1) for _ in range(rng.randint(0, 3))]
    if roll < 0.8:
        return tuple(value(depth + 1) for _ in range(rng.randint(0, 3)))
    if roll < 0.9:
        return {rng.choice(["id", "slopes", "vehicle", "soils", "variables", "x", 1, None]):
                value(depth + 1) for _ in range(rng.randint(0, 3))}
    hostile = rng.choice(["self-list", "self-dict", "deep", "wide"])
    if hostile == "self-list":
        x = [1.0]
        x.append(x)
        return x
    if hostile == "self-dict":
        d = {"id": "x"}
        d["variables"] = {"again": d}
        return d
    if hostile == "deep":
        d = 0.1
        for _ in range(rng.choice([63, 64, 65, 1000, 5000])):
            d = rng.choice([[d], {"a": d}])
        return d
    x = [0.0]
    for _ in range(rng.choice([10, 25, 40])):
        x = [x, x]
    return x


STUDY = {"id": "fuzz", "vehicle": "apollo-lrv", "soils": ["lunar-regolith"],
         "slopes": ["0 deg"], "model": "bekker",
         "variables": {"wheels.diameter": {"min": "0.3 m", "max": "1.2 m"}},
         "constraints": {"sinkage": {"max": "3 cm"}}, "objective": {"minimize": "wheel_volume"}}
CALLS = {
    "synth": (lambda study: terramech.synth(study), {"study": STUDY}),
    "report": (lambda vehicle, soil, slope, **o: terramech.report(vehicle, soil, slope, **o),
               {"vehicle": "apollo-lrv", "soil": "lunar-regolith", "slope": 0.1,
                "model": "bekker"}),
    "wheel": (lambda **a: terramech.wheel(**a),
              {"soil": "lunar-regolith", "diameter": 0.5, "width": 0.2, "load": 300.0,
               "slip": 0.2, "gravity": "moon", "model": "bekker", "grousers": 0}),
    "track": (lambda **a: terramech.track(**a),
              {"soil": "lunar-regolith", "length": 1.0, "width": 0.2, "load": 3000.0}),
    "drive": (lambda vehicle, terrain, **o: terramech.drive(vehicle, terrain, **o),
              {"vehicle": "curiosity", "terrain": FLAT, "soil": "marssim-sand",
               "cell_size": 0.5, "start": (6.0, 6.0), "distance": 0.3, "model": "bekker"}),
    "terrain_stats": (lambda dem, **o: terramech.terrain_stats(dem, **o),
                      {"dem": FLAT, "cell_size": 0.5}),
    "mfp": (lambda **o: terramech.mfp(**o), {"diagonal": 1.0}),
}

for k in range(int(sys.argv[2])):
    name = rng.choice(sorted(CALLS))
    call, base = CALLS[name]
    arguments = dict(base)
    if name == "synth":
        study = dict(STUDY)
        study[rng.choice(sorted(study) + ["extra"])] = value()
        arguments = {"study": value() if rng.random() < 0.3 else study}
    else:
        key = rng.choice(sorted(base) + ["seed", "heading", "fix", "rocks"])
        arguments[key] = value()
    print(k, name, reprlib.repr(arguments), flush=True)  # bounded: a shared tree is huge
    try:
        call(**arguments)
    except (ValueError, TypeError) as e:
        if "\n" in str(e):
            print("MULTI-LINE", type(e).__name__, repr(str(e)))
            sys.exit(1)
print("done")
'''


@pytest.mark.parametrize("seed", [1, 2])
def test_hostile_arguments_return_or_raise_one_line_errors(seed):
    calls = int(os.environ.get("TERRAMECH_FUZZ_CALLS", "150"))
    done = subprocess.run([sys.executable, "-c", CHILD, str(seed), str(calls)],
                          capture_output=True, text=True, timeout=300, env=os.environ)
    last = done.stdout.strip().splitlines()[-3:]
    assert done.returncode == 0 and last[-1] == "done", \
        f"rc {done.returncode}; the last calls: {last}; stderr: {done.stderr[-2000:]}"

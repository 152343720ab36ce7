"""terramech.wheel and terramech.track: broadcasting, errors, and the CLI's exact figures."""

import math

import numpy as np
import pytest

import terramech
from conftest import number, run_cli

BEKKER_KEYS = [
    "sinkage",
    "entry_angle",
    "contact_length",
    "compaction_resistance",
    "bulldozing_resistance",
    "max_soil_thrust",
    "soil_thrust",
    "drawbar_pull",
    "torque",
]


def same_bits(a, b):
    """Equal to the last bit, NaN equal to NaN (a figure the CLI gives as null)."""
    return (math.isnan(a) and math.isnan(b)) or a == b


def test_arrays_broadcast_to_one_shape():
    soil = terramech.load_soil("lunar-regolith")
    diameter = np.array([0.5, 0.6, 0.7])[:, None]
    load = np.linspace(100.0, 400.0, 4)
    r = terramech.wheel(soil, diameter, 0.2, load, 0.2, gravity="moon", model="bekker")
    for key in BEKKER_KEYS + ["valid", "immobilised"]:
        assert r[key].shape == (3, 4), key


def test_an_array_result_equals_the_scalar_calls_elementwise():
    soil = terramech.load_soil("lunar-regolith")
    diameter = np.array([0.4, 0.8])[:, None, None]
    load = np.array([150.0, 300.0, 600.0])[None, :, None]
    slip = np.array([0.0, 0.1, 0.35, 0.9])
    for model in ("bekker", "wong-reece"):
        r = terramech.wheel(soil, diameter, 0.25, load, slip, gravity="moon", model=model)
        for a in range(2):
            for b in range(3):
                for c in range(4):
                    s = terramech.wheel(
                        soil,
                        float(diameter[a, 0, 0]),
                        0.25,
                        float(load[0, b, 0]),
                        float(slip[c]),
                        gravity="moon",
                        model=model,
                    )
                    for key, values in r.items():
                        assert same_bits(float(values[a, b, c]), float(s[key])), (model, key)


def test_a_transposed_view_is_read_with_its_strides():
    soil = terramech.load_soil("dry-sand-lll")
    load = np.arange(100.0, 700.0, 100.0).reshape(2, 3).T  # not C-contiguous
    r = terramech.wheel(soil, 0.5, 0.2, load, 0.2, model="bekker")
    for i in range(3):
        for j in range(2):
            s = terramech.wheel(soil, 0.5, 0.2, float(load[i, j]), 0.2, model="bekker")
            assert r["drawbar_pull"][i, j] == s["drawbar_pull"]


def test_bekker_sinkage_is_the_closed_form_of_bekker_1956():
    # z0 = [3 W / ((3 - n)(k_c + b k_phi) sqrt(D))]^(2/(2n+1)) (Wong 2008 eq. 2.64), computed
    # here from the soil's own parameters.
    soil = terramech.load_soil("dry-sand-lll")
    d, b, w = 0.6, 0.15, 500.0
    n, k_c, k_phi = soil.n, soil.k_c, soil.k_phi
    z0 = (3.0 * w / ((3.0 - n) * (k_c + b * k_phi) * math.sqrt(d))) ** (2.0 / (2.0 * n + 1.0))
    r = terramech.wheel(soil, d, b, w, 0.0, model="bekker")
    assert float(r["sinkage"]) == pytest.approx(z0, rel=1e-12)


def test_mismatched_shapes_raise_value_error():
    soil = terramech.load_soil("lunar-regolith")
    with pytest.raises(ValueError) as e:
        terramech.wheel(soil, np.ones(3) * 0.5, 0.2, np.ones(4) * 100.0, 0.2)
    message = str(e.value)
    assert "\n" not in message and "broadcast" in message
    with pytest.raises(ValueError):
        terramech.track(soil, np.ones((2, 3)), 0.2, np.ones(2) * 1e3, 0.1)


@pytest.mark.parametrize(
    "kwargs, word",
    [
        (dict(diameter=-0.5), "diameter"),
        (dict(diameter=np.array([0.5, 0.0])), "diameter"),
        (dict(width=math.nan), "width"),
        (dict(load=0.0), "load"),
        (dict(slip=1.5), "slip"),
        (dict(slip=-0.2, model="bekker"), "slip"),
        (dict(gravity="venus"), "venus"),
        (dict(gravity=-1.0), "gravity"),
        (dict(model="tyre"), "model"),
        (dict(grousers=2.5, grouser_height=0.01), "grousers"),
        (dict(grousers=12, grouser_height=0.0), "grouser_height"),
        (dict(bulldozing="sometimes"), "bulldozing"),
        (dict(diameter="big"), "diameter"),
    ],
)
def test_bad_arguments_raise_value_error_with_one_line(kwargs, word):
    args = dict(soil="lunar-regolith", diameter=0.5, width=0.2, load=200.0, slip=0.2)
    args.update(kwargs)
    with pytest.raises(ValueError) as e:
        terramech.wheel(**args)
    message = str(e.value)
    assert "\n" not in message
    assert word in message


def test_an_unknown_soil_raises_the_clis_message():
    with pytest.raises(ValueError) as e:
        terramech.load_soil("lunar-regolit")
    assert "\n" not in str(e.value)
    assert 'did you mean "lunar-regolith"' in str(e.value)


WHEEL_CASES = [
    # soil, D [m], b [m], W [N], slip, body, model, grousers, height [m]
    ("lunar-regolith", 0.813, 0.23, 259.0, 0.2, "moon", "bekker", 0, 0.0),
    ("lunar-regolith", 0.5, 0.15, 120.5, 0.05, "moon", "wong-reece", 0, 0.0),
    ("dry-sand-lll", 0.7, 0.3, 1500.0, 0.3, "earth", "bekker", 16, 0.01),
    ("dry-sand-lll", 0.7, 0.3, 1500.0, -0.3, "earth", "wong-reece", 0, 0.0),
    ("marssim-sand", 0.5, 0.4, 320.0, 0.6, "mars", "wong-reece", 20, 0.0075),
    ("snow-us", 0.6, 0.1, 5000.0, 0.5, "earth", "bekker", 0, 0.0),
    ("heavy-clay-wes-25", 1.2, 0.4, 20000.0, 0.15, "earth", "bekker", 0, 0.0),
    ("heavy-clay-wes-25", 1.2, 0.4, 20000.0, 0.0, "earth", "wong-reece", 0, 0.0),
]


@pytest.mark.parametrize("case", WHEEL_CASES, ids=lambda c: f"{c[0]}-{c[6]}-{c[4]}")
def test_wheel_equals_the_cli_to_the_last_bit(case):
    soil, d, b, w, i, body, model, count, height = case
    args = ["wheel", "--soil", soil, "--diameter", repr(d), "--width", repr(b), "--load", repr(w),
            "--slip", repr(i), "--body", body, "--model", model]
    if count:
        args += ["--grousers", str(count), "--grouser-height", repr(height)]
    cli = run_cli(*args)
    r = terramech.wheel(soil, d, b, w, i, gravity=body, model=model, grousers=count,
                        grouser_height=height)
    keys = [k for k in cli if k not in ("model", "inputs", "valid", "status", "warnings")]
    assert keys == [k for k in r if k not in ("valid", "immobilised")]
    for key in keys:
        assert same_bits(number(cli[key]), float(r[key])), key
    assert bool(r["valid"]) == cli["valid"]
    assert bool(r["immobilised"]) == (cli["status"] == "immobilised")


TRACK_CASES = [
    ("dry-sand-lll", 3.0, 0.5, 50000.0, 0.1, "earth", 0, 0.0),
    ("snow-us", 2.5, 0.4, 30000.0, 0.25, "earth", 40, 0.03),
    ("lunar-regolith", 1.0, 0.3, 1500.0, 0.2, "moon", 0, 0.0),
]


@pytest.mark.parametrize("case", TRACK_CASES, ids=lambda c: f"{c[0]}-{c[4]}")
def test_track_equals_the_cli_to_the_last_bit(case):
    soil, length, b, w, i, body, count, height = case
    args = ["track", "--soil", soil, "--length", repr(length), "--width", repr(b), "--load",
            repr(w), "--slip", repr(i), "--body", body]
    if count:
        args += ["--grousers", str(count), "--grouser-height", repr(height)]
    cli = run_cli(*args)
    r = terramech.track(soil, length, b, w, i, gravity=body, grousers=count, grouser_height=height)
    keys = [k for k in cli if k not in ("model", "inputs", "valid", "status", "warnings")]
    assert keys == [k for k in r if k not in ("valid", "immobilised")]
    for key in keys:
        assert same_bits(number(cli[key]), float(r[key])), key
    assert bool(r["valid"]) == cli["valid"]


def test_gravity_may_be_an_array():
    soil = terramech.load_soil("lunar-regolith")
    g = np.array([1.625, 3.72076, 9.80665])
    r = terramech.wheel(soil, 0.5, 0.2, 200.0, 0.2, gravity=g, model="wong-reece")
    for k, gk in enumerate(g):
        s = terramech.wheel(soil, 0.5, 0.2, 200.0, 0.2, gravity=float(gk), model="wong-reece")
        assert same_bits(float(r["drawbar_pull"][k]), float(s["drawbar_pull"]))

"""terramech.to_dataframe: wheel, track and report results as pandas DataFrames."""

import math
import sys

import numpy as np
import pytest

import terramech

pytest.importorskip("pandas")


def same(a, b):
    """Equal to the last bit, NaN equal to NaN (a null figure)."""
    return (isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b)) \
        or a == b


def null_nan(x):
    """The JSON's null as the DataFrame holds it."""
    return math.nan if x is None else x


def test_a_wheel_grid_has_one_row_per_element_with_the_last_axis_fastest():
    diameter = np.array([0.4, 0.6, 0.8])[:, None]  # [m]
    slip = np.array([0.0, 0.2, 0.5, 0.9])
    r = terramech.wheel("lunar-regolith", diameter, 0.2, 250.0, slip, gravity="moon")
    df = terramech.to_dataframe(r, inputs={"diameter": diameter, "slip": slip, "load": 250.0})
    assert len(df) == 12
    assert list(df.columns) == ["diameter", "slip", "load"] + list(r)
    for i in range(3):
        for j in range(4):
            row = df.iloc[4 * i + j]
            assert row["diameter"] == diameter[i, 0] and row["slip"] == slip[j]
            assert row["load"] == 250.0
            for key, values in r.items():
                assert same(row[key].item(), values[i, j].item()), key
    assert df["valid"].dtype == bool and df["immobilised"].dtype == bool


def test_a_scalar_track_result_is_one_row():
    r = terramech.track("dry-sand-lll", 3.0, 0.5, 5.0e4, 0.1)
    df = terramech.to_dataframe(r)
    assert len(df) == 1 and list(df.columns) == list(r)
    assert df["ground_pressure"][0] == pytest.approx(5.0e4 / (3.0 * 0.5), rel=1e-12)  # W/(b l)
    assert df["drawbar_pull"][0] == float(r["drawbar_pull"])


def test_a_report_is_one_row_per_soil_and_slope_in_the_reports_order():
    soils, slopes = ["lunar-regolith", "dry-sand-lll"], [0.0, 0.1, 1.2]  # 1.2 rad: cannot climb
    cases = terramech.report("curiosity", soils, slopes)
    df = terramech.to_dataframe(cases)
    assert len(df) == 6
    assert list(df["soil"]) == [s for s in soils for _ in slopes]  # soil-major (docs/json.md)
    assert list(df["slope"]) == slopes * 2
    for k, case in enumerate(cases):
        row = df.iloc[k]
        assert row["vehicle"] == "curiosity" and row["status"] == case["status"]
        assert row["max_slope"] == case["max_slope"] and row["weight"] == case["weight"]
        for key in ("slip", "electrical_power", "energy_per_metre", "shortfall", "feasible"):
            assert same(row[f"operating_point.{key}"], null_nan(case["operating_point"][key])), key
        for key, value in case["totals"].items():
            assert row[f"totals.{key}"] == value, key
        assert row["mean_free_path.mean_free_path"] == case["mean_free_path"]["mean_free_path"]
        assert row["evaluation.slip_limit"] == case["evaluation"]["slip_limit"]
    assert math.isnan(df["operating_point.slip"][2])  # the JSON's null
    assert not df["operating_point.feasible"][2] and df["status"][2] == "cannot_climb"
    for arrays in ("elements", "statuses", "warnings"):
        assert arrays not in df.columns


def test_one_report_case_is_one_row():
    case = terramech.report("apollo-lrv", "lunar-regolith", 0.05, model="bekker")
    df = terramech.to_dataframe(case)
    assert len(df) == 1
    assert df["operating_point.slip"][0] == case["operating_point"]["slip"]
    assert df["model"][0] == "bekker"


@pytest.mark.parametrize("bad", [[1, 2], "apollo-lrv", {"sinkage": 1.0}, [], None, 3.0,
                                 [{"vehicle": "x"}]])
def test_anything_else_raises_value_error_with_one_line(bad):
    with pytest.raises(ValueError) as e:
        terramech.to_dataframe(bad)
    assert "\n" not in str(e.value) and "to_dataframe" in str(e.value)


def test_inputs_that_do_not_fit_raise_value_error_with_one_line():
    r = terramech.wheel("lunar-regolith", 0.5, 0.2, np.array([100.0, 200.0]), 0.2)
    case = terramech.report("apollo-lrv", "lunar-regolith", 0.0, model="bekker")
    for result, inputs, word in ((r, {"load": np.ones(3)}, "broadcast"),
                                 (r, {"sinkage": 0.1}, "sinkage"),
                                 (r, [("load", 1.0)], "dict"),
                                 (case, {"slope": 0.0}, "report")):
        with pytest.raises(ValueError) as e:
            terramech.to_dataframe(result, inputs=inputs)
        assert "\n" not in str(e.value) and word in str(e.value)


def test_a_traverse_is_one_row_per_step_with_each_wheels_figures():
    # Curiosity over a flat grid: the steps of the JSON, each wheel under wheels.K.KEY
    r = terramech.drive("curiosity", np.zeros((80, 80)), soil="marssim-sand", cell_size=0.1,
                        start=(4.0, 4.0), distance=0.3, model="bekker")
    df = terramech.to_dataframe(r)
    steps = r["steps"]
    assert len(df) == len(steps) == r["summary"]["steps"]
    for k in (0, len(steps) // 2, len(steps) - 1):
        for key in ("t", "x", "y", "z", "yaw", "slip", "power", "energy"):
            assert same(df[key].iloc[k], float(steps[k][key]))
        for w, wheel in enumerate(steps[k]["wheels"]):
            for key in ("normal_load", "sinkage", "torque"):
                assert same(df[f"wheels.{w}.{key}"].iloc[k], float(wheel[key]))
            assert df[f"wheels.{w}.soil"].iloc[k] == "marssim-sand"
    assert f"wheels.{len(steps[0]['wheels'])}.normal_load" not in df.columns
    with pytest.raises(ValueError):
        terramech.to_dataframe(r, inputs={"x": 1.0})


def test_without_pandas_it_raises_import_error_naming_the_package(monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)  # import pandas now raises ImportError
    r = terramech.wheel("lunar-regolith", 0.5, 0.2, 200.0, 0.2)
    with pytest.raises(ImportError) as e:
        terramech.to_dataframe(r)
    assert "\n" not in str(e.value) and "python3-pandas" in str(e.value)

"""The Python examples run (examples/python/)."""

import os
import subprocess
import sys

from conftest import SOURCE_DIR


def test_the_drawbar_pull_curve_example_runs(tmp_path):
    script = os.path.join(SOURCE_DIR, "examples", "python", "drawbar_pull_curve.py")
    env = dict(os.environ, MPLCONFIGDIR=str(tmp_path / "matplotlib"))  # its font cache: not in ~
    done = subprocess.run([sys.executable, script, str(tmp_path / "dp.png")], capture_output=True,
                          text=True, env=env, check=True)
    assert "slip [-]" in done.stdout
    lines = [line for line in done.stdout.splitlines() if line.strip().startswith("0.")]
    assert len(lines) >= 8
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        return
    assert (tmp_path / "dp.png").stat().st_size > 0


def test_the_design_sweep_example_finds_a_design_that_meets_its_requirements():
    script = os.path.join(SOURCE_DIR, "examples", "python", "design_sweep.py")
    done = subprocess.run([sys.executable, script], capture_output=True, text=True,
                          env=os.environ.copy(), check=True)
    line = next(x for x in done.stdout.splitlines() if x.startswith("least volume"))
    # "least volume: D = 0.635 m, b = 0.125 m, ...": the grid's values, printed exactly
    d = float(line.split("D = ")[1].split(" m")[0])
    b = float(line.split("b = ")[1].split(" m")[0])
    import terramech

    lrv = terramech.load_vehicle("apollo-lrv").to_dict()
    load = lrv["mass"] * lrv["gravity"] / lrv["wheels"]["count"]
    r = terramech.wheel("lunar-regolith", d, b, load, 0.2, gravity="moon", model="bekker")
    assert float(r["sinkage"]) <= 0.03
    assert float(r["drawbar_pull"]) >= 0.15 * load
    # one grid step narrower no longer meets them (the sweep's answer is the narrowest)
    r = terramech.wheel("lunar-regolith", d, b - 0.005, load, 0.2, gravity="moon", model="bekker")
    assert float(r["sinkage"]) > 0.03 or float(r["drawbar_pull"]) < 0.15 * load

"""examples/python/terramech_tour.ipynb runs under nbconvert without an error and says the truth."""

import importlib.util
import json
import os
import subprocess
import sys

import pytest

import terramech
from conftest import SOURCE_DIR

NOTEBOOK = os.path.join(SOURCE_DIR, "examples", "python", "terramech_tour.ipynb")
NEEDS = ("nbconvert", "ipykernel", "matplotlib", "pandas")


def test_the_notebook_is_stored_without_outputs():
    with open(NOTEBOOK) as f:
        nb = json.load(f)
    for cell in nb["cells"]:
        if cell["cell_type"] == "code":
            assert cell["outputs"] == [] and cell["execution_count"] is None


@pytest.mark.skipif(any(importlib.util.find_spec(m) is None for m in NEEDS),
                    reason="needs jupyter-nbconvert, python3-ipykernel, -matplotlib and -pandas")
def test_the_notebook_runs_and_prints_what_terramech_computes(tmp_path):
    # Every file Jupyter, IPython and matplotlib write goes to tmp_path; the kernel inherits
    # PYTHONPATH (the module) from this environment.
    env = dict(os.environ, JUPYTER_RUNTIME_DIR=str(tmp_path / "runtime"),
               JUPYTER_DATA_DIR=str(tmp_path / "data"), JUPYTER_CONFIG_DIR=str(tmp_path / "config"),
               IPYTHONDIR=str(tmp_path / "ipython"), MPLCONFIGDIR=str(tmp_path / "matplotlib"),
               PYDEVD_DISABLE_FILE_VALIDATION="1")
    command = [sys.executable, "-m", "nbconvert", "--to", "notebook", "--execute",
               "--ExecutePreprocessor.timeout=120", "--ExecutePreprocessor.kernel_name=python3",
               "--output-dir", str(tmp_path), "--output", "executed.ipynb", NOTEBOOK]
    done = subprocess.run(command, capture_output=True, text=True, env=env, timeout=180)
    assert done.returncode == 0, done.stderr[-3000:]  # a failing cell's traceback
    with open(tmp_path / "executed.ipynb") as f:
        outputs = [o for c in json.load(f)["cells"] for o in c.get("outputs", [])]
    assert not [o for o in outputs if o["output_type"] == "error"]
    assert any("image/png" in o.get("data", {}) for o in outputs)  # the drawbar-pull plot
    text = "".join("".join(o.get("text", "")) for o in outputs if o["output_type"] == "stream")

    # "least volume: D = 0.650 m, b = 0.125 m" meets the notebook's requirements
    line = next(x for x in text.splitlines() if x.startswith("least volume"))
    d, b = float(line.split("D = ")[1].split(" m")[0]), float(line.split("b = ")[1].split(" m")[0])
    lrv = terramech.load_vehicle("apollo-lrv").to_dict()
    load = lrv["mass"] * lrv["gravity"] / lrv["wheels"]["count"]
    r = terramech.wheel("lunar-regolith", d, b, load, 0.2, gravity="moon", model="bekker")
    assert float(r["sinkage"]) <= 0.03 and float(r["drawbar_pull"]) >= 0.15 * load

    # the operating slip it prints is the report's own, to the last bit
    line = next(x for x in text.splitlines() if x.startswith("operating slip"))
    slip = terramech.report("apollo-lrv", "lunar-regolith", 0.1)["operating_point"]["slip"]
    assert float(line.rsplit(": ", 1)[1]) == slip

    # the traverse it prints is drive's own, to the last bit
    line = next(x for x in text.splitlines() if x.startswith("traverse"))
    site = terramech.terrain_generate(size=16.0, resolution=0.05, rms=0.1, seed=7)
    run = terramech.drive("curiosity", site, soil="marssim-sand", start=(3.0, 8.0), heading=0.0,
                          distance=10.0)
    assert line.startswith(f"traverse: {run['summary']['status']} after")
    assert float(line.rsplit("energy ", 1)[1].split(" J")[0]) == run["summary"]["energy"]

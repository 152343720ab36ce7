"""The Python examples run (examples/python/)."""

import os
import subprocess
import sys

from conftest import SOURCE_DIR


def test_the_drawbar_pull_curve_example_runs(tmp_path):
    script = os.path.join(SOURCE_DIR, "examples", "python", "drawbar_pull_curve.py")
    done = subprocess.run([sys.executable, script, str(tmp_path / "dp.png")], capture_output=True,
                          text=True, env=os.environ.copy(), check=True)
    assert "slip [-]" in done.stdout
    lines = [line for line in done.stdout.splitlines() if line.strip().startswith("0.")]
    assert len(lines) >= 8
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        return
    assert (tmp_path / "dp.png").stat().st_size > 0

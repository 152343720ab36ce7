#!/usr/bin/env python3
"""Drawbar pull against slip of the Apollo LRV wheel on lunar regolith, both wheel models.

  PYTHONPATH=build/release/python /usr/bin/python3 examples/python/drawbar_pull_curve.py [out.png]

Prints the curve as a table; with matplotlib installed (python3-matplotlib) it also plots it to
out.png (default drawbar_pull_curve.png). Without matplotlib it only prints.
"""

import sys

import numpy as np

import terramech

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    plt = None


def main():
    soil = terramech.load_soil("lunar-regolith")
    lrv = terramech.load_vehicle("apollo-lrv").to_dict()
    wheels = lrv["wheels"]
    load = lrv["mass"] * lrv["gravity"] / wheels["count"]  # [N] per wheel, level ground
    slip = np.linspace(0.0, 0.8, 41)
    curves = {
        model: terramech.wheel(soil, wheels["diameter"], wheels["width"], load, slip,
                               gravity="moon", model=model)["drawbar_pull"]
        for model in ("bekker", "wong-reece")
    }
    print(f"Apollo LRV wheel, D = {wheels['diameter']} m, b = {wheels['width']} m, "
          f"W = {load:.1f} N on {soil.name}")
    print("slip [-]  DP bekker [N]  DP wong-reece [N]")
    for k in range(0, slip.size, 5):
        print(f"{slip[k]:8.2f}  {curves['bekker'][k]:13.2f}  {curves['wong-reece'][k]:17.2f}")
    if plt is None:
        print("matplotlib is not installed: no plot")
        return 0
    out = sys.argv[1] if len(sys.argv) > 1 else "drawbar_pull_curve.png"
    fig, ax = plt.subplots()
    for model, dp in curves.items():
        ax.plot(slip, dp, label=model)
    ax.set_xlabel("slip [-]")
    ax.set_ylabel("drawbar pull [N]")
    ax.set_title("Apollo LRV wheel on lunar regolith")
    ax.legend()
    fig.savefig(out, dpi=100)
    print(f"plotted to {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""A design sweep over NumPy arrays: the lightest-looking wheel for a lunar rover.

  PYTHONPATH=build/release/python /usr/bin/python3 examples/python/design_sweep.py

Sweeps wheel diameter and width on a grid (broadcast: one call, the loop in C++), at the
Apollo LRV's load per wheel on lunar regolith at slip 0.2, and keeps the designs whose sinkage
is at most 3 cm and whose drawbar pull is at least 15 % of the load; of those it prints the one
of least wheel volume (pi D^2 b / 4). Closed-form Bekker wheel. A one-wheel cousin of
examples/studies/lunar-wheel-sizing.yaml, which also asks for slopes, a torque limit and the
vehicle's operating point (terramech.synth solves it).
"""

import math
import sys

import numpy as np

import terramech


def main():
    soil = terramech.load_soil("lunar-regolith")
    lrv = terramech.load_vehicle("apollo-lrv").to_dict()
    load = lrv["mass"] * lrv["gravity"] / lrv["wheels"]["count"]  # [N]
    diameter = np.linspace(0.3, 1.2, 181)[:, None]  # [m], rows
    width = np.linspace(0.1, 0.5, 81)[None, :]  # [m], columns
    r = terramech.wheel(soil, diameter, width, load, 0.2, gravity="moon", model="bekker")
    ok = r["valid"] & (r["sinkage"] <= 0.03) & (r["drawbar_pull"] >= 0.15 * load)
    volume = np.where(ok, math.pi * diameter**2 * width / 4.0, np.inf)
    print(f"{ok.size} designs, {int(ok.sum())} meet sinkage <= 3 cm and DP/W >= 0.15 "
          f"at W = {load:.1f} N per wheel")
    if not ok.any():
        print("no design meets the requirements")
        return 1
    i, j = np.unravel_index(np.argmin(volume), volume.shape)
    print(f"least volume: D = {diameter[i, 0]:.3f} m, b = {width[0, j]:.3f} m, "
          f"sinkage {r['sinkage'][i, j] * 100:.2f} cm, DP/W {r['drawbar_pull'][i, j] / load:.3f}, "
          f"volume {volume[i, j] * 1e3:.2f} L")
    return 0


if __name__ == "__main__":
    sys.exit(main())

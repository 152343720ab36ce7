#!/usr/bin/env python3
"""Plain timing of the Python module (no pytest-benchmark): medians of repeated runs.

  PYTHONPATH=build/release/python /usr/bin/python3 python/bench/bench_python.py

1. terramech.wheel over 10^6 loads (target <= 0.3 s), closed-form Bekker; Wong-Reece over 10^5.
2. One terramech.report call's overhead above the C++ evaluation alone (target <= 50 us):
   the median of the Python call minus the median of build_report + report_json in C++.
"""

import statistics
import sys
import time

import numpy as np

import terramech


def median_seconds(f, repeat):
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        f()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main():
    repeat = int(sys.argv[1]) if len(sys.argv) > 1 else 7
    soil = terramech.load_soil("lunar-regolith")
    # The Wong-Reece stress integral costs ~20 us an evaluation in C++ itself: 10^5 loads.
    for model, n in (("bekker", 1_000_000), ("wong-reece", 100_000)):
        loads = np.linspace(50.0, 500.0, n)
        t = median_seconds(
            lambda: terramech.wheel(soil, 0.5, 0.2, loads, 0.2, gravity="moon", model=model),
            repeat if model == "bekker" else 3)
        print(f"wheel, {n:.0e} loads, {model}: median {t:.3f} s ({t * 1e6 / n:.3f} us per load)")

    vehicle = terramech.load_vehicle("apollo-lrv")
    for model, calls in (("bekker", 2000), ("wong-reece", 100)):
        python = median_seconds(lambda: terramech.report(vehicle, soil, 0.1, model=model), calls)
        cpp = terramech._terramech._report_evaluation_seconds(vehicle, soil, 0.1, repeat=calls,
                                                              model=model)
        print(f"report apollo-lrv on lunar-regolith, {model}: Python call median "
              f"{python * 1e6:.1f} us, C++ evaluation median {cpp * 1e6:.1f} us, "
              f"overhead {(python - cpp) * 1e6:.1f} us")


if __name__ == "__main__":
    main()

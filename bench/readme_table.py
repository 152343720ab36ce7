#!/usr/bin/env python3
"""The README's benchmark table, from Google Benchmark's JSON output (no hand-copied figure).

  bench/readme_table.py OUT.json [OUT.json ...] > table.md

Each JSON file is one run of terramech_bench, terramech_route_bench or terramech_campaign_bench
with --benchmark_out=OUT.json --benchmark_out_format=json and repetitions (the medians are
read; a benchmark run once is read as it is). The rows, their order, their wording and their
targets are ROWS below; a row whose benchmark is in none of the files is left out, and a
benchmark in the files that no row names is listed on standard error.
"""

import json
import sys

# (benchmark name, what it measures, what to show, target). What to show: "time" (the median
# real time in its unit), or the name of a counter with how to print it.
ROWS = [
    ("BM_BekkerWheel", "closed-form wheel (sinkage, compaction, bulldozing, thrust, DP), "
     "soil prepared", "time", "100 ns"),
    ("BM_BekkerWheelIncludingSoilConstants", "the same, soil constants computed each time",
     "time", ""),
    ("BM_Track", "closed-form track", "time", ""),
    ("BM_VehicleOperatingPoint/0", "six-wheel rover, Bekker wheels: vehicle evaluation and "
     "operating point", "time", "20 us"),
    ("BM_MaxClimbableSlope/0", "six-wheel rover, Bekker wheels: maximum climbable slope", "time",
     ""),
    ("BM_VehicleOperatingPoint/1", "six-wheel rover, Wong-Reece wheels (the default): operating "
     "point, peak pull searched", "time", ""),
    ("BM_MaxClimbableSlope/1", "six-wheel rover, Wong-Reece wheels: maximum climbable slope",
     "time", ""),
    ("BM_MeanFreePathAreaLaw", "mean free path, area law (E1 moments)", "time", "1 us"),
    ("BM_MonteCarloMillionRocks", "Monte Carlo MFP, one million rocks", "time", "1 s"),
    ("BM_WongReecePoint", "Wong-Reece wheel, one point (theta_1 solve, DP, torque; "
     "`integrals` a point)", "time+integrals", "10 us"),
    ("BM_WongReeceCurve101", "Wong-Reece wheel, 101-point slip curve", "time", "2 ms"),
    ("BM_LunarWheelSizingStudy", "design study, 2 variables, 3 constraints, 1 soil, 2 slopes "
     "(Bekker)", "time", "50 ms"),
    ("BM_LunarParetoFront20", "Pareto front, 20 points", "time", "1 s"),
    ("BM_ForwardSweepLunar/2/real_time", "forward sweep, lunar study (4 wheels), 1000 x 1000 "
     "designs x 2 slopes, 2 threads", "rate:evaluations_per_second", "5 million/s"),
    ("BM_ForwardSweepLunar/1/real_time", "the same on one thread",
     "rate:evaluations_per_second", ""),
    ("BM_ForwardSweepLunarTorque/real_time", "the README's sweep example: the lunar study with "
     "its torque requirement (operating point of every design), 2 threads",
     "rate:evaluations_per_second", "3 million/s"),
    ("BM_ForwardSweepWheelCount/real_time", "forward sweep, wheel-count trade (4 to 8 wheels "
     "with grousers), 2 threads", "rate:evaluations_per_second", "5 million/s"),
    ("BM_LunarWongReeceStudy", "design study with Wong-Reece wheels, 2 variables, no "
     "sensitivities", "time", "2 s"),
    ("BM_Fbm2048", "2048 x 2048 fBm DEM (FFTW)", "time", "1.5 s"),
    ("BM_CratersAndRocks2048", "10^4 craters and 10^5 rocks drawn and added to it", "time",
     "1 s"),
    ("BM_Stats2048", "`terrain stats` of it", "time", "0.5 s"),
    ("BM_DriveBekker/real_time", "drive, Curiosity, Bekker wheels, 100 m DEM at 5 cm, 0.1 s "
     "steps, 2000 steps", "factor:real_time_factor", "10^4 x"),
    ("BM_DriveWongReece/real_time", "the same with Wong-Reece wheels (tabulated per soil)",
     "factor:real_time_factor", "10^3 x"),
    ("BM_DriveJsonText/real_time", "drive JSON, 20 m at 5 cm/s (4,000 steps, 11.9 MB), "
     "written in pieces", "bytes", "200 MB/s"),
    ("BM_DriveJsonTree/real_time", "the same through the JSON tree (json::dump)", "bytes", ""),
    ("BM_Route2048/cost:0/iterations:1", "route, Curiosity, Bekker wheels, 2048 x 2048 DEM "
     "corner to corner, least energy, cost table included (nearly every cell expanded)", "time",
     "2 s"),
    ("BM_Route2048/cost:2/iterations:1", "the same, least distance", "time", "2 s"),
    ("BM_Campaign/1/20/iterations:1/repeats:3/real_time", "campaign: the README's, Curiosity route and drive on 40 m "
     "sites at 10 cm, 20 tasks, one thread", "per_task", ""),
    ("BM_Campaign/2/20/iterations:1/repeats:3/real_time", "the same on 2 threads", "per_task",
     "1,000 tasks in 10 min (0.6 s a task)"),
    ("BM_TestDataDrawbarPull", "test-data wheel: drawbar pull at a load and slip between tested "
     "ones", "time", ""),
    ("BM_TestDataWheelPoint", "test-data wheel point: drawbar pull, towed resistance, torque "
     "and sinkage", "time", "100 ns"),
    ("BM_ReportUncertainty1000/real_time", "`report --uncertainty 1000`, one vehicle, soil and "
     "slope, closed form, 2 threads", "time", "50 ms"),
    ("BM_FitWongReece3Params20Points", "`fit`: 3 Wong-Reece soil parameters to 20 tests (60 "
     "values), 8 starts, one core", "time", "2 s"),
]


def significant(x, digits=3):
    """`x` to `digits` significant figures, without an exponent."""
    if x == 0:
        return "0"
    text = f"{x:.{digits}g}"
    if "e" in text:
        text = f"{x:.0f}"
    return text


def time_text(seconds):
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("us", 1e-6), ("ns", 1e-9)):
        if seconds >= scale:
            return f"{significant(seconds / scale)} {unit}"
    return f"{significant(seconds / 1e-9)} ns"


def seconds(entry):
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[entry.get("time_unit", "ns")]
    name = entry.get("run_name", entry["name"])
    key = "real_time" if "/real_time" in name or "cpu_time" not in entry else "cpu_time"
    return entry[key] * scale


def shown(entry, what):
    if what == "time":
        return time_text(seconds(entry))
    if what == "time+integrals":
        return f"{time_text(seconds(entry))} ({entry['integrals']:.1f} integrals)"
    if what == "bytes":
        return f"{significant(entry['bytes_per_second'] / 1e6)} MB/s"
    if what == "per_task":
        return f"{significant(entry['per_task_s'])} s a task"
    kind, counter = what.split(":")
    value = entry[counter]
    if kind == "rate":
        return f"{significant(value / 1e6)} million evaluations/s"
    return f"{value:,.0f} x real time"


def main(paths):
    medians = {}
    dates = set()
    for path in paths:
        with open(path) as f:
            data = json.load(f)
        dates.add(data["context"]["date"][:10])
        for entry in data["benchmarks"]:
            name = entry.get("run_name", entry["name"])
            if entry.get("run_type") == "aggregate":
                if entry.get("aggregate_name") == "median":
                    medians[name] = entry
            elif name not in medians:
                medians[name] = entry  # run once
    print(f"Medians of Google Benchmark runs on {', '.join(sorted(dates))}, generated by "
          "`bench/readme_table.py`:")
    print()
    print("| benchmark | median | target |")
    print("|---|---|---|")
    named = set()
    for name, what_it_is, what, target in ROWS:
        named.add(name)
        if name in medians:
            print(f"| {what_it_is} | {shown(medians[name], what)} | {target} |")
    for name in sorted(set(medians) - named):
        print(f"readme_table.py: {name} is in no row", file=sys.stderr)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])

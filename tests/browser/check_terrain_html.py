#!/usr/bin/env python3
"""Browser test of `terramech terrain render -o view.html`: a generated site (16 m at 5 cm, lunar
craters and rocks, with their lists) is rendered, headless Chromium (Debian's chromium package)
loads the page, and its DOM must hold the decoded relief image, the five plots with their titles
and axis titles, and the statistics table with the Hurst exponent of `terrain stats`.
Usage: check_terrain_html.py TERRAMECH_CLI SOURCE_DIR WORK_DIR"""
import json
import os
import re
import shutil
import subprocess
import sys

from check_html_report import CHROMIUM_FLAGS, check_layout, colour_counts, fail

# Reports the relief's decoded width into the DOM once the page has loaded. Only the copy the
# browser loads has it: the page itself has no script.
PROBE = ('<script>window.addEventListener("load", function () {'
         'var img = document.querySelector("img.relief");'
         'document.body.setAttribute("data-natural-width", img ? String(img.naturalWidth) : "none");'
         '});</script>')
PLOTS = ["Height distribution", "Variogram: RMS height difference against lag",
         "Slope distribution (over 1 m)", "Crater cumulative size-frequency",
         "Rock cumulative size-frequency"]
AXES = ["height [m]", "cells [-]", "lag L [m]", "RMS height difference [m]", "slope [deg]",
        "diameter D [m]", "N(&gt;=D) [1/m^2]"]


def run(args):
    result = subprocess.run(args, capture_output=True, text=True)
    if result.returncode != 0:
        fail("%s exited %d: %s" % (" ".join(args), result.returncode, result.stderr.strip()))
    return result.stdout


def main():
    cli, work = sys.argv[1], sys.argv[3]
    chromium = shutil.which("chromium")
    if chromium is None:
        fail("chromium is not installed (scripts/install-deps.sh installs it)")
    os.makedirs(work, exist_ok=True)
    dem = os.path.join(work, "terrain.tif")
    craters = os.path.join(work, "terrain-craters.csv")
    rocks = os.path.join(work, "terrain-rocks.csv")
    run([cli, "terrain", "generate", "--size", "16 m", "--resolution", "5 cm", "--craters", "moon",
         "--crater-min", "0.5 m", "--crater-max", "4 m", "--rocks", "lunar", "--craters-csv",
         craters, "--rocks-csv", rocks, "-o", dem])
    html = os.path.join(work, "terrain.html")
    run([cli, "terrain", "render", dem, "--craters-csv", craters, "--rocks-csv", rocks, "-o",
         html])
    hurst = "%.3g" % json.loads(run([cli, "terrain", "stats", dem, "--format", "json"]))["hurst"]

    page = open(html).read()
    # Its scripts (the 3-D view's, three.js inlined) are in the page: nothing is fetched.
    for external in ("<script src", "<link", 'href="http', 'src="http'):
        if external in page:
            fail("the page is not self-contained: %r" % external)
    probe = os.path.join(work, "terrain-probe.html")
    with open(probe, "w") as out:
        out.write(page.replace("</body>", PROBE + "</body>"))
    profile = os.path.join(work, "chromium-profile-terrain")
    shutil.rmtree(profile, ignore_errors=True)
    common = CHROMIUM_FLAGS + ["--user-data-dir=" + profile]
    dom = subprocess.run([chromium] + common + ["--dump-dom", "file://" + probe],
                         capture_output=True, text=True, timeout=120).stdout
    png = os.path.join(work, "terrain.png")
    subprocess.run([chromium] + common + ["--window-size=1100,4000", "--screenshot=" + png,
                                          "file://" + probe],
                   capture_output=True, timeout=120, check=True)

    width = re.search(r'data-natural-width="(\w+)"', dom)
    if width is None:
        fail("the probe did not run: no data-natural-width in the DOM")
    if width.group(1) in ("none", "0"):
        fail("the relief image did not decode (naturalWidth %s)" % width.group(1))
    if int(width.group(1)) != 320:
        fail("the relief is %s px wide, expected 320 (16 m at 5 cm)" % width.group(1))
    if dom.count("<svg") != len(PLOTS):
        fail("expected %d plots, found %d svg" % (len(PLOTS), dom.count("<svg")))
    for text in PLOTS + AXES:
        if text not in dom:
            fail("%r missing from the rendered DOM" % text)
    row = re.search(r'<tr data-quantity="hurst"><th>[^<]*</th><td class="num">([^<]*)</td>', dom)
    if row is None:
        fail("the statistics table has no Hurst row")
    if row.group(1) != hurst:
        fail("the Hurst exponent is %r in the table, %r in terrain stats" % (row.group(1), hurst))
    for cls, least in (('class="bar"', 20), ('class="marker"', 20), ('class="series"', 3)):
        if dom.count(cls) < least:
            fail("expected at least %d %s, found %d" % (least, cls, dom.count(cls)))
    # The histogram bars are the first series colour, filled: thousands of pixels.
    counts = colour_counts(png, {"blue": (0x1f, 0x77, 0xb4)})
    print("pixels in the screenshot:", counts, "naturalWidth", width.group(1), "Hurst", hurst)
    if counts["blue"] < 5000:
        fail("the histograms are not drawn (%d blue pixels)" % counts["blue"])
    # Its 3-D view's errors are checked with WebGL on (check_view3d.py).
    check_layout(chromium, html, work, "terrain", len(PLOTS), errors=False)
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main()

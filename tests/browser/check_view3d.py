#!/usr/bin/env python3
"""Browser test of the 3-D views and the traversability map (issue 32, docs/pictures.md): the
`drive`, `route` and `terrain render` pages of a generated site load in headless Chromium (WebGL through SwiftShader) without
a console error, their canvas is drawn (not blank), and on the drive page the time slider's
pose moves the rover from the traverse's first pose to its last, where the drive's JSON puts
it; on the route page it moves the vehicle along the plan. A 2048 x 2048 DEM gives a page under 15 MB. The pages are self-contained: three.js is
inlined, nothing is fetched. The `terrain traversability -o map.html` page shows its map at the
DEM's size with a legend of the five verdicts inside the page. The drive page's plots keep every
text inside its figure, their legends outside the data, and no two texts overlapping.
Usage: check_view3d.py TERRAMECH_CLI SOURCE_DIR WORK_DIR"""
import json
import os
import re
import shutil
import subprocess
import sys

from check_html_report import CATCH, CHROMIUM_FLAGS, check_layout, fail, probe

# WebGL without a GPU: ANGLE on SwiftShader, Chromium's software renderer.
WEBGL_FLAGS = ["--use-gl=angle", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"]
# Reports into the DOM once the page has loaded: the errors, the drawn pixels, and the rover's
# position at the first pose and at the slider's last.
PROBE = ('<script>window.addEventListener("load", function () {'
         'var b = document.body, v = window.terramechView;'
         'b.setAttribute("data-errors", window.__errors.join(" | "));'
         'if (!v) { b.setAttribute("data-view", "none"); return; }'
         'b.setAttribute("data-view", "yes");'
         'var view = document.getElementById("terramech-view");'
         'b.setAttribute("data-drawn", view.getAttribute("data-rendered"));'
         'var s = document.getElementById("terramech-step");'
         'var first = v.roverPosition();'
         'if (s) { s.value = s.max; s.dispatchEvent(new Event("input")); }'
         'b.setAttribute("data-poses", JSON.stringify([first, v.roverPosition(), v.poses]));'
         '});</script>')


def run(args):
    result = subprocess.run(args, capture_output=True, text=True)
    if result.returncode not in (0, 1):
        fail("%s exited %d: %s" % (" ".join(args), result.returncode, result.stderr.strip()))
    return result.stdout


def check_self_contained(page, name):
    for external in ("<script src", "<link", 'src="http', 'href="http', "import("):
        if external in page:
            fail("%s is not self-contained: %r" % (name, external))


def load(chromium, page, work, name):
    """The probe's attributes of the rendered page, as a dict. A page that fails is loaded once
    more (headless Chromium under a loaded machine has failed to start WebGL once), and fails
    the test only when it fails again: the first failure is printed."""
    try:
        return load_once(chromium, page, work, name)
    except SystemExit:
        print("%s: failed once, loading it again" % name)
        return load_once(chromium, page, work, name + "-again")


def load_once(chromium, page, work, name):
    probed = os.path.join(work, name + "-probe.html")
    with open(probed, "w") as out:
        out.write(page.replace("<body>", "<body>" + CATCH, 1).replace("</body>", PROBE + "</body>"))
    profile = os.path.join(work, "chromium-profile-" + name)
    shutil.rmtree(profile, ignore_errors=True)
    dom = subprocess.run([chromium] + CHROMIUM_FLAGS + WEBGL_FLAGS +
                         ["--user-data-dir=" + profile, "--window-size=1200,900", "--dump-dom",
                          "file://" + probed], capture_output=True, text=True, timeout=180).stdout
    body = re.search(r"<body([^>]*)>", dom)
    if body is None:
        fail("%s: no body in the rendered DOM" % name)
    attributes = dict(re.findall(r'data-([a-z]+)="([^"]*)"', body.group(1)))
    if attributes.get("view") != "yes":
        fail("%s: the 3-D view did not start (no window.terramechView): %r" % (name, attributes))
    if attributes.get("errors"):
        fail("%s: console errors: %s" % (name, attributes["errors"]))
    drawn = int(attributes.get("drawn", "0"))
    # The canvas is 1100 x 560 at most (the page is 1200 px wide): a site fills a good part.
    if drawn < 50000:
        fail("%s: the canvas is blank or nearly (%d pixels drawn)" % (name, drawn))
    return attributes


def main():
    cli, work = sys.argv[1], sys.argv[3]
    chromium = shutil.which("chromium")
    if chromium is None:
        fail("chromium is not installed (scripts/install-deps.sh installs it)")
    os.makedirs(work, exist_ok=True)
    dem = os.path.join(work, "view3d.tif")
    run([cli, "terrain", "generate", "--size", "24 m", "--resolution", "10 cm", "--rms", "5 cm",
         "--craters", "moon", "--crater-min", "1 m", "--crater-max", "5 m", "--seed", "4",
         "-o", dem])

    # The drive page: the slider's last pose puts the rover where the drive ended.
    drive = ["drive", "curiosity", "--terrain", dem, "--soil", "marssim-sand", "--model",
             "bekker", "--start", "4,12", "--distance", "8 m"]
    html = os.path.join(work, "view3d-drive.html")
    run([cli] + drive + ["-o", html])
    end = json.loads(run([cli] + drive + ["--format", "json"]))["steps"][-1]
    page = open(html).read()
    check_self_contained(page, "the drive page")
    a = load(chromium, page, work, "drive")
    first, last, poses = json.loads(a["poses"].replace("&quot;", '"'))
    if first is None or last is None:
        fail("the drive page has no rover")
    if poses < 2:
        fail("the drive page has %d poses" % poses)
    if abs(first[0] - 4.0) > 1e-3 or abs(first[1] - 12.0) > 1e-3:
        fail("the rover starts at %r, not at the drive's start (4, 12)" % (first,))
    moved = ((last[0] - first[0]) ** 2 + (last[1] - first[1]) ** 2) ** 0.5
    if moved < 7.0:
        fail("the slider moved the rover %.3g m, the drive went 8 m" % moved)
    if abs(last[0] - end["x"]) > 1e-3 or abs(last[1] - end["y"]) > 1e-3:
        fail("the rover's last pose %r is not the drive's end %r" % (last, end))
    print("drive page:", len(page) // 1000, "kB,", a["drawn"], "pixels drawn, rover", first, "->",
          last)
    # Its plots: the two profiles, speed and power, and six wheels' slip and torque.
    check_layout(chromium, html, work, "drive", 16, errors=False)

    # The route page: the vehicle posed along the plan, from its first point to its last.
    plan = ["route", "curiosity", "--terrain", dem, "--soil", "marssim-sand", "--model",
            "bekker", "--from", "4,12", "--to", "20,14"]
    html = os.path.join(work, "view3d-route.html")
    run([cli] + plan + ["-o", html])
    path = json.loads(run([cli] + plan + ["--format", "json"]))["path"]
    page = open(html).read()
    check_self_contained(page, "the route page")
    a = load(chromium, page, work, "route")
    first, last, poses = json.loads(a["poses"].replace("&quot;", '"'))
    if poses != len(path):
        fail("the route page has %d poses for the %d points of the path" % (poses, len(path)))
    for pose, point in ((first, path[0]), (last, path[-1])):
        if abs(pose[0] - point["x"]) > 1e-3 or abs(pose[1] - point["y"]) > 1e-3:
            fail("the rover at %r is not at the path's point %r" % (pose, point))
    print("route page:", len(page) // 1000, "kB,", a["drawn"], "pixels drawn,", poses, "poses")

    # The terrain page, of a 2048 x 2048 DEM: under 15 MB, drawn.
    big = os.path.join(work, "view3d-big.tif")
    run([cli, "terrain", "generate", "--size", "102.4 m", "--resolution", "5 cm", "--rms", "20 cm",
         "-o", big])
    html = os.path.join(work, "view3d-terrain.html")
    run([cli, "terrain", "render", big, "-o", html])
    page = open(html).read()
    check_self_contained(page, "the terrain page")
    if len(page.encode()) > 15e6:
        fail("the terrain page of a 2048 x 2048 DEM is %.1f MB, more than 15" % (len(page) / 1e6))
    t = load(chromium, page, work, "terrain")
    print("terrain page (2048 x 2048 DEM):", len(page) // 1000, "kB,", t["drawn"], "pixels drawn")

    # The traversability page: its map decodes at the DEM's size, its legend lists the five
    # verdicts and lies inside the page, and nothing errs.
    html = os.path.join(work, "view3d-map.html")
    run([cli, "terrain", "traversability", dem, "--vehicle", "curiosity", "--soil",
         "marssim-sand", "--model", "bekker", "-o", html])
    page = open(html).read()
    check_self_contained(page, "the traversability page")
    map_probe = ('<script>window.addEventListener("load", function () {'
                 'var b = document.body, img = document.querySelector("img.map"),'
                 ' legend = document.querySelector("table.legend");'
                 'b.setAttribute("data-errors", window.__errors.join(" | "));'
                 'b.setAttribute("data-width", img ? String(img.naturalWidth) : "none");'
                 'b.setAttribute("data-rows", String(legend ? legend.rows.length : 0));'
                 'b.setAttribute("data-inside", legend && legend.getBoundingClientRect().right <='
                 ' document.documentElement.clientWidth ? "yes" : "no");'
                 '});</script>')
    m = probe(chromium, page, work, "map", before=CATCH, after=map_probe)
    if m.get("errors"):
        fail("the traversability page: console errors: %s" % m["errors"])
    if m.get("width") != "240":
        fail("the map image is %s px wide, expected 240 (24 m at 10 cm)" % m.get("width"))
    if m.get("rows") != "6":
        fail("the legend has %s rows, expected a header and five verdicts" % m.get("rows"))
    if m.get("inside") != "yes":
        fail("the legend runs out of the page")
    print("traversability page:", len(page) // 1000, "kB, map", m["width"], "px, legend inside")
    print("5 passed, 0 failed")


if __name__ == "__main__":
    main()

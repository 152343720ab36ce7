#!/usr/bin/env python3
"""Browser test of the HTML report: headless Chromium (Debian's chromium package) loads the
report, its DOM must hold the three plots with data, and a screenshot must show the plotted
series in their colours. Usage: check_html_report.py TERRAMECH_CLI SOURCE_DIR WORK_DIR [synth]; with `synth`, the
same for the HTML of `terramech synth`."""
import html as html_lib
import os
import re
import shutil
import struct
import subprocess
import sys
import zlib

CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                  "--no-first-run", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--hide-scrollbars"]
# The first three series colours of the SVG plots (lib/src/io/svg_plot.cpp).
SERIES = {"blue": (0x1f, 0x77, 0xb4), "red": (0xd6, 0x27, 0x28), "green": (0x2c, 0xa0, 0x2c)}


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def read_png(path):
    """Decodes an 8-bit RGB or RGBA PNG into (width, height, channels, rows of bytes)."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(path + " is not a PNG")
    pos, idat, width, height, channels = 8, b"", 0, 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour not in (2, 6):
                fail("unsupported PNG format: depth %d colour type %d" % (depth, colour))
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        kind, row = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        if kind == 1:
            for i in range(channels, stride):
                row[i] = (row[i] + row[i - channels]) & 0xFF
        elif kind == 2:
            row = bytearray((a + b) & 0xFF for a, b in zip(row, previous))
        elif kind == 3:
            for i in range(stride):
                left = row[i - channels] if i >= channels else 0
                row[i] = (row[i] + ((left + previous[i]) >> 1)) & 0xFF
        elif kind == 4:
            for i in range(stride):
                a = row[i - channels] if i >= channels else 0
                b = previous[i]
                c = previous[i - channels] if i >= channels else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                row[i] = (row[i] + pred) & 0xFF
        rows.append(row)
        previous = row
    return width, height, channels, rows


def colour_counts(png, colours):
    width, height, channels, rows = read_png(png)
    counts = {name: 0 for name in colours}
    for row in rows:
        for x in range(0, width * channels, channels):
            r, g, b = row[x], row[x + 1], row[x + 2]
            for name, (cr, cg, cb) in colours.items():
                if abs(r - cr) < 24 and abs(g - cg) < 24 and abs(b - cb) < 24:
                    counts[name] += 1
    return counts


def render(chromium, html, work, name, window):
    """Loads `html` in headless Chromium with a fresh profile: the rendered DOM, and the path
    of a screenshot of size `window` ("W,H")."""
    profile = os.path.join(work, "chromium-profile-" + name)
    shutil.rmtree(profile, ignore_errors=True)
    common = CHROMIUM_FLAGS + ["--user-data-dir=" + profile]
    dom = subprocess.run([chromium] + common + ["--dump-dom", "file://" + html],
                         capture_output=True, text=True, timeout=120).stdout
    png = os.path.join(work, name + ".png")
    subprocess.run([chromium] + common + ["--window-size=" + window, "--screenshot=" + png,
                                          "file://" + html],
                   capture_output=True, timeout=120, check=True)
    return dom, png


# Measures every plot once the page has loaded (only the copy the browser loads has it): each
# text of an svg.plot (title, tick labels, axis labels, legend) must lie inside the figure, no
# legend entry may reach into the data's frame, and no two texts may overlap. The problems, one
# per line, go into the body's data-layout attribute; data-plots counts the plots measured.
LAYOUT_PROBE = ('<script>window.addEventListener("load", function () {'
                'var problems = [], plots = document.querySelectorAll("svg.plot");'
                'function inside(a, b) { return a.left >= b.left - 1 && a.right <= b.right + 1 &&'
                ' a.top >= b.top - 1 && a.bottom <= b.bottom + 1; }'
                'function meet(a, b) { return a.left < b.right - 1 && b.left < a.right - 1 &&'
                ' a.top < b.bottom - 1 && b.top < a.bottom - 1; }'
                'plots.forEach(function (svg, i) {'
                ' var box = svg.getBoundingClientRect(), frame = svg.querySelector("rect.frame");'
                ' var f = frame ? frame.getBoundingClientRect() : null;'
                ' var title = (svg.querySelector("text.title") || {}).textContent || ("plot " + i);'
                ' var texts = Array.prototype.slice.call(svg.querySelectorAll("text"));'
                ' var boxes = texts.map(function (t) { return t.getBoundingClientRect(); });'
                ' texts.forEach(function (t, k) {'
                '  var b = boxes[k], what = title + ": " + JSON.stringify(t.textContent);'
                '  if (b.width == 0) return;'
                '  if (!inside(b, box)) problems.push(what + " runs out of the figure");'
                '  if (t.classList.contains("legend") && f && meet(b, f))'
                '   problems.push(what + " (legend) reaches into the data");'
                '  for (var m = 0; m < k; ++m) if (boxes[m].width > 0 && meet(b, boxes[m]))'
                '   problems.push(what + " overlaps " + JSON.stringify(texts[m].textContent));'
                ' });'
                '});'
                'document.body.setAttribute("data-plots", String(plots.length));'
                'document.body.setAttribute("data-layout", problems.join("\\n"));'
                '});</script>')


def probe(chromium, page, work, name, before="", after=""):
    """Loads the text `page` with `before` inserted after <body> and `after` before </body>
    (scripts that report into the body's data- attributes) in a 1200 x 900 window with a fresh
    profile: the body's data- attributes of the rendered DOM, as a dict."""
    probed = os.path.join(work, name + "-probe.html")
    with open(probed, "w") as out:
        out.write(page.replace("<body>", "<body>" + before, 1).replace("</body>", after + "</body>"))
    profile = os.path.join(work, "chromium-profile-" + name)
    shutil.rmtree(profile, ignore_errors=True)
    dom = subprocess.run([chromium] + CHROMIUM_FLAGS + ["--user-data-dir=" + profile,
                                                        "--window-size=1200,900", "--dump-dom",
                                                        "file://" + probed],
                         capture_output=True, text=True, timeout=180).stdout
    body = re.search(r"<body([^>]*)>", dom)
    return dict(re.findall(r'data-([a-z]+)="([^"]*)"', body.group(1) if body else ""))


# Catches errors from the start of the page into window.__errors (script errors and
# console.error); only the copy the browser loads has it.
CATCH = ('<script>window.__errors = [];'
         'window.addEventListener("error", function (e) { window.__errors.push(String(e.message)); });'
         'var __error = console.error; console.error = function () {'
         ' window.__errors.push(Array.prototype.join.call(arguments, " ")); };</script>')
ERRORS = ('<script>window.addEventListener("load", function () {'
          'document.body.setAttribute("data-errors", window.__errors.join(" | ")); });</script>')


def check_layout(chromium, html, work, name, least, errors=True):
    """Loads `html` with LAYOUT_PROBE and fails on any layout problem, or when fewer than
    `least` plots were measured; with `errors`, on any console error too (a page with a 3-D
    view has its errors checked where WebGL is on)."""
    with open(html) as f:
        attributes = probe(chromium, f.read(), work, name + "-layout",
                           before=CATCH if errors else "",
                           after=LAYOUT_PROBE + (ERRORS if errors else ""))
    if errors and attributes.get("errors"):
        fail("%s: console errors: %s" % (name, html_lib.unescape(attributes["errors"])))
    if "plots" not in attributes:
        fail("%s: the layout probe did not run" % name)
    plots = int(attributes["plots"])
    if plots < least:
        fail("%s: %d plots measured, expected at least %d" % (name, plots, least))
    problems = html_lib.unescape(attributes.get("layout", ""))
    if problems:
        fail("%s: plot layout:\n  %s" % (name, problems.replace("\n", "\n  ")))
    print("%s: %d plots, every text inside its figure, legends outside the data, no overlaps%s"
          % (name, plots, ", no console error" if errors else ""))


def check_synth(cli, source, work, chromium):
    """The synthesis HTML: the feasible region with its boundaries and optimum, and the
    Pareto front, drawn in a real browser."""
    html = os.path.join(work, "synth.html")
    # The study with its vehicle's bulldozing the onset ramp (the default until issue 28): under
    # the ramp the drawbar-pull requirement binds beside the sinkage limit, so the region has
    # both boundaries; under the default, none, only the sinkage limit binds.
    with open(os.path.join(source, "vehicles", "apollo-lrv.yaml")) as f:
        vehicle = f.read().replace("id: apollo-lrv", "id: lrv-onset", 1)
    vehicle += "\nevaluation:\n  study: lunar-wheel-sizing\n  bulldozing: onset\n"
    vehicle_path = os.path.join(work, "lrv-onset.yaml")
    with open(vehicle_path, "w") as f:
        f.write(vehicle)
    with open(os.path.join(source, "examples", "studies", "lunar-wheel-sizing.yaml")) as f:
        study = f.read().replace("vehicle: apollo-lrv", "vehicle: " + vehicle_path, 1)
    study_path = os.path.join(work, "lunar-wheel-sizing.yaml")
    with open(study_path, "w") as f:
        f.write(study)
    with open(html, "w") as out:
        subprocess.run([cli, "synth", study_path,
                        "--format", "html", "--pareto", "energy_per_metre", "--points", "8",
                        "--soil-dir", os.path.join(source, "soils"), "--vehicle-dir",
                        os.path.join(source, "vehicles")], stdout=out, check=True)
    dom, png = render(chromium, html, work, "synth", "1000,2400")
    if dom.count("<svg") != 2:
        fail("expected the region and the Pareto plot, found %d svg" % dom.count("<svg"))
    for needle in ('class="region"', 'class="feasible"', 'class="optimum"',
                   'data-requirement="sinkage &lt;= 0.03 m"',
                   'data-requirement="drawbar_pull_to_weight &gt;= 0.15"', 'class="series"'):
        if needle not in dom:
            fail("%s missing from the rendered DOM" % needle)
    # The region's fill and the first two boundary colours (lib/src/io/svg_region.cpp); blue is
    # also the Pareto series.
    counts = colour_counts(png, {"feasible": (0xc7, 0xe9, 0xc0), "red": (0xd6, 0x27, 0x28),
                                 "blue": (0x1f, 0x77, 0xb4)})
    print("pixels in the screenshot:", counts)
    check_layout(chromium, html, work, "synth", 1)
    if counts["feasible"] < 5000:
        fail("the feasible region is not drawn (%d pixels)" % counts["feasible"])
    # The sinkage boundary (red) is a 2 px line about 250 px long; anti-aliasing leaves about
    # 350 pixels in its exact colour. A missing line leaves none.
    for name in ("red", "blue"):
        if counts[name] < 200:
            fail("the %s boundary is not drawn (%d pixels)" % (name, counts[name]))
    print("1 passed, 0 failed")


def main():
    cli, source, work = sys.argv[1], sys.argv[2], sys.argv[3]
    chromium = shutil.which("chromium")
    if chromium is None:
        fail("chromium is not installed (scripts/install-deps.sh installs it)")
    os.makedirs(work, exist_ok=True)
    if len(sys.argv) > 4 and sys.argv[4] == "synth":
        check_synth(cli, source, work, chromium)
        return
    html = os.path.join(work, "report.html")
    subprocess.run([cli, "report", "curiosity", "--soil", "marssim-sand", "--soil",
                    "lunar-regolith", "--soil", "dry-sand-lll", "--soil-dir",
                    os.path.join(source, "soils"), "--vehicle-dir",
                    os.path.join(source, "vehicles"), "-o", html], check=True)
    # The window is tall enough for the plots below the comparison table.
    dom, png = render(chromium, html, work, "report", "900,2200")
    # DP/W against slip and against slope, the torque per wheel and the power against slope.
    if dom.count("<svg") != 4:
        fail("expected 4 plots in the rendered DOM, found %d" % dom.count("<svg"))
    if dom.count('class="series"') < 12:
        fail("expected a series per soil in each plot, found %d" % dom.count('class="series"'))
    for axis in ("slip [-]", "slope [deg]", "drawbar pull / weight [-]", "electrical power [W]",
                 "torque [N m]"):
        if axis not in dom:
            fail("axis label %r missing" % axis)
    counts = colour_counts(png, SERIES)
    print("series pixels in the screenshot:", counts)
    for name, n in counts.items():
        # Each series is drawn in three plots as a 2 px line hundreds of pixels long.
        if n < 600:
            fail("the %s series is not drawn (%d pixels)" % (name, n))
    check_layout(chromium, html, work, "report", 4)

    # Fourteen soils at three slopes: legends longer than the frame is tall (42 entries in the
    # slip plot), colours used again dashed after twelve; every entry stays inside its figure.
    many = os.path.join(work, "report-many.html")
    soils = ["marssim-sand", "lunar-regolith", "dry-sand-lll", "hit-lss1", "lete-sand",
             "toyoura-sand-ishigami", "compact-sand-wong-reece", "loose-sand-wong-reece",
             "sandy-loam-lll-15", "sandy-loam-lll-22", "sandy-loam-michigan-11",
             "sandy-loam-michigan-23", "sandy-loam-hanamoto-26", "sandy-loam-hanamoto-32"]
    args = [cli, "report", "curiosity", "--slope", "0:20:10"]
    for soil in soils:
        args += ["--soil", soil]
    subprocess.run(args + ["--soil-dir", os.path.join(source, "soils"), "--vehicle-dir",
                           os.path.join(source, "vehicles"), "-o", many], check=True)
    check_layout(chromium, many, work, "report-many", 4)

    # The wheel page: the Wong-Reece stresses around the rim at seven slips, each curve with its
    # three marked angles.
    wheel = os.path.join(work, "wheel.html")
    subprocess.run([cli, "wheel", "--soil", "marssim-sand", "--diameter", "0.5 m", "--width",
                    "0.4 m", "--load", "500 N", "--slip", "0:0.6:0.1", "--soil-dir",
                    os.path.join(source, "soils"), "-o", wheel], check=True)
    dom, png = render(chromium, wheel, work, "wheel", "1200,3000")
    for needle in ("Normal stress around the rim", "Shear stress around the rim",
                   "Drawbar pull against slip"):
        if needle not in dom:
            fail("the wheel page has no %r" % needle)
    if dom.count('class="mark"') != 42:
        fail("expected 42 marked angles (7 slips, 3 each, 2 plots), found %d"
             % dom.count('class="mark"'))
    counts = colour_counts(png, SERIES)
    print("wheel page series pixels:", counts)
    for name, n in counts.items():
        if n < 300:
            fail("the %s stress curve is not drawn (%d pixels)" % (name, n))
    check_layout(chromium, wheel, work, "wheel", 5)

    # The other plot pages: compare (measured wheels against both models) and curve.
    for name, args, least in (
            ("compare", ["compare", "--soil", "ding2011-simulant", "--data",
                         os.path.join(source, "tests", "data", "ding2011-smooth.csv"),
                         "--model", "all"], 3),
            ("curve", ["curve", "--soil", "marssim-sand", "--diameter", "0.5 m", "--width",
                       "0.4 m", "--load", "300 N", "--load", "500 N"], 3)):
        page = os.path.join(work, name + ".html")
        subprocess.run([cli] + args + ["--soil-dir", os.path.join(source, "soils"), "-o", page],
                       check=True)
        check_layout(chromium, page, work, name, least)
    print("5 passed, 0 failed")


if __name__ == "__main__":
    main()

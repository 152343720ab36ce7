#include "terramech/io/scene_view.hpp"

#include <cmath>
#include <cstring>
#include <string_view>

#include <fmt/format.h>

#include "terramech/io/base64.hpp"
#include "terramech/io/palette.hpp"
#include "terramech/io/svg_plot.hpp"

namespace terramech::io {
namespace detail {
// cmake/embed_files.cmake: Debian's three.min.js and examples/js/controls/OrbitControls.js.
std::string_view three_js();
std::string_view orbit_controls_js();
}  // namespace detail

namespace {

// `v` as JavaScript: 7 significant digits (single precision, what WebGL draws with).
std::string js_number(double v) {
  return std::isfinite(v) ? fmt::format("{:.7g}", v) : std::string("0");
}

std::string numbers(const std::vector<double>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ',';
    out += js_number(values[i]);
  }
  out += ']';
  return out;
}

// A string as a JavaScript literal (the names of quantities: letters, digits, spaces).
std::string js_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '<') {
      out += "\\u003c";  // never "</script>"
      continue;
    }
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  out += '"';
  return out;
}

std::string float_base64(const std::vector<float>& values) {
  std::string bytes(values.size() * sizeof(float), '\0');
  if (!values.empty()) std::memcpy(bytes.data(), values.data(), bytes.size());
  return base64(bytes);
}

// Appends every piece to `d` (no operator+ chains: GCC 12 warns falsely on them).
template <class... Pieces>
void cat(std::string& d, const Pieces&... pieces) {
  (d.append(pieces), ...);
}

// The scene's data as one JavaScript object literal.
std::string scene_data(const Scene& s) {
  const SceneTerrain& t = s.terrain;
  std::string d;
  cat(d, "{terrain:{columns:", std::to_string(t.columns), ",rows:", std::to_string(t.rows),
      ",cellX:", js_number(t.cell_x), ",cellY:", js_number(t.cell_y),
      ",yOffset:", js_number(t.y_offset), ",heights:\"", float_base64(t.heights), "\",rgb:\"",
      base64(std::string(reinterpret_cast<const char*>(t.rgb.data()), t.rgb.size())), "\"}");
  if (s.rover) {
    const SceneRover& r = *s.rover;
    cat(d, ",rover:{length:", js_number(r.length), ",width:", js_number(r.width),
        ",height:", js_number(r.height), ",clearance:", js_number(r.clearance),
        ",wheelRadius:", js_number(r.wheel_radius), ",wheelWidth:", js_number(r.wheel_width),
        ",wheels:[");
    for (std::size_t k = 0; k < r.wheels.size(); ++k) {
      if (k > 0) d += ',';
      cat(d, "[", js_number(r.wheels[k][0]), ",", js_number(r.wheels[k][1]), "]");
    }
    d += "]}";
  }
  // The poses as columns: t, x, y, z, roll, pitch, yaw.
  std::vector<double> column(s.poses.size());
  const auto add_column = [&](const char* key, double ScenePose::*member) {
    for (std::size_t i = 0; i < s.poses.size(); ++i)
      column[i] = s.poses[i].*member;
    cat(d, ",", key, ":", numbers(column));
  };
  cat(d, ",poses:{n:", std::to_string(s.poses.size()));
  add_column("t", &ScenePose::t);
  add_column("x", &ScenePose::x);
  add_column("y", &ScenePose::y);
  add_column("z", &ScenePose::z);
  add_column("roll", &ScenePose::roll);
  add_column("pitch", &ScenePose::pitch);
  add_column("yaw", &ScenePose::yaw);
  d += "},tracks:[";
  for (std::size_t k = 0; k < s.tracks.size(); ++k) {
    if (k > 0) d += ',';
    std::vector<double> flat;
    for (const auto& p : s.tracks[k])
      flat.insert(flat.end(), p.begin(), p.end());
    d += numbers(flat);
  }
  d += "],quantities:[";
  for (std::size_t q = 0; q < s.quantities.size(); ++q) {
    if (q > 0) d += ',';
    cat(d, "{name:", js_string(s.quantities[q].name), ",unit:", js_string(s.quantities[q].unit),
        ",values:", numbers(s.quantities[q].values), "}");
  }
  // The colour scale of the path and tracks: the maps' viridis (io/palette.hpp), so the page
  // and the C++ pictures draw one scale.
  d += "],scale:[";
  for (std::size_t k = 0; k < kViridisStops.size(); ++k) {
    if (k > 0) d += ',';
    cat(d, "[", js_number(kViridisStops[k][0]), ",", js_number(kViridisStops[k][1]), ",",
        js_number(kViridisStops[k][2]), "]");
  }
  d += "]}";
  return d;
}

// The view's own script: builds the scene from `TERRAMECH_SCENE` into #terramech-view.
constexpr std::string_view kViewScript = R"JS(
(function () {
  var S = TERRAMECH_SCENE, T = S.terrain;
  var section = document.getElementById("terramech-view");
  var holder = document.getElementById("terramech-canvas");
  var width = holder.clientWidth || 900, height = 560;
  function bytes(b64) {
    var s = atob(b64), a = new Uint8Array(s.length);
    for (var i = 0; i < s.length; ++i) a[i] = s.charCodeAt(i);
    return a;
  }
  var heights = new Float32Array(bytes(T.heights).buffer);
  var rgb = bytes(T.rgb);
  var renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  renderer.setSize(width, height);
  holder.appendChild(renderer.domElement);
  var scene = new THREE.Scene();
  scene.background = new THREE.Color(0xffffff);
  var sizeX = T.columns * T.cellX, sizeY = T.rows * T.cellY + T.yOffset;
  var zMin = Infinity, zMax = -Infinity;
  for (var i = 0; i < heights.length; ++i) {
    zMin = Math.min(zMin, heights[i]);
    zMax = Math.max(zMax, heights[i]);
  }
  // The terrain: one vertex a cell centre, two triangles a square between four of them.
  var positions = new Float32Array(3 * T.columns * T.rows);
  var colours = new Float32Array(3 * T.columns * T.rows);
  for (var r = 0; r < T.rows; ++r) {
    for (var c = 0; c < T.columns; ++c) {
      var k = r * T.columns + c;
      positions[3 * k] = (c + 0.5) * T.cellX;
      positions[3 * k + 1] = T.yOffset + (T.rows - r - 0.5) * T.cellY;
      positions[3 * k + 2] = heights[k];
      for (var ch = 0; ch < 3; ++ch) colours[3 * k + ch] = rgb[3 * k + ch] / 255;
    }
  }
  var index = [];
  for (var r2 = 0; r2 + 1 < T.rows; ++r2) {
    for (var c2 = 0; c2 + 1 < T.columns; ++c2) {
      var a = r2 * T.columns + c2, b = a + 1, d = a + T.columns, e = d + 1;
      index.push(a, d, b, b, d, e);
    }
  }
  var ground = new THREE.BufferGeometry();
  ground.setAttribute("position", new THREE.BufferAttribute(positions, 3));
  ground.setAttribute("color", new THREE.BufferAttribute(colours, 3));
  ground.setIndex(index);
  scene.add(new THREE.Mesh(ground, new THREE.MeshBasicMaterial({vertexColors: THREE.VertexColors,
                                                                  side: THREE.DoubleSide})));
  var sky = new THREE.HemisphereLight(0xffffff, 0x666666, 1.0);
  sky.position.set(0, 0, 1);  // z is up here
  scene.add(sky);
  var sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(-1, 1, 1.4);
  scene.add(sun);

  // The colour scale of the path: viridis, its stops from the C++ (io/palette.hpp).
  var stops = S.scale;
  function scale(u) {
    u = Math.max(0, Math.min(1, u)) * (stops.length - 1);
    var i = Math.min(stops.length - 2, Math.floor(u)), f = u - i;
    return stops[i].map(function (v, j) { return v + f * (stops[i + 1][j] - v); });
  }
  var P = S.poses, lift = 0.02 * Math.max(0.5, zMax - zMin);
  var lines = [];
  function line(points) {
    var n = points.length / 3;
    var g = new THREE.BufferGeometry();
    var p = new Float32Array(points.length);
    for (var i = 0; i < points.length; ++i) p[i] = points[i] + (i % 3 == 2 ? lift : 0);
    g.setAttribute("position", new THREE.BufferAttribute(p, 3));
    g.setAttribute("color", new THREE.BufferAttribute(new Float32Array(3 * n), 3));
    var l = new THREE.Line(g, new THREE.LineBasicMaterial({vertexColors: THREE.VertexColors}));
    scene.add(l);
    lines.push(l);
  }
  if (P.n > 0) {
    var body = [];
    for (var s = 0; s < P.n; ++s) body.push(P.x[s], P.y[s], P.z[s]);
    line(body);
    S.tracks.forEach(line);
  }
  var legend = document.getElementById("terramech-legend");
  function colourBy(q) {
    var Q = S.quantities[q];
    if (!Q) return;
    var lo = Math.min.apply(null, Q.values), hi = Math.max.apply(null, Q.values);
    lines.forEach(function (l) {
      var col = l.geometry.attributes.color;
      for (var s = 0; s < P.n; ++s) {
        var v = scale(hi > lo ? (Q.values[s] - lo) / (hi - lo) : 0.5);
        col.setXYZ(s, v[0], v[1], v[2]);
      }
      col.needsUpdate = true;
    });
    legend.textContent = Q.name + ": " + lo.toPrecision(4) + " " + Q.unit + " (dark) to " +
                         hi.toPrecision(4) + " " + Q.unit + " (yellow)";
  }
  var select = document.getElementById("terramech-quantity");
  if (select) {
    S.quantities.forEach(function (Q, q) {
      var o = document.createElement("option");
      o.value = String(q);
      o.textContent = Q.name + " [" + Q.unit + "]";
      select.appendChild(o);
    });
    select.addEventListener("change", function () { colourBy(Number(select.value)); render(); });
    colourBy(0);
  }

  // The rover: a body box and its wheels, in a group posed at each step.
  var rover = null;
  if (S.rover && P.n > 0) {
    var R = S.rover;
    rover = new THREE.Group();
    var box = new THREE.Mesh(new THREE.BoxGeometry(R.length, R.width, R.height),
                             new THREE.MeshLambertMaterial({color: 0xd0d0d8}));
    box.position.set(0, 0, R.clearance + R.height / 2);
    rover.add(box);
    var tyre = new THREE.MeshLambertMaterial({color: 0x303030});
    R.wheels.forEach(function (w) {
      var wheel = new THREE.Mesh(
          new THREE.CylinderGeometry(R.wheelRadius, R.wheelRadius, R.wheelWidth, 24), tyre);
      wheel.position.set(w[0], w[1], 0);  // the cylinder's axis is y: the axle
      rover.add(wheel);
    });
    rover.rotation.order = "ZYX";
    scene.add(rover);
  }
  var slider = document.getElementById("terramech-step");
  var clock = document.getElementById("terramech-time");
  function pose(k) {
    if (!rover) return;
    k = Math.max(0, Math.min(P.n - 1, Math.round(k)));
    rover.position.set(P.x[k], P.y[k], P.z[k]);
    // Pitch > 0 is nose up: a rotation about the body's y axis (left) by -pitch.
    rover.rotation.set(P.roll[k], -P.pitch[k], P.yaw[k]);
    if (slider) slider.value = String(k);
    if (clock) clock.textContent = "t = " + P.t[k].toFixed(1) + " s";
    render();
  }

  var span = Math.max(sizeX, sizeY);
  var camera = new THREE.PerspectiveCamera(45, width / height, span / 1000, span * 10);
  camera.up.set(0, 0, 1);
  camera.position.set(sizeX / 2 - 0.45 * span, sizeY / 2 - 0.95 * span, zMax + 0.7 * span);
  var controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.target.set(sizeX / 2, sizeY / 2, (zMin + zMax) / 2);
  controls.addEventListener("change", function () { render(); });
  controls.update();
  function render() { renderer.render(scene, camera); }

  var playing = null;
  var button = document.getElementById("terramech-play");
  if (slider) {
    slider.max = String(Math.max(0, P.n - 1));
    slider.addEventListener("input", function () { pose(Number(slider.value)); });
  }
  if (button) {
    button.addEventListener("click", function () {
      if (playing) {
        clearInterval(playing);
        playing = null;
        button.textContent = "play";
        return;
      }
      button.textContent = "pause";
      playing = setInterval(function () {
        var k = Number(slider.value) + Math.max(1, Math.round(P.n / 400));
        if (k >= P.n) k = 0;
        pose(k);
      }, 40);
    });
  }
  pose(0);
  render();
  // For the browser tests: what was drawn, and the rover's pose.
  var gl = renderer.getContext();
  var pixels = new Uint8Array(4 * width * height);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
  var drawn = 0;
  for (var p = 0; p < pixels.length; p += 4)
    if (pixels[p] != 255 || pixels[p + 1] != 255 || pixels[p + 2] != 255) ++drawn;
  section.setAttribute("data-rendered", String(drawn));
  window.terramechView = {
    poses: P.n,
    pose: pose,
    roverPosition: function () {
      return rover ? [rover.position.x, rover.position.y, rover.position.z] : null;
    }
  };
})();
)JS";

}  // namespace

std::string scene_view_html(const Scene& s) {
  std::string o = "<section id=\"terramech-view\" class=\"view3d\">\n<h2>3-D view</h2>\n";
  o += "<div id=\"terramech-canvas\" style=\"width:100%;max-width:1100px;height:560px;"
       "border:1px solid #ccc\"></div>\n<p class=\"controls\">";
  if (!s.poses.empty()) {
    o += "<button id=\"terramech-play\" type=\"button\">play</button> "
         "<input id=\"terramech-step\" type=\"range\" min=\"0\" max=\"0\" value=\"0\" "
         "style=\"width:50%\" aria-label=\"step\"> <span id=\"terramech-time\"></span>";
    if (!s.quantities.empty()) {
      o += " colour by <select id=\"terramech-quantity\" aria-label=\"colour by\"></select>";
    }
  }
  o += "</p>\n<p id=\"terramech-legend\" class=\"legend\"></p>\n";
  cat(o, "<p>", escape_html(s.caption), " Drag to orbit, right-drag to pan, scroll to zoom.</p>\n");
  // Each script in its own element: a syntax error in one cannot hide another's.
  o += "<script>\n";
  o += detail::three_js();
  o += "\n</script>\n<script>\n";
  o += detail::orbit_controls_js();
  o += "\n</script>\n<script>\nvar TERRAMECH_SCENE = ";
  o += scene_data(s);
  o += ";\n";
  o += kViewScript;
  o += "</script>\n</section>\n";
  return o;
}

}  // namespace terramech::io

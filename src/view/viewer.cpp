#include "view/viewer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

#include "io/output.hpp"
#include "params/units.hpp"

namespace cpgwalk {

namespace fs = std::filesystem;

namespace {

// the skeleton points the page draws (names of logcol::point)
std::vector<std::string> viewerPoints() {
  std::vector<std::string> pts = logcol::kTrunkPoints;
  for (const std::string s : {"l_", "r_"})
    for (const auto& n : logcol::kLegPoints) pts.push_back(s + n);
  return pts;
}

// a JSON array of column values at the chosen rows, `digits` after the point
std::string jsonArray(const std::vector<double>& x, const std::vector<size_t>& rows, int digits,
                      double scale = 1.0) {
  std::string out = "[";
  for (size_t i = 0; i < rows.size(); ++i) {
    const double v = x[rows[i]] * scale;
    out += (i ? "," : "") + (std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "null");
  }
  return out + "]";
}

std::string readAsset(const fs::path& file) {
  if (!fs::exists(file))
    throw OutputError(
        fmt::format("{}: missing: cpgwalk view needs Debian's libjs-three (make deps installs it)",
                    file.string()));
  return readTextFile(file);
}

// the page; @TITLE@, @THREE@, @ORBIT@ and @RUN@ are filled in by makeViewerHtml
const char* const kPage = R"html(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>cpgwalk view</title>
<style>
body { margin: 0; font: 13px 'DejaVu Sans', sans-serif; background: #fff; overflow: hidden; }
#view { position: absolute; left: 0; top: 0; }
#side { position: absolute; right: 0; top: 0; width: 360px; padding: 4px; box-sizing: border-box; }
#side canvas { display: block; margin-bottom: 6px; border: 1px solid #ddd; }
#bar { position: absolute; left: 0; bottom: 0; height: 56px; padding: 4px 8px; box-sizing: border-box; }
#bar input[type=range] { width: 420px; vertical-align: middle; }
#errors { display: none; color: #b00; white-space: pre-wrap; position: absolute; left: 8px; top: 8px; background: #fff; }
#info { color: #444; }
</style>
<script>
window.cpgErrors = [];
function reportError(msg) {
  window.cpgErrors.push(String(msg));
  document.title = 'ERROR: ' + window.cpgErrors[0];
  var e = document.getElementById('errors');
  if (e) { e.textContent = window.cpgErrors.join('\n'); e.style.display = 'block'; }
}
window.addEventListener('error', function (ev) {
  reportError(ev.message + ' (' + (ev.filename || 'page') + ':' + (ev.lineno || 0) + ')');
});
</script>
</head><body>
<div id="view"></div>
<div id="side">
<div id="info"></div>
<canvas id="plot0" width="350" height="150"></canvas>
<canvas id="plot1" width="350" height="150"></canvas>
<canvas id="plot2" width="350" height="150"></canvas>
<div id="legend">left leg <b style="color:#0072B2">blue</b>, right leg <b style="color:#D55E00">orange</b>;
loaded contact points <b style="color:#CC0000">red</b>; normal ground force <b style="color:#009E73">green</b> arrows (1 cm per 2.5 N).
Drag to orbit, wheel to zoom, right-drag to pan.</div>
</div>
<div id="bar">
<button id="play">pause</button>
<input id="slider" type="range" min="0" value="0" step="1">
<span id="time">t = 0.000 s</span>
speed <select id="speed"><option>0.1</option><option>0.25</option><option>0.5</option><option selected>1</option><option>2</option><option>4</option></select>
<label><input id="follow" type="checkbox" checked> follow</label>
</div>
<pre id="errors"></pre>
<script>@THREE@</script>
<script>@ORBIT@</script>
<script>var RUN = @RUN@;</script>
<script>
(function () {
  var N = RUN.t.length;
  var SIDE_W = 360, BAR_H = 56;
  var LEFT = 0x0072B2, RIGHT = 0xD55E00, TRUNK = 0x444444, CONTACT = 0xCC0000, FORCE = 0x009E73;
  document.getElementById('info').textContent = RUN.title;

  // sim (x forward, y left, z up) -> three.js (y up): (x, z, -y)
  function P(name, k) {
    var a = RUN.pts[name];
    return new THREE.Vector3(a[3 * k], a[3 * k + 2], -a[3 * k + 1]);
  }

  var renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  document.getElementById('view').appendChild(renderer.domElement);
  var scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf2f4f7);
  var camera = new THREE.PerspectiveCamera(40, 1, 0.01, 100);
  var controls = new THREE.OrbitControls(camera, renderer.domElement);
  scene.add(new THREE.AmbientLight(0xffffff, 0.8));

  // the ground: a plane and a 10 cm grid over the walked distance
  var xs = RUN.pts['trunk_bottom'], xmin = 0, xmax = 0;
  for (var k = 0; k < N; ++k) if (xs[3 * k] !== null) { xmin = Math.min(xmin, xs[3 * k]); xmax = Math.max(xmax, xs[3 * k]); }
  var size = Math.ceil(Math.max(2, xmax - xmin + 1.5));
  var grid = new THREE.GridHelper(size, size * 10, 0x888888, 0xc8c8c8);
  grid.position.set(0.5 * (xmin + xmax), 0, 0);
  scene.add(grid);
  var plane = new THREE.Mesh(new THREE.PlaneGeometry(size, size),
                             new THREE.MeshBasicMaterial({ color: 0xe6e6dc }));
  plane.rotation.x = -Math.PI / 2;
  plane.position.set(0.5 * (xmin + xmax), -0.002, 0);
  scene.add(plane);

  // links as cylinders between two points, joints as spheres
  var UP = new THREE.Vector3(0, 1, 0);
  function link(color, r) {
    var m = new THREE.Mesh(new THREE.CylinderGeometry(r, r, 1, 10),
                           new THREE.MeshBasicMaterial({ color: color }));
    scene.add(m);
    return m;
  }
  function place(m, a, b) {
    var d = new THREE.Vector3().subVectors(b, a), len = d.length();
    m.position.copy(a).addScaledVector(d, 0.5);
    m.scale.set(1, Math.max(len, 1e-6), 1);
    if (len > 1e-9) m.quaternion.setFromUnitVectors(UP, d.divideScalar(len));
  }
  function ball(color, r) {
    var m = new THREE.Mesh(new THREE.SphereGeometry(r, 12, 8),
                           new THREE.MeshBasicMaterial({ color: color }));
    scene.add(m);
    return m;
  }
  var chains = [];
  chains.push({ m: link(TRUNK, 0.008), a: 'trunk_top', b: 'trunk_bottom' });
  var legs = [['l_', LEFT], ['r_', RIGHT]];
  var contacts = [], arrows = [];
  legs.forEach(function (leg) {
    var s = leg[0], c = leg[1];
    [['trunk_bottom', s + 'hip'], [s + 'hip', s + 'knee'], [s + 'knee', s + 'ankle'],
     [s + 'ankle', s + 'heel'], [s + 'heel', s + 'toe'], [s + 'toe', s + 'ankle']].forEach(function (ab) {
      chains.push({ m: link(c, 0.006), a: ab[0], b: ab[1] });
    });
    contacts.push({ heel: ball(CONTACT, 0.007), toe: ball(CONTACT, 0.007), side: s });
    var arrow = new THREE.ArrowHelper(UP, new THREE.Vector3(), 0.1, FORCE, 0.02, 0.012);
    scene.add(arrow);
    arrows.push(arrow);
  });
  var joints = ['l_hip', 'l_knee', 'l_ankle', 'r_hip', 'r_knee', 'r_ankle', 'trunk_bottom'].map(function (n) {
    return { m: ball(0x222222, 0.008), n: n };
  });

  // the small plots: series drawn once, a cursor at the current time
  var plots = [
    { id: 'plot0', title: 'hip angles [deg]', series: [['hip_l', '#0072B2', 'left'], ['hip_r', '#D55E00', 'right']] },
    { id: 'plot1', title: 'NO outputs theta_hat [-]', series: [['th_lh', '#0072B2', 'lh'], ['th_rh', '#D55E00', 'rh'], ['th_lk', '#56B4E9', 'lk'], ['th_rk', '#E69F00', 'rk']] },
    { id: 'plot2', title: 'normal ground forces [N]', series: [['fn_l', '#0072B2', 'left'], ['fn_r', '#D55E00', 'right']] }
  ];
  var T0 = RUN.t[0], T1 = RUN.t[N - 1];
  plots.forEach(function (p) {
    var cv = document.getElementById(p.id), g = cv.getContext('2d');
    var lo = Infinity, hi = -Infinity;
    p.series.forEach(function (s) { RUN[s[0]].forEach(function (v) { if (v !== null) { lo = Math.min(lo, v); hi = Math.max(hi, v); } }); });
    if (!(hi > lo)) { lo -= 1; hi += 1; }
    var L = 36, R = 6, TOP = 18, B = 18, W = cv.width - L - R, H = cv.height - TOP - B;
    p.x = function (t) { return L + W * (t - T0) / Math.max(T1 - T0, 1e-9); };
    p.y = function (v) { return TOP + H * (hi - v) / (hi - lo); };
    g.fillStyle = '#fff'; g.fillRect(0, 0, cv.width, cv.height);
    g.strokeStyle = '#bbb'; g.strokeRect(L, TOP, W, H);
    g.fillStyle = '#333'; g.font = '11px sans-serif';
    g.fillText(p.title, L, 12);
    g.fillText(hi.toPrecision(3), 2, TOP + 8); g.fillText(lo.toPrecision(3), 2, TOP + H);
    g.fillText(T0.toFixed(1) + ' s', L, cv.height - 4); g.fillText(T1.toFixed(1) + ' s', L + W - 30, cv.height - 4);
    p.series.forEach(function (s, i) {
      var a = RUN[s[0]];
      g.strokeStyle = s[1]; g.lineWidth = 1; g.beginPath();
      // a value that is not finite (null) leaves a gap
      for (var k = 0, pen = false; k < N; ++k) {
        if (a[k] === null) { pen = false; continue; }
        var X = p.x(RUN.t[k]), Y = p.y(a[k]);
        if (pen) g.lineTo(X, Y); else g.moveTo(X, Y);
        pen = true;
      }
      g.stroke();
      g.fillStyle = s[1]; g.fillText(s[2], L + W - 30 * (p.series.length - i), 12);
    });
    p.background = g.getImageData(0, 0, cv.width, cv.height);
    p.g = g; p.top = TOP; p.h = H;
  });

  var state = { t: T0, playing: true, speed: 1, follow: true, lastX: null, wall: null };
  var hash = /t=([0-9.eE+-]+)/.exec(location.hash);
  if (hash) { state.t = Math.min(Math.max(parseFloat(hash[1]), T0), T1); state.playing = false; }
  var slider = document.getElementById('slider'), play = document.getElementById('play');
  slider.max = String(N - 1);
  play.textContent = state.playing ? 'pause' : 'play';
  play.onclick = function () { state.playing = !state.playing; play.textContent = state.playing ? 'pause' : 'play'; };
  slider.oninput = function () { state.t = RUN.t[parseInt(slider.value, 10)]; draw(); };
  document.getElementById('speed').onchange = function (ev) { state.speed = parseFloat(ev.target.value); };
  document.getElementById('follow').onchange = function (ev) { state.follow = ev.target.checked; };

  function frameAt(t) {
    var lo = 0, hi = N - 1;
    while (lo < hi) { var mid = (lo + hi) >> 1; if (RUN.t[mid] < t - 1e-9) lo = mid + 1; else hi = mid; }
    return lo;
  }

  function resize() {
    var w = Math.max(200, window.innerWidth - SIDE_W), h = Math.max(200, window.innerHeight - BAR_H);
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }
  window.addEventListener('resize', function () { resize(); draw(); });

  // a frame with a point that is not finite (null in RUN) is a gap: the robot is hidden
  var names = Object.keys(RUN.pts);
  function isFiniteFrame(k) {
    return names.every(function (n) { var a = RUN.pts[n]; return a[3 * k] !== null && a[3 * k + 1] !== null && a[3 * k + 2] !== null; });
  }
  var meshes = [];
  chains.forEach(function (c) { meshes.push(c.m); });
  joints.forEach(function (j) { meshes.push(j.m); });

  function draw() {
    var k = frameAt(state.t);
    if (!isFiniteFrame(k)) {
      meshes.concat(arrows).forEach(function (m) { m.visible = false; });
      contacts.forEach(function (c) { c.heel.visible = c.toe.visible = false; });
      renderer.render(scene, camera);
      slider.value = String(k);
      document.getElementById('time').textContent = 't = ' + RUN.t[k].toFixed(3) + ' s: no finite state (a gap in the log)';
      return;
    }
    meshes.forEach(function (m) { m.visible = true; });
    chains.forEach(function (c) { place(c.m, P(c.a, k), P(c.b, k)); });
    joints.forEach(function (j) { j.m.position.copy(P(j.n, k)); });
    contacts.forEach(function (c, i) {
      var fn = RUN[i ? 'fn_r' : 'fn_l'][k], loaded = fn > RUN.contact_force;
      var heel = P(c.side + 'heel', k), toe = P(c.side + 'toe', k);
      c.heel.position.copy(heel); c.toe.position.copy(toe);
      c.heel.visible = loaded && heel.y < 0.01;
      c.toe.visible = loaded && toe.y < 0.01;
      var a = arrows[i];
      a.visible = loaded;
      if (loaded) {
        // beside the sole (3 cm outwards), so that the leg does not hide it
        a.position.set(0.5 * (heel.x + toe.x), 0, 0.5 * (heel.z + toe.z) + (i ? 0.03 : -0.03));
        a.setLength(Math.max(fn * 0.004, 0.025), 0.02, 0.012);
      }
    });
    var x = P('trunk_bottom', k).x;
    if (state.follow && state.lastX !== null) {
      camera.position.x += x - state.lastX;
      controls.target.x += x - state.lastX;
    }
    state.lastX = x;
    controls.update();
    renderer.render(scene, camera);
    slider.value = String(k);
    document.getElementById('time').textContent = 't = ' + RUN.t[k].toFixed(3) + ' s, x = ' + x.toFixed(3) + ' m';
    plots.forEach(function (p) {
      p.g.putImageData(p.background, 0, 0);
      p.g.strokeStyle = '#c00'; p.g.lineWidth = 1.5; p.g.beginPath();
      p.g.moveTo(p.x(RUN.t[k]), p.top); p.g.lineTo(p.x(RUN.t[k]), p.top + p.h); p.g.stroke();
    });
    if (window.cpgErrors.length === 0) document.title = 'cpgwalk view ok t=' + RUN.t[k].toFixed(3);
  }

  function loop(now) {
    if (state.playing && state.wall !== null) {
      state.t += state.speed * (now - state.wall) / 1000;
      if (state.t > T1) state.t = T0;
      draw();
    }
    state.wall = now;
    requestAnimationFrame(loop);
  }

  var x0 = isFiniteFrame(frameAt(state.t)) ? P('trunk_bottom', frameAt(state.t)).x : 0;
  camera.position.set(x0 + 0.35, 0.32, 0.75);
  controls.target.set(x0, 0.13, 0);
  resize();
  draw();
  requestAnimationFrame(loop);
})();
</script>
</body></html>
)html";

}  // namespace

std::string makeScriptSafe(std::string s) {
  for (size_t at = 0; (at = s.find("</", at)) != std::string::npos; at += 3)
    s.replace(at, 2, "<\\/");
  return s;
}

std::string makeJsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

void replacePlaceholder(std::string& page, const std::string& key, const std::string& value) {
  const size_t at = page.find(key);
  page.replace(at, key.size(), value);
}

fs::path getThreeJsDir() {
  const char* env = std::getenv("CPGWALK_THREE_DIR");
  return env && *env ? fs::path(env) : fs::path("/usr/share/javascript/three");
}

std::string makeViewerHtml(const RunLog& log, const ViewerOptions& o) {
  if (!log.isWalk())
    throw OutputError(fmt::format("{}: not a walk log (cpgwalk walk --out): nothing to view",
                                  log.path().string()));
  const auto pts = viewerPoints();
  std::vector<std::string> need = {logcol::q("l_hip_pitch"), logcol::q("r_hip_pitch"),
                                   logcol::normalForce("l"), logcol::normalForce("r")};
  for (const char* n : kOscNames) need.push_back(logcol::thetaHat(n));
  for (const auto& p : pts)
    for (char a : {'x', 'y', 'z'}) need.push_back(logcol::point(p, a));
  log.require(need);
  const fs::path dir = getThreeJsDir();
  const std::string three = readAsset(dir / "three.min.js");
  const std::string orbit = readAsset(dir / "examples/js/controls/OrbitControls.js");

  // the embedded frames: every frame_dt of the log
  const auto& t = log.time();
  std::vector<size_t> rows;
  for (double tf = t.front(); tf <= t.back() + 1e-9; tf += o.frame_dt) {
    const size_t k = log.rowAt(tf);
    if (rows.empty() || k != rows.back()) rows.push_back(k);
  }
  std::string run = "{\"title\":" + makeJsonString(o.title) +
                    fmt::format(",\"contact_force\":{}", formatNumber(o.contact_force)) +
                    ",\"t\":" + jsonArray(t, rows, 4) + ",\"pts\":{";
  for (size_t i = 0; i < pts.size(); ++i) {
    const auto &x = log.col(logcol::point(pts[i], 'x')), &y = log.col(logcol::point(pts[i], 'y')),
               &z = log.col(logcol::point(pts[i], 'z'));
    run += (i ? ",\"" : "\"") + pts[i] + "\":[";
    for (size_t r = 0; r < rows.size(); ++r)
      for (const auto* c : {&x, &y, &z})  // JSON has no NaN: a value that is not finite is null
        run += (r || c != &x ? "," : "") +
               (std::isfinite((*c)[rows[r]]) ? fmt::format("{:.4f}", (*c)[rows[r]]) : "null");
    run += "]";
  }
  const double deg = kDegPerRad;
  run += "},\"hip_l\":" + jsonArray(log.col(logcol::q("l_hip_pitch")), rows, 2, deg) +
         ",\"hip_r\":" + jsonArray(log.col(logcol::q("r_hip_pitch")), rows, 2, deg) +
         ",\"fn_l\":" + jsonArray(log.col(logcol::normalForce("l")), rows, 2) +
         ",\"fn_r\":" + jsonArray(log.col(logcol::normalForce("r")), rows, 2);
  for (const char* n : kOscNames)
    run += fmt::format(",\"th_{}\":", n) + jsonArray(log.col(logcol::thetaHat(n)), rows, 3);
  run += "}";

  std::string page = kPage;
  replacePlaceholder(page, "@THREE@", makeScriptSafe(three));
  replacePlaceholder(page, "@ORBIT@", makeScriptSafe(orbit));
  replacePlaceholder(page, "@RUN@", makeScriptSafe(run));
  return page;
}

}  // namespace cpgwalk

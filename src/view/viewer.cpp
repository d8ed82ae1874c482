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

// text safe in HTML, as an element's text or an attribute's value
std::string htmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

std::string readAsset(const fs::path& file) {
  if (!fs::exists(file))
    throw OutputError(
        fmt::format("{}: missing: cpgwalk view needs Debian's libjs-three (make deps installs it)",
                    file.string()));
  return readTextFile(file);
}

// the page; @TITLE@, @KIND@, @HEADLINE@, @DETAIL@, @THREE@, @ORBIT@ and @RUN@ are filled in by
// makeViewerHtml
const char* const kPage = R"html(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>@TITLE@</title>
<style>
body { margin: 0; font: 13px 'DejaVu Sans', sans-serif; background: #fff; overflow: hidden; }
#view { position: absolute; left: 0; top: 0; }
#view canvas { display: block; }
#banner { position: absolute; left: 8px; top: 8px; max-width: 640px; padding: 4px 8px; background: rgba(255,255,255,0.85); border-left: 6px solid #888; }
#banner.walks { border-color: #009E73; } #banner.completed { border-color: #E69F00; }
#banner.fell, #banner.diverged { border-color: #CC0000; }
#headline { font-size: 18px; font-weight: bold; }
#detail { font-size: 11px; color: #444; }
#side { position: absolute; right: 0; top: 0; width: 360px; padding: 4px; box-sizing: border-box; }
#side canvas { display: block; margin-bottom: 4px; border: 1px solid #ddd; }
#bar { position: absolute; left: 0; bottom: 0; height: 56px; padding: 4px 8px; box-sizing: border-box; }
#bar input[type=range] { width: 360px; vertical-align: middle; }
#keys { color: #555; font-size: 11px; }
#errors { display: none; color: #b00; white-space: pre-wrap; position: absolute; left: 8px; top: 90px; background: #fff; }
#info { color: #444; font-size: 11px; }
</style>
@ERRORS@
</head><body>
<div id="view"></div>
<div id="banner" class="@KIND@"><div id="headline">@HEADLINE@</div><div id="detail">@DETAIL@</div></div>
<div id="side">
<div id="info"></div>
<canvas id="plot0" width="350" height="140"></canvas>
<canvas id="plot1" width="350" height="140"></canvas>
<canvas id="plot2" width="350" height="140"></canvas>
<div id="legend">left leg <b style="color:#0072B2">blue</b>, right leg <b style="color:#D55E00">orange</b>;
loaded contact points <b style="color:#CC0000">red</b>; normal ground force <b style="color:#009E73">green</b> arrows (1 cm per 2.5 N);
ground marks <b style="color:#8C6D46">every 10 cm</b>, numbered every metre.
<span id="howto"></span></div>
</div>
<div id="bar">
<button id="play">pause</button>
<input id="slider" type="range" min="0" value="0" step="1">
<span id="time">t = 0.000 s</span>
speed <select id="speed"><option>0.1</option><option>0.25</option><option>0.5</option><option selected>1</option><option>2</option><option>4</option></select>
<label><input id="follow" type="checkbox" checked> follow</label>
<div id="keys">keys: space play/pause, &larr; / &rarr; one frame back / forward (pauses), + / &minus; speed</div>
</div>
<pre id="errors"></pre>
<script>@THREE@</script>
<script>@ORBIT@</script>
<script>var RUN = @RUN@;</script>
<script>
(function () {
  var N = RUN.t.length;
  var SIDE_W = 360, BAR_H = 56;
  var LEFT = '#0072B2', RIGHT = '#D55E00', TRUNK = '#444444', CONTACT = '#CC0000', FORCE = '#009E73';
  var GROUND = '#E6E6DC', MARK = '#8C6D46', BACKGROUND = '#F2F4F7';
  var FORCE_SCALE = 0.004;  // [m/N]: 1 cm per 2.5 N
  var WINDOW = 5;           // the plots' time window [s]
  var body = document.body;
  document.getElementById('info').textContent = RUN.title;

  function pt(name, k) {  // sim frame: x forward, y left, z up
    var a = RUN.pts[name];
    return { x: a[3 * k], y: a[3 * k + 1], z: a[3 * k + 2] };
  }
  // a frame with a point that is not finite (null in RUN) is a gap: the robot is hidden
  var names = Object.keys(RUN.pts);
  function isFiniteFrame(k) {
    return names.every(function (n) { var a = RUN.pts[n]; return a[3 * k] !== null && a[3 * k + 1] !== null && a[3 * k + 2] !== null; });
  }
  function frameAt(t) {
    var lo = 0, hi = N - 1;
    while (lo < hi) { var mid = (lo + hi) >> 1; if (RUN.t[mid] < t - 1e-9) lo = mid + 1; else hi = mid; }
    return lo;
  }
  // the walked range of x and the highest point, over the finite frames
  var xmin = Infinity, xmax = -Infinity, zmax = 0.3;
  for (var k = 0; k < N; ++k) {
    if (!isFiniteFrame(k)) continue;
    var b = pt('trunk_bottom', k), top = pt('trunk_top', k);
    xmin = Math.min(xmin, b.x); xmax = Math.max(xmax, b.x); zmax = Math.max(zmax, top.z);
  }
  if (!(xmax >= xmin)) { xmin = 0; xmax = 0; }
  var GX0 = Math.floor(xmin - 1.5), GX1 = Math.ceil(xmax + 1.5);  // the ground [m]
  var legs = [['l_', LEFT], ['r_', RIGHT]];
  var LINKS = [['hip', 'knee'], ['knee', 'ankle'], ['ankle', 'heel'], ['heel', 'toe'], ['toe', 'ankle']];
  function loadedPoints(i, k) {  // the loaded contact points of leg i at frame k, and its force
    var fn = RUN[i ? 'fn_r' : 'fn_l'][k], s = legs[i][0], out = [];
    if (!(fn > RUN.contact_force)) return { fn: 0, pts: out };
    [s + 'heel', s + 'toe'].forEach(function (n) { var p = pt(n, k); if (p.z < 0.01) out.push(p); });
    return { fn: fn, pts: out };
  }

  // ---- the 3D view (three.js, WebGL) or the 2D fallback (canvas), each with draw(k, follow)
  function hasWebGl() {
    if (/(^|[#&])view=2d/.test(location.hash)) return false;
    try {
      var c = document.createElement('canvas');
      var gl = window.WebGLRenderingContext && (c.getContext('webgl') || c.getContext('experimental-webgl'));
      var lose = gl && gl.getExtension('WEBGL_lose_context');
      if (lose) lose.loseContext();  // the probe's context is not kept
      return !!gl;
    } catch (e) { return false; }
  }

  function makeView3d() {
    var renderer;
    try {
      renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    } catch (e) { return null; }
    renderer.setPixelRatio(1);
    document.getElementById('view').appendChild(renderer.domElement);
    var scene = new THREE.Scene();
    scene.background = new THREE.Color(BACKGROUND);
    var camera = new THREE.PerspectiveCamera(40, 1, 0.05, 100);
    var controls = new THREE.OrbitControls(camera, renderer.domElement);
    // sim (x forward, y left, z up) -> three.js (y up): (x, z, -y)
    function P(name, k) { var p = pt(name, k); return new THREE.Vector3(p.x, p.z, -p.y); }

    // the ground: a strip along the whole walk with marks across it every 10 cm (wider every
    // 50 cm and 1 m) and the metres numbered; the marks are quads, not lines, so that they
    // stay visible at any distance and length of walk
    var HALF = 0.5;
    var plane = new THREE.Mesh(new THREE.PlaneGeometry(GX1 - GX0, 2 * HALF),
                               new THREE.MeshBasicMaterial({ color: GROUND, polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 }));
    plane.rotation.x = -Math.PI / 2;
    plane.position.set(0.5 * (GX0 + GX1), 0, 0);
    scene.add(plane);
    var quads = [];
    for (var i = 10 * GX0; i <= 10 * GX1; ++i) {
      var x = i / 10, w = i % 10 === 0 ? 0.01 : i % 5 === 0 ? 0.005 : 0.0025, a = x - w / 2, c = x + w / 2;
      quads.push(a, 0, -HALF, c, 0, -HALF, c, 0, HALF, a, 0, -HALF, c, 0, HALF, a, 0, HALF);
    }
    var geo = new THREE.BufferGeometry();
    (geo.setAttribute || geo.addAttribute).call(geo, 'position', new THREE.Float32BufferAttribute(quads, 3));
    scene.add(new THREE.Mesh(geo, new THREE.MeshBasicMaterial({ color: MARK, side: THREE.DoubleSide })));
    var every = Math.max(1, Math.ceil((GX1 - GX0) / 200));
    for (var m = GX0; m <= GX1; ++m) {
      if (m % every) continue;
      var cv = document.createElement('canvas'); cv.width = 128; cv.height = 64;
      var g = cv.getContext('2d');
      g.font = 'bold 40px sans-serif'; g.fillStyle = MARK; g.textAlign = 'center'; g.textBaseline = 'middle';
      g.fillText(m + ' m', 64, 32);
      var s = new THREE.Sprite(new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(cv), transparent: true }));
      s.scale.set(0.07, 0.035, 1);
      s.position.set(m + 0.05, 0.015, 0.12);  // on the right of the walk
      scene.add(s);
    }

    // links as cylinders between two points, joints as spheres
    var UP = new THREE.Vector3(0, 1, 0);
    function mesh(geometry, color) {
      var o = new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({ color: color }));
      scene.add(o);
      return o;
    }
    function link(color, r) { return mesh(new THREE.CylinderGeometry(r, r, 1, 10), color); }
    function ball(color, r) { return mesh(new THREE.SphereGeometry(r, 12, 8), color); }
    function place(o, a, b) {
      var d = new THREE.Vector3().subVectors(b, a), len = d.length();
      o.position.copy(a).addScaledVector(d, 0.5);
      o.scale.set(1, Math.max(len, 1e-6), 1);
      if (len > 1e-9) o.quaternion.setFromUnitVectors(UP, d.divideScalar(len));
    }
    var chains = [{ m: link(TRUNK, 0.008), a: 'trunk_top', b: 'trunk_bottom' }];
    var contacts = [], arrows = [];
    legs.forEach(function (leg) {
      var s = leg[0];
      chains.push({ m: link(leg[1], 0.006), a: 'trunk_bottom', b: s + 'hip' });
      LINKS.forEach(function (ab) { chains.push({ m: link(leg[1], 0.006), a: s + ab[0], b: s + ab[1] }); });
      contacts.push([ball(CONTACT, 0.007), ball(CONTACT, 0.007)]);
      var arrow = new THREE.ArrowHelper(UP, new THREE.Vector3(), 0.1, FORCE, 0.02, 0.012);
      scene.add(arrow);
      arrows.push(arrow);
    });
    var joints = ['l_hip', 'l_knee', 'l_ankle', 'r_hip', 'r_knee', 'r_ankle', 'trunk_bottom'].map(function (n) {
      return { m: ball('#222222', 0.008), n: n };
    });
    var robot = chains.map(function (c) { return c.m; }).concat(joints.map(function (j) { return j.m; }));
    var lastX = null;

    function resize(w, h) {
      renderer.setSize(w, h);
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
    }
    function draw(k, follow) {
      var ok = isFiniteFrame(k);
      robot.forEach(function (o) { o.visible = ok; });
      arrows.forEach(function (a) { a.visible = false; });
      contacts.forEach(function (c) { c[0].visible = c[1].visible = false; });
      if (ok) {
        chains.forEach(function (c) { place(c.m, P(c.a, k), P(c.b, k)); });
        joints.forEach(function (j) { j.m.position.copy(P(j.n, k)); });
        legs.forEach(function (leg, i) {
          var l = loadedPoints(i, k);
          l.pts.forEach(function (p, j) { contacts[i][j].position.set(p.x, p.z, -p.y); contacts[i][j].visible = true; });
          if (l.fn > 0) {
            // beside the sole (3 cm outwards), so that the leg does not hide it
            var heel = P(leg[0] + 'heel', k), toe = P(leg[0] + 'toe', k), a = arrows[i];
            a.visible = true;
            a.position.set(0.5 * (heel.x + toe.x), 0, 0.5 * (heel.z + toe.z) + (i ? 0.03 : -0.03));
            a.setLength(Math.max(l.fn * FORCE_SCALE, 0.025), 0.02, 0.012);
          }
        });
        var x = P('trunk_bottom', k).x;
        if (follow && lastX !== null) {
          camera.position.x += x - lastX;
          controls.target.x += x - lastX;
        }
        lastX = x;
      }
      controls.update();
      renderer.render(scene, camera);
    }
    var k0 = frameAt(state.t), x0 = isFiniteFrame(k0) ? pt('trunk_bottom', k0).x : 0;
    camera.position.set(x0 + 0.35, 0.32, 0.75);
    controls.target.set(x0, 0.13, 0);
    return { name: 'webgl', resize: resize, draw: draw };
  }

  function makeView2d() {
    var cv = document.createElement('canvas');
    document.getElementById('view').appendChild(cv);
    var g = cv.getContext('2d');
    var viewX = null, viewY = 0, W = 0, H = 0;
    function resize(w, h) { cv.width = W = w; cv.height = H = h; }
    // the scale [px/m] and the panels: the side view (x-z) above, the top view (x-y) below
    function layout() {
      var sideH = Math.round(0.62 * H), s = Math.min(0.75 * sideH / (zmax + 0.05), W / 0.9);
      return { s: s, sideTop: 0, sideH: sideH, groundY: sideH - 0.12 * sideH, topTop: sideH, topH: H - sideH };
    }
    function sx(x, L) { return W / 2 + (x - viewX) * L.s; }
    function line(a, b, color, width) {
      g.strokeStyle = color; g.lineWidth = width; g.lineCap = 'round';
      g.beginPath(); g.moveTo(a[0], a[1]); g.lineTo(b[0], b[1]); g.stroke();
    }
    function dot(p, color, r) { g.fillStyle = color; g.beginPath(); g.arc(p[0], p[1], r, 0, 2 * Math.PI); g.fill(); }
    // the ground marks every 10 cm (longer or wider every 50 cm and 1 m) from y0 to y1 [px],
    // the metres numbered at labelY
    function marks(L, y0, y1, labelY, across) {
      var x0 = Math.floor(10 * (viewX - W / 2 / L.s)), x1 = Math.ceil(10 * (viewX + W / 2 / L.s));
      g.fillStyle = MARK; g.font = '12px sans-serif'; g.textAlign = 'left';
      for (var i = Math.max(x0, 10 * GX0); i <= Math.min(x1, 10 * GX1); ++i) {
        var X = Math.round(sx(i / 10, L)), major = i % 10 === 0, half = i % 5 === 0;
        var len = across || major ? y1 - y0 : half ? 0.7 * (y1 - y0) : 0.45 * (y1 - y0);
        g.fillRect(X - 1, y0, major ? 4 : half ? 3 : 2, len);
        if (major) g.fillText(i / 10 + ' m', X + 5, labelY);
      }
    }
    function draw(k, follow) {
      var L = layout(), ok = isFiniteFrame(k);
      if (ok && (follow || viewX === null)) { viewX = pt('trunk_bottom', k).x; viewY = pt('trunk_bottom', k).y; }
      if (viewX === null) viewX = 0;
      g.fillStyle = BACKGROUND; g.fillRect(0, 0, W, H);
      // side view: the ground below z = 0, its line and marks
      var gy = L.groundY;
      function S(p) { return [sx(p.x, L), gy - p.z * L.s]; }
      var gl = sx(GX0, L), gr = sx(GX1, L);
      g.fillStyle = GROUND; g.fillRect(gl, gy, gr - gl, L.sideH - gy);
      line([gl, gy], [gr, gy], MARK, 2);
      marks(L, gy, gy + 16, gy + 16, false);
      // top view: the ground, the robot's y (when following) in the middle, the line y = 0
      // (the start's) dashed
      var ty = L.topTop + L.topH / 2;
      function T(p) { return [sx(p.x, L), ty - (p.y - viewY) * L.s]; }
      g.fillStyle = GROUND; g.fillRect(gl, L.topTop, gr - gl, L.topH);
      marks(L, L.topTop, H, L.topTop + 32, true);
      g.setLineDash([6, 6]); line([gl, ty + viewY * L.s], [gr, ty + viewY * L.s], MARK, 1); g.setLineDash([]);
      line([0, L.topTop], [W, L.topTop], '#BBBBBB', 1);
      g.fillStyle = '#333'; g.font = '12px sans-serif'; g.textAlign = 'left';
      g.fillText('side view (x forward, z up)', 8, L.sideH - 8);
      g.fillText('top view (x forward, y left)', 8, L.topTop + 16);
      g.textAlign = 'right'; g.fillText('2D view: WebGL is not available in this browser', W - 8, L.sideH - 8);
      if (!ok) return;
      [S, T].forEach(function (F) {
        line(F(pt('trunk_top', k)), F(pt('trunk_bottom', k)), TRUNK, 5);
        legs.forEach(function (leg, i) {
          var s = leg[0];
          line(F(pt('trunk_bottom', k)), F(pt(s + 'hip', k)), leg[1], 4);
          LINKS.forEach(function (ab) { line(F(pt(s + ab[0], k)), F(pt(s + ab[1], k)), leg[1], 4); });
          ['hip', 'knee', 'ankle'].forEach(function (n) { dot(F(pt(s + n, k)), '#222222', 3); });
          var l = loadedPoints(i, k);
          l.pts.forEach(function (p) { dot(F(p), CONTACT, 4); });
          if (F === S && l.fn > 0) {  // the normal force, an arrow up from the sole
            var h = pt(s + 'heel', k), t = pt(s + 'toe', k), X = sx(0.5 * (h.x + t.x), L) + (i ? 4 : -4);
            var len = Math.max(l.fn * FORCE_SCALE, 0.025) * L.s;
            line([X, gy], [X, gy - len], FORCE, 3);
            line([X, gy - len], [X - 5, gy - len + 8], FORCE, 3);
            line([X, gy - len], [X + 5, gy - len + 8], FORCE, 3);
          }
        });
      });
    }
    return { name: '2d', resize: resize, draw: draw };
  }

  // ---- the plots: a window of WINDOW s around the current time, a cursor at it
  var plots = [
    { id: 'plot0', title: 'hip angles', unit: 'deg', series: [['hip_l', LEFT, 'left'], ['hip_r', RIGHT, 'right']] },
    { id: 'plot1', title: 'NO outputs theta_hat', unit: '', series: [['th_lh', LEFT, 'lh'], ['th_rh', RIGHT, 'rh'], ['th_lk', '#56B4E9', 'lk'], ['th_rk', '#E69F00', 'rk']] },
    { id: 'plot2', title: 'normal ground forces', unit: 'N', series: [['fn_l', LEFT, 'left'], ['fn_r', RIGHT, 'right']] }
  ];
  var T0 = RUN.t[0], T1 = RUN.t[N - 1];
  function niceStep(range, n) {
    var raw = range / n, p = Math.pow(10, Math.floor(Math.log10(raw))), f = raw / p;
    return p * (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10);
  }
  plots.forEach(function (p) {
    var lo = Infinity, hi = -Infinity;
    p.series.forEach(function (s) { RUN[s[0]].forEach(function (v) { if (v !== null) { lo = Math.min(lo, v); hi = Math.max(hi, v); } }); });
    if (!(hi > lo)) { lo = (isFinite(lo) ? lo : 0) - 1; hi = lo + 2; }
    p.step = niceStep(hi - lo, 4);
    p.lo = Math.floor(lo / p.step) * p.step; p.hi = Math.ceil(hi / p.step) * p.step;
    p.cv = document.getElementById(p.id); p.g = p.cv.getContext('2d');
  });
  function drawPlot(p, t) {
    var cv = p.cv, g = p.g, L = 52, R = 8, TOP = 18, B = 26, W = cv.width - L - R, H = cv.height - TOP - B;
    var a = T0, b = T1;
    if (T1 - T0 > WINDOW) { a = Math.min(Math.max(t - 0.8 * WINDOW, T0), T1 - WINDOW); b = a + WINDOW; }
    function X(s) { return L + W * (s - a) / Math.max(b - a, 1e-9); }
    function Y(v) { return TOP + H * (p.hi - v) / (p.hi - p.lo); }
    g.fillStyle = '#fff'; g.fillRect(0, 0, cv.width, cv.height);
    g.font = '10px sans-serif'; g.lineWidth = 1;
    g.strokeStyle = '#eee'; g.fillStyle = '#333'; g.textAlign = 'right';
    for (var v = p.lo; v <= p.hi + 1e-9 * p.step; v += p.step) {  // y ticks with the unit
      var yv = Math.round(Y(v)) + 0.5, txt = (Math.abs(v) < 1e-9 * p.step ? 0 : +v.toPrecision(3)) + (p.unit ? ' ' + p.unit : '');
      g.beginPath(); g.moveTo(L, yv); g.lineTo(L + W, yv); g.stroke();
      g.fillText(txt, L - 3, yv + 3);
    }
    var ts = b - a > 2.5 ? 1 : b - a > 1 ? 0.5 : 0.1;  // time ticks [s]
    g.textAlign = 'center';
    for (var s = Math.ceil(a / ts - 1e-9) * ts; s <= b + 1e-9; s += ts) {
      var xs = Math.round(X(s)) + 0.5;
      g.beginPath(); g.moveTo(xs, TOP); g.lineTo(xs, TOP + H); g.stroke();
      if (xs > L + 12) g.fillText(+s.toFixed(1) + ' s', xs, TOP + H + 11);  // not under the y ticks
    }
    g.textAlign = 'right'; g.fillText('time t [s]', L + W, cv.height - 2);
    g.strokeStyle = '#bbb'; g.strokeRect(L, TOP, W, H);
    g.textAlign = 'left'; g.font = '11px sans-serif';
    g.fillText(p.title + ' [' + (p.unit || '-') + ']', 4, 12);
    var k0 = Math.max(frameAt(a) - 1, 0), k1 = Math.min(frameAt(b) + 1, N - 1);
    g.save(); g.beginPath(); g.rect(L, TOP, W, H); g.clip();
    p.series.forEach(function (sr, i) {
      var arr = RUN[sr[0]];
      g.strokeStyle = sr[1]; g.lineWidth = 1.2; g.beginPath();
      for (var k = k0, pen = false; k <= k1; ++k) {  // a value that is not finite (null) is a gap
        if (arr[k] === null) { pen = false; continue; }
        if (pen) g.lineTo(X(RUN.t[k]), Y(arr[k])); else g.moveTo(X(RUN.t[k]), Y(arr[k]));
        pen = true;
      }
      g.stroke();
    });
    g.strokeStyle = '#c00'; g.lineWidth = 1.5; g.beginPath();
    g.moveTo(X(t), TOP); g.lineTo(X(t), TOP + H); g.stroke();
    g.restore();
    g.textAlign = 'right';
    p.series.forEach(function (sr, i) { g.fillStyle = sr[1]; g.fillText(sr[2], cv.width - R - 28 * (p.series.length - 1 - i), 12); });
  }

  // ---- the state, the controls and the keys
  var state = { t: T0, playing: true, follow: true, wall: null };
  var hash = /t=([0-9.eE+-]+)/.exec(location.hash);
  if (hash) { state.t = Math.min(Math.max(parseFloat(hash[1]), T0), T1); state.playing = false; }
  var slider = document.getElementById('slider'), play = document.getElementById('play');
  var speed = document.getElementById('speed');
  slider.max = String(N - 1);
  function setPlaying(on) {
    state.playing = on;
    play.textContent = on ? 'pause' : 'play';
    body.setAttribute('data-playing', on ? 'yes' : 'no');
  }
  function setSpeed(index) {
    speed.selectedIndex = Math.min(Math.max(index, 0), speed.options.length - 1);
    state.speed = parseFloat(speed.value);
    body.setAttribute('data-speed', String(state.speed));
  }
  function step(d) {  // one embedded frame back or forward
    setPlaying(false);
    state.t = RUN.t[Math.min(Math.max(frameAt(state.t) + d, 0), N - 1)];
    draw();
  }
  setPlaying(state.playing);
  setSpeed(speed.selectedIndex);
  play.onclick = function () { setPlaying(!state.playing); play.blur(); };
  slider.oninput = function () { state.t = RUN.t[parseInt(slider.value, 10)]; draw(); };
  speed.onchange = function () { setSpeed(speed.selectedIndex); };
  document.getElementById('follow').onchange = function (ev) { state.follow = ev.target.checked; draw(); };
  document.addEventListener('keydown', function (ev) {
    if (ev.ctrlKey || ev.metaKey || ev.altKey) return;
    if (ev.key === ' ' || ev.key === 'Spacebar') setPlaying(!state.playing);
    else if (ev.key === 'ArrowLeft') step(-1);
    else if (ev.key === 'ArrowRight') step(1);
    else if (ev.key === '+' || ev.key === '=') setSpeed(speed.selectedIndex + 1);
    else if (ev.key === '-' || ev.key === '_') setSpeed(speed.selectedIndex - 1);
    else return;
    ev.preventDefault();
  });

  var view = (hasWebGl() && makeView3d()) || makeView2d();
  body.setAttribute('data-renderer', view.name);
  document.getElementById('howto').textContent = view.name === 'webgl'
      ? 'Drag to orbit, wheel to zoom, right-drag to pan.'
      : 'WebGL is not available: the side and top views in 2D.';

  function draw() {
    var k = frameAt(state.t);
    view.draw(k, state.follow);
    slider.value = String(k);
    document.getElementById('time').textContent = 't = ' + RUN.t[k].toFixed(3) + ' s' +
        (isFiniteFrame(k) ? ', x = ' + pt('trunk_bottom', k).x.toFixed(3) + ' m' : ': no finite state (a gap in the log)');
    plots.forEach(function (p) { drawPlot(p, RUN.t[k]); });
    body.setAttribute('data-drawn', 't=' + RUN.t[k].toFixed(3));
  }
  function resize() {
    view.resize(Math.max(200, window.innerWidth - SIDE_W), Math.max(200, window.innerHeight - BAR_H));
  }
  window.addEventListener('resize', function () { resize(); draw(); });
  function loop(now) {
    if (state.playing && state.wall !== null) {
      state.t += state.speed * (now - state.wall) / 1000;
      if (state.t > T1) state.t = T0;
      draw();
    }
    state.wall = now;
    requestAnimationFrame(loop);
  }
  resize();
  draw();
  requestAnimationFrame(loop);
})();
</script>
</body></html>
)html";

}  // namespace

const char* const kPageErrorScript = R"js(<script>
window.pageErrors = [];
function reportError(msg) {
  window.pageErrors.push(String(msg));
  document.title = 'ERROR: ' + window.pageErrors[0];
  var e = document.getElementById('errors');
  if (e) { e.textContent = window.pageErrors.join('\n'); e.style.display = 'block'; }
}
window.addEventListener('error', function (ev) {
  reportError(ev.message + ' (' + (ev.filename || 'page') + ':' + (ev.lineno || 0) + ')');
});
window.addEventListener('unhandledrejection', function (ev) { reportError(ev.reason); });
</script>)js";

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
                    ",\"name\":" + makeJsonString(o.run_name) +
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
  replacePlaceholder(page, "@ERRORS@", kPageErrorScript);
  replacePlaceholder(page, "@TITLE@",
                     htmlEscape(o.outcome.headline + " - " + o.run_name + " - cpgwalk view"));
  replacePlaceholder(page, "@KIND@", htmlEscape(o.outcome.kind));
  replacePlaceholder(page, "@HEADLINE@", htmlEscape(o.outcome.headline));
  replacePlaceholder(page, "@DETAIL@", htmlEscape(o.outcome.detail));
  replacePlaceholder(page, "@THREE@", makeScriptSafe(three));
  replacePlaceholder(page, "@ORBIT@", makeScriptSafe(orbit));
  replacePlaceholder(page, "@RUN@", makeScriptSafe(run));
  return page;
}

}  // namespace cpgwalk

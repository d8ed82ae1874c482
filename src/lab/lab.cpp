#include "lab/lab.hpp"

#include <fmt/format.h>

#include <type_traits>

#include "cpgwalk/lab_module_js.hpp"
#include "view/viewer.hpp"

namespace cpgwalk {

namespace {

// The lab's sliders: the key and the slider's span (file units). A value given outside the
// span (--params, --set, the query string) widens it; the key's bounds (visitParams) are
// checked by the module.
struct LabSlider {
  const char* key;
  const char* label;
  double min, max;
};
constexpr LabSlider kSliders[] = {
    {"cpg.u0", "u0", 0.5, 10.0},        {"cpg.beta", "beta", 0.0, 6.0},
    {"cpg.tau", "tau", 0.02, 0.5},      {"cpg.tau_adapt", "tau'", 0.02, 1.0},
    {"cpg.w_ef", "w_ef", 0.0, 6.0},     {"cpg.w_lr", "w_lr", 0.0, 6.0},
    {"cpg.w_rl", "w_rl", 0.0, 6.0},     {"cpg.w_hk", "w_hk", 0.0, 4.0},
    {"cpg.w_kh", "w_kh", 0.0, 4.0},     {"feedback.k_h", "k_h", 0.0, 30.0},
    {"feedback.k_k", "k_k", 0.0, 30.0},
};

// every key of p in file units as a JSON object (a choice: the index of its word, a boolean:
// 0 or 1), what the page hands the module key by key (lab_set)
std::string valuesJson(const Params& p) {
  std::string out = "{";
  visitParams(p, [&](const std::string& key, const Bounds& b, const auto& field) {
    using T = std::remove_cv_t<std::remove_reference_t<decltype(field)>>;
    double v = 0.0;
    if constexpr (std::is_enum_v<T> || std::is_same_v<T, bool> || std::is_same_v<T, int>)
      v = double(int(field));
    else
      v = field / b.scale;
    out += fmt::format("{}{}:{}", out.size() > 1 ? "," : "", makeJsonString(key), v);
  });
  return out + "}";
}

std::string slidersJson() {
  std::string out = "[";
  for (const auto& s : kSliders) {
    const KeyDoc& doc = getKeyDoc(s.key);
    out +=
        fmt::format("{}{{\"key\":{},\"label\":{},\"unit\":{},\"note\":{},\"min\":{},\"max\":{}}}",
                    out.size() > 1 ? "," : "", makeJsonString(s.key), makeJsonString(s.label),
                    makeJsonString(doc.unit), makeJsonString(doc.note), s.min, s.max);
  }
  return out + "]";
}

// the page; @CONFIG@ and @MODULE@ are filled in by makeLabHtml
const char* const kPage = R"html(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>cpgwalk lab</title>
<style>
body { margin: 12px; font: 13px 'DejaVu Sans', sans-serif; background: #fff; color: #222; max-width: 1100px; }
h1 { font-size: 18px; margin: 0 0 4px 0; }
#about { color: #555; margin: 0 0 8px 0; }
#errors { display: none; color: #b00; white-space: pre-wrap; border: 1px solid #b00; padding: 4px; }
#main { display: flex; gap: 16px; align-items: flex-start; }
#controls { width: 330px; flex: none; }
.slider { margin: 2px 0 6px 0; }
.slider label { display: flex; justify-content: space-between; }
.slider input { width: 100%; }
.note { color: #777; font-size: 11px; }
canvas { display: block; border: 1px solid #ddd; margin-bottom: 8px; }
table { border-collapse: collapse; }
td { padding: 2px 8px 2px 0; vertical-align: top; }
td.v { font-weight: bold; white-space: nowrap; }
pre { background: #f6f6f6; padding: 6px; font-size: 11px; }
</style>
@ERRORS@
</head><body>
<h1>cpgwalk lab: the four neural oscillators of Table II (eqs. 1-3, 8-9)</h1>
<p id="about"></p>
<pre id="errors"></pre>
<div id="main">
<div id="controls">
<div id="sliders"></div>
<label><input id="feedback" type="checkbox"> stand-in feedback through k_h, k_k (see below)</label><br>
<button id="restart">restart the live run</button>
<button id="defaults">the page's values</button>
</div>
<div>
<canvas id="plot" width="740" height="330"></canvas>
<canvas id="region" width="740" height="96"></canvas>
<table>
<tr><td>network period (Table II, zero feedback: <code>cpgwalk cpg --summary</code>)</td><td class="v"><span id="period"></span> s</td></tr>
<tr><td>one NO alone, simulated (cross weights zero)</td><td class="v"><span id="single-period"></span> s</td></tr>
<tr><td>Matsuoka's predicted period 2&pi;/&omega;<sub>n</sub> (one NO)</td><td class="v"><span id="matsuoka-period"></span> s</td></tr>
<tr><td>Matsuoka's oscillation region 1 + &tau;/&tau;' &lt; w_ef &lt; 1 + &beta;</td><td class="v"><span id="region-min"></span> &lt; w_ef &lt; <span id="region-max"></span>: <span id="region-inside"></span></td></tr>
<tr><td>the live run's left hip NO, over its last <span id="window"></span> s</td><td class="v"><span id="live-period">-</span> s</td></tr>
</table>
</div>
</div>
<h2 style="font-size:14px">What the lab computes</h2>
<p>Every number here comes from the package's own C++ (src/cpg), compiled to WebAssembly and
inlined in this page: <code>calcCpgSummary</code> runs the four-NO network of Fig. 4 with zero
feedback for <span id="duration"></span> s and measures each NO's output theta_hat = y_e - y_f
over the second half, exactly as <code>cpgwalk cpg --summary</code> does (the same parameters
give the same digits); <code>calcMatsuokaRegion</code> and <code>calcMatsuokaFrequency</code>
give Matsuoka's region and period for one NO alone. The live plot steps the same network
(<code>CpgNetwork::step</code>, RK4 at sim.cpg_dt, one controller sample sim.ts at a time) and
carries its state across slider changes: <em>restart</em> starts it again from the initial
state.</p>
<p><b>The feedback gains k_h, k_k.</b> The lab has no body. In a walk the stretch reflex of
eqs. 4-5 feeds each NO the angle of its joint, feed = &plusmn;k (theta - theta0); here there is
no joint, so with the box unticked (as in <code>cpgwalk cpg</code>) the feedback is zero and k_h,
k_k change nothing. Ticked, the lab feeds a stand-in: each joint taken to follow its reference
exactly (eqs. 8-9 with torque.output_scale and the reference limits,
<code>calcJointReferences</code>), theta0 the standing posture, so k_h and k_k feed each NO's
own output back into it. A real joint lags its reference and the ground pushes it, so the
stand-in is not the walk's feedback (which entrains the CPG to the body); the periods in the
table above are always those of zero feedback, the live period is that of the plotted run.</p>
<pre id="summary"></pre>
<script>var LAB = @CONFIG@;</script>
<script>@MODULE@</script>
<script>
(function () {
  document.getElementById('about').textContent = LAB.title;
  document.getElementById('duration').textContent = LAB.duration;
  document.getElementById('window').textContent = LAB.duration;
  var COLORS = { lh: '#0072B2', lk: '#56B4E9', rh: '#D55E00', rk: '#E69F00' };
  var NAMES = ['lh', 'lk', 'rh', 'rk'];
  var values = {}, slider = {}, shown = {};
  function resetValues() { for (var k in LAB.values) values[k] = LAB.values[k]; }
  resetValues();
  // the query string: ?cpg.tau=0.12&feedback.k_h=3 (numeric keys, as --set); standin=1 ticks
  // the stand-in feedback
  var query = new URLSearchParams(window.location.search);
  query.forEach(function (v, k) {
    if (k === 'standin') { document.getElementById('feedback').checked = v === '1'; return; }
    if (!(k in values)) { reportError('query ' + k + '=' + v + ': no such key'); return; }
    var x = Number(v);
    if (v === '' || !isFinite(x)) { reportError('query ' + k + '=' + v + ': not a number'); return; }
    values[k] = x;
  });

  var box = document.getElementById('sliders');
  LAB.sliders.forEach(function (s) {
    var div = document.createElement('div');
    div.className = 'slider';
    var label = document.createElement('label');
    var name = document.createElement('span');
    name.textContent = s.label + (s.unit ? ' [' + s.unit + ']' : '') + ' (' + s.key + ')';
    var val = document.createElement('span');
    label.appendChild(name); label.appendChild(val);
    var input = document.createElement('input');
    input.type = 'range'; input.step = 'any'; input.id = 'slider-' + s.key;
    var note = document.createElement('div');
    note.className = 'note'; note.textContent = s.note;
    div.appendChild(label); div.appendChild(input); div.appendChild(note);
    box.appendChild(div);
    slider[s.key] = input; shown[s.key] = val;
    input.addEventListener('input', function () { values[s.key] = Number(input.value); update(); });
  });
  function showSliders() {
    LAB.sliders.forEach(function (s) {
      var v = values[s.key], input = slider[s.key];
      input.min = Math.min(s.min, v); input.max = Math.max(s.max, v); input.value = v;
      shown[s.key].textContent = String(+v.toPrecision(6));
    });
  }

  var M = null, api = {};
  var trace = { t: [], th: [[], [], [], []] }, diverged = false;
  var PLOT_S = 5.0, CHUNK = 10;  // plotted window [s]; samples per plotted point

  function applyValues() {
    for (var k in values)
      if (!api.set(k, values[k])) { reportError(api.error()); return false; }
    return true;
  }
  function text(id, s) { document.getElementById(id).textContent = s; }
  var last = null;
  function update() {
    if (!M) return;
    showSliders();
    if (!applyValues()) return;
    var s = JSON.parse(api.summary(LAB.duration));
    last = s;
    text('period', s.period);
    text('single-period', s.single_period);
    text('matsuoka-period', s.matsuoka_period);
    text('region-min', s.w_ef_min);
    text('region-max', s.w_ef_max);
    text('region-inside', 'w_ef = ' + s.w_ef + (s.inside ? ' inside' : ' outside'));
    text('summary', '$ cpgwalk cpg --summary  (these values)\n' + api.summaryText());
    drawRegion(s);
    if (window.pageErrors.length === 0) document.title = 'cpgwalk lab ok period=' + s.period;
  }

  function drawRegion(s) {
    var cv = document.getElementById('region'), g = cv.getContext('2d');
    var lo = Number(s.w_ef_min), hi = Number(s.w_ef_max);
    var top = Math.max(6, hi + 1, s.w_ef + 1), L = 40, W = cv.width - 90, Y = 44;
    function X(w) { return L + W * w / top; }
    g.fillStyle = '#fff'; g.fillRect(0, 0, cv.width, cv.height);
    g.fillStyle = '#333'; g.font = '12px sans-serif';
    g.fillText("Matsuoka's oscillation region of one NO: 1 + tau/tau' < w_ef < 1 + beta", L, 14);
    if (hi > lo) { g.fillStyle = 'rgba(0,158,115,0.25)'; g.fillRect(X(lo), Y - 14, X(hi) - X(lo), 28); }
    g.strokeStyle = '#333'; g.beginPath(); g.moveTo(L, Y + 14); g.lineTo(L + W, Y + 14); g.stroke();
    g.fillStyle = '#333';
    for (var w = 0; w <= top; ++w) { g.fillRect(X(w), Y + 14, 1, 4); g.fillText(String(w), X(w) - 3, Y + 30); }
    g.fillText('w_ef', L + W + 6, Y + 30);
    g.fillStyle = s.inside ? '#009E73' : '#CC0000';
    g.fillRect(X(s.w_ef) - 1, Y - 18, 3, 32);
    g.fillText('w_ef = ' + s.w_ef + (s.inside ? ': oscillates' : ': no sustained oscillation'), X(s.w_ef) + 5, Y - 6);
    g.fillStyle = '#555';
    g.fillText(s.w_ef_min, X(lo) - 20, Y + 44 > cv.height ? Y - 18 : Y + 44);
    g.fillText(s.w_ef_max, X(hi) - 20, Y + 44 > cv.height ? Y - 18 : Y + 44);
  }

  function drawPlot() {
    var cv = document.getElementById('plot'), g = cv.getContext('2d');
    var L = 44, T = 24, W = cv.width - L - 10, H = cv.height - T - 26;
    g.fillStyle = '#fff'; g.fillRect(0, 0, cv.width, cv.height);
    var n = trace.t.length, t1 = n ? trace.t[n - 1] : 0, t0 = Math.max(0, t1 - PLOT_S);
    var ymax = 0.5;
    for (var i = 0; i < 4; ++i) for (var k = 0; k < n; ++k) ymax = Math.max(ymax, Math.abs(trace.th[i][k]));
    ymax = Math.ceil(ymax * 2) / 2;
    function X(t) { return L + W * (t - t0) / PLOT_S; }
    function Y(y) { return T + H * (0.5 - 0.5 * y / ymax); }
    g.strokeStyle = '#ddd'; g.beginPath(); g.moveTo(L, Y(0)); g.lineTo(L + W, Y(0)); g.stroke();
    g.strokeStyle = '#333'; g.strokeRect(L, T, W, H);
    g.fillStyle = '#333'; g.font = '12px sans-serif';
    g.fillText('the NO outputs theta_hat = y_e - y_f (live run, t = ' + t1.toFixed(2) + ' s' + (diverged ? ': diverged, restart' : '') + ')', L, 14);
    g.fillText('+' + ymax, 4, T + 10); g.fillText('-' + ymax, 4, T + H); g.fillText('0', 24, Y(0) + 4);
    g.fillText(t0.toFixed(1) + ' s', L, T + H + 16); g.fillText(t1.toFixed(1) + ' s', L + W - 36, T + H + 16);
    for (var i = 0; i < 4; ++i) {
      g.strokeStyle = COLORS[NAMES[i]]; g.lineWidth = i % 2 ? 1 : 2; g.beginPath();
      for (var k = 0; k < n; ++k) { var x = X(trace.t[k]), y = Y(trace.th[i][k]); if (k) g.lineTo(x, y); else g.moveTo(x, y); }
      g.stroke();
      g.fillStyle = COLORS[NAMES[i]]; g.fillText(NAMES[i], L + W - 120 + 30 * i, T + 14);
    }
    g.lineWidth = 1;
  }

  function restart() {
    api.reset(); diverged = false;
    trace = { t: [], th: [[], [], [], []] };
  }
  var wall = null, live = 0;
  function frame(now) {
    if (wall === null) wall = now;
    var dt = Math.min(0.05, Math.max(0, (now - wall) / 1000)); wall = now;
    var chunks = Math.max(1, Math.round(dt / (CHUNK * values['sim.ts'])));
    var fb = document.getElementById('feedback').checked ? 1 : 0;
    for (var c = 0; c < chunks && !diverged; ++c) {
      if (!api.advance(CHUNK, fb, LAB.duration)) { diverged = true; break; }
      trace.t.push(api.time());
      for (var i = 0; i < 4; ++i) trace.th[i].push(api.thetaHat(i));
    }
    while (trace.t.length && trace.t[0] < trace.t[trace.t.length - 1] - PLOT_S) {
      trace.t.shift(); for (var i = 0; i < 4; ++i) trace.th[i].shift();
    }
    if ((live = (live + 1) % 15) === 0) {
      var p = api.livePeriod();
      text('live-period', isFinite(p) ? p.toFixed(4) : 'none');
    }
    drawPlot();
    window.requestAnimationFrame(frame);
  }

  // the module compiles synchronously (CMakeLists.txt) and calls back when it is ready; its
  // functions are then on the object handed to it
  var mod = {};
  mod.onRuntimeInitialized = function () {
    M = mod;
    api.set = M.cwrap('lab_set', 'number', ['string', 'number']);
    api.error = function () { return M.UTF8ToString(M._lab_error()); };
    api.summary = M.cwrap('lab_summary', 'string', ['number']);
    api.summaryText = M.cwrap('lab_summary_text', 'string', []);
    api.reset = M.cwrap('lab_reset', null, []);
    api.advance = M.cwrap('lab_advance', 'number', ['number', 'number', 'number']);
    api.time = M.cwrap('lab_time', 'number', []);
    api.thetaHat = M.cwrap('lab_theta_hat', 'number', ['number']);
    api.livePeriod = M.cwrap('lab_live_period', 'number', []);
    update();
    restart();
    document.getElementById('restart').addEventListener('click', restart);
    document.getElementById('defaults').addEventListener('click', function () { resetValues(); update(); });
    window.requestAnimationFrame(frame);
  };
  createCpgLab(mod);
})();
</script>
</body></html>
)html";

}  // namespace

bool hasLabModule() {
  return sizeof(kLabModuleJs) > 1;
}

std::string makeLabHtml(const Params& p, const LabOptions& o) {
  if (!hasLabModule())
    throw LabUnavailable(
        "lab: this cpgwalk was built without Emscripten: install it (apt-get install emscripten, "
        "or make deps as root), then configure and build again");
  const std::string module = kLabModuleJs;
  const std::string config =
      fmt::format("{{\"title\":{},\"duration\":{},\"values\":{},\"sliders\":{}}}",
                  makeJsonString(o.title), o.duration, valuesJson(p), slidersJson());
  std::string page = kPage;
  if (page.rfind(kLabPageStart, 0) != 0) throw std::logic_error("the lab page's start changed");
  replacePlaceholder(page, "@ERRORS@", kPageErrorScript);
  replacePlaceholder(page, "@CONFIG@", makeScriptSafe(config));
  replacePlaceholder(page, "@MODULE@", makeScriptSafe(module));
  return page;
}

}  // namespace cpgwalk

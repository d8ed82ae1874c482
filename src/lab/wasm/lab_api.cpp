// The lab's WebAssembly module (`cpgwalk lab`): a C API over the package's own CPG code, compiled
// by Emscripten with src/cpg and src/control/controllers.cpp (no Simbody, no parameter-file
// parser: the page holds the resolved parameters, written by `cpgwalk lab`). The page calls
// these functions (cwrap); every number it shows comes from them.
//
//   lab_set(key, value)   one parameter in file units (the keys and bounds of visitParams; a
//                         choice by its index): what the page's values and sliders call
//   lab_summary(s)        calcCpgSummary over s seconds as JSON: the network period (as
//                         `cpgwalk cpg --summary` prints it), Matsuoka's region and period, ...
//   lab_reset, lab_advance, lab_time, lab_theta_hat, lab_live_period
//                         the live run of the network plotted by the page
// A function that fails returns 0 (or null) and leaves its one-line message in lab_error().
#include <fmt/format.h>

#include <cmath>
#include <deque>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "control/controllers.hpp"
#include "cpg/analysis.hpp"
#include "cpg/network.hpp"
#include "cpg/summary.hpp"
#include "params/params.hpp"

using namespace cpgwalk;

namespace {

// the parameters' sections (Params itself is made by the parameter-file parser only, which the
// module does not hold)
using LabParams = ParamSections;

struct Lab {
  LabParams p{};
  std::set<std::string> given;  // the keys lab_set has set
  size_t keys = 0;              // how many visitParams has
  std::string error, result;    // the last message; the last string returned
  std::string summary_text;     // formatCpgSummary of the last lab_summary
  CpgNetwork::State x{};        // the live run: its state, time and left hip NO history
  double t = 0.0;
  std::deque<double> hist_t, hist_th;
};

Lab& lab() {
  static Lab l;
  return l;
}

const char* keep(std::string s) {
  lab().result = std::move(s);
  return lab().result.c_str();
}

std::string jsonNumber(double x) {
  return std::isfinite(x) ? fmt::format("{}", x) : std::string("null");
}

// a lag behind the left hip NO as the summary prints it (3 decimals of a cycle), "none" for NaN
std::string lagText(double lag) {
  return std::isfinite(lag) ? fmt::format("{:.3f}", lag) : std::string("none");
}

}  // namespace

extern "C" {

const char* lab_error() {
  return lab().error.c_str();
}

// Sets one key in file units (a choice: the index of its word in the key's Bounds, a boolean:
// 0 or 1); 0 with a message for an unknown key or a value outside the key's range
int lab_set(const char* key_text, double value) {
  Lab& l = lab();
  const std::string key = key_text;
  bool found = false;
  l.keys = 0;
  visitParams(l.p, [&](const std::string& k, const Bounds& b, auto& field) {
    ++l.keys;
    if (k != key) return;
    found = true;
    using T = std::remove_reference_t<decltype(field)>;
    const bool below = b.lo_open ? !(value > b.lo) : !(value >= b.lo);
    if constexpr (std::is_enum_v<T>) {
      int n = 0;
      while (n < int(b.choices.size()) && !b.choices[n].empty()) ++n;
      if (value != std::floor(value) || value < 0 || value >= n) {
        l.error = fmt::format("{} = {}: the index of one of {} choices", key, value, n);
        return;
      }
      field = T(int(value));
    } else if constexpr (std::is_same_v<T, bool>) {
      field = value != 0;
    } else {
      if (!std::isfinite(value) || below || value > b.hi) {
        l.error = fmt::format("{} = {}: a number in {}{}, {}]", key, value, b.lo_open ? "(" : "[",
                              b.lo, b.hi);
        return;
      }
      field = T(value * b.scale);
    }
    l.given.insert(key);
  });
  if (!found) l.error = fmt::format("{}: no such key", key);
  return found && l.given.count(key) ? 1 : 0;
}

// every key has been set
int lab_ready() {
  return lab().keys > 0 && lab().given.size() == lab().keys ? 1 : 0;
}

// JSON: period, single_period, matsuoka_period (formatPeriodValue: the digits of `cpgwalk cpg
// --summary`, "none" when there is none, Matsuoka's outside his region), w_ef_min, w_ef_max (4
// decimals, as there), inside, oscillating, diverged, lags (of lk, rh, rk behind lh, as there);
// its text as `cpgwalk cpg --summary` prints it: lab_summary_text()
const char* lab_summary(double duration) {
  if (!lab_ready()) return nullptr;
  const LabParams& p = lab().p;
  const CpgSummary s = calcCpgSummary(p.cpg, duration, p.sim.cpg_dt);
  const MatsuokaPrediction& m = s.single.matsuoka;
  lab().summary_text = formatCpgSummary(s, p.cpg);
  return keep(fmt::format(
      "{{\"period\":\"{}\",\"single_period\":\"{}\",\"matsuoka_period\":\"{}\","
      "\"w_ef_min\":\"{:.4f}\",\"w_ef_max\":\"{:.4f}\",\"w_ef\":{},\"inside\":{},"
      "\"oscillating\":{},\"diverged\":{},\"lags\":[\"{}\",\"{}\",\"{}\"]}}",
      formatPeriodValue(calcNetworkPeriod(s)),
      formatPeriodValue(s.single.stats.oscillating ? s.single.stats.period : NAN),
      // outside the region there is no oscillation for the formula to predict (as the summary)
      formatPeriodValue(m.region.inside ? m.period : NAN), m.region.w_ef_min, m.region.w_ef_max,
      jsonNumber(p.cpg.w_ef), m.region.inside ? "true" : "false", s.oscillating ? "true" : "false",
      std::isfinite(s.diverged_at) ? "true" : "false", lagText(s.lag[1]), lagText(s.lag[2]),
      lagText(s.lag[3])));
}

const char* lab_summary_text() {
  return lab().summary_text.c_str();
}

// the live run from the network's initial state
void lab_reset() {
  lab().x = CpgNetwork(lab().p.cpg).initialState();
  lab().t = 0.0;
  lab().hist_t.clear();
  lab().hist_th.clear();
}

// Advances the live run by `samples` controller samples of sim.ts, each sim.ts / sim.cpg_dt
// RK4 steps of the current parameters with the feedback of that sample held (as the walking
// robot's Controller::update). feedback != 0: the stand-in body, a joint that follows its
// reference exactly (eqs. 8-9 with the reference limits, calcJointReferences), fed back by the
// stretch reflex of eqs. 4-5 about the standing posture; 0: zero feedback, as `cpgwalk cpg`.
// Keeps `window` s of the left hip NO's theta_hat for lab_live_period. Returns 0 when the state
// left the finite range.
int lab_advance(int samples, int feedback, double window) {
  if (!lab_ready()) return 0;
  Lab& l = lab();
  const LabParams& p = l.p;
  const CpgNetwork net(p.cpg);
  const int steps = std::max(1, int(std::lround(p.sim.ts / p.sim.cpg_dt)));
  const double h = p.sim.ts / steps;
  const auto theta0 = calcStandingAngles(p.init);
  for (int k = 0; k < samples; ++k) {
    Feed feed;
    if (feedback) {
      const auto theta = calcJointReferences(p.torque, p.limits, CpgNetwork::calcThetaHat(l.x));
      feed = calcStretchReflex(p.feedback, theta, theta0);
    }
    for (int m = 0; m < steps; ++m) net.step(l.x, feed, h);
    l.t += p.sim.ts;
    for (double v : l.x)
      if (!std::isfinite(v)) return 0;
    l.hist_t.push_back(l.t);
    l.hist_th.push_back(CpgNetwork::calcThetaHat(l.x)[kLeftHip]);
    while (!l.hist_t.empty() && l.hist_t.front() < l.t - window) {
      l.hist_t.pop_front();
      l.hist_th.pop_front();
    }
  }
  return 1;
}

double lab_time() {
  return lab().t;
}

// theta_hat = y_e - y_f of oscillator `osc` (lh lk rh rk) in the live run (eqs. 8-9)
double lab_theta_hat(int osc) {
  return CpgNetwork::calcThetaHat(lab().x)[osc & 3];
}

// the period of the live left hip NO over the second half of its kept window, as the summary
// measures it (calcOscillationStats); NaN when it does not oscillate there
double lab_live_period() {
  const Lab& l = lab();
  if (l.hist_t.size() < 3) return NAN;
  const std::vector<double> t(l.hist_t.begin(), l.hist_t.end()),
      th(l.hist_th.begin(), l.hist_th.end());
  const auto s = calcOscillationStats(t, th, 0.5 * (t.front() + t.back()));
  return s.oscillating ? s.period : NAN;
}

}  // extern "C"

#include "gait/footfall.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gait/gait.hpp"
#include "gait/stats.hpp"

namespace cpgwalk {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// first and last sample index of each loaded contact
std::vector<std::pair<size_t, size_t>> calcLoadedContacts(const std::vector<GaitSample>& samples,
                                                          int side, double contact_force) {
  std::vector<std::pair<size_t, size_t>> out;
  bool was_on = false;
  for (size_t k = 0; k < samples.size(); ++k) {
    const bool on = samples[k].fn[side] > contact_force;
    if (on && !was_on) out.push_back({k, k});
    if (on) out.back().second = k;
    was_on = on;
  }
  return out;
}

}  // namespace

FootGait calcFootGait(const std::vector<GaitSample>& samples, int side, const FootfallOptions& o) {
  FootGait g;
  if (samples.size() < 2) return g;
  const auto contacts = calcLoadedContacts(samples, side, o.contact_force);
  // stances as [first, last] sample, joined across bounces shorter than min_swing
  struct Span {
    size_t first, last;
    Stance st;
  };
  std::vector<Span> spans;
  for (const auto& [a, b] : contacts) {
    // airborne time: from the last loaded sample to the last unloaded one
    const double gap = spans.empty() ? kNaN : samples[a - 1].t - samples[spans.back().last].t;
    if (!spans.empty() && gap < o.min_swing) {
      Span& sp = spans.back();
      sp.last = b;
      sp.st.contacts += 1;
      sp.st.longest_gap = std::max(sp.st.longest_gap, gap);
      sp.st.hops += gap > o.max_gap;
    } else {
      Span sp{a, b, {}};
      sp.st.contacts = 1;
      spans.push_back(sp);
    }
  }
  for (Span& sp : spans) {
    Stance& st = sp.st;
    st.t_on = samples[sp.first].t;
    st.t_off = samples[sp.last].t;
    st.x_on = samples[sp.first].foot_x[side];
    st.y_on = samples[sp.first].foot_y[side];
    st.cut = sp.first == 0 || sp.last + 1 == samples.size();
    st.scuff = !st.cut && st.t_off - st.t_on < o.min_stance;
    // the integral of the slip speed over the stance, from the running integral the walker
    // keeps at every sample (so a log with fewer rows gives the same slide)
    st.slide = samples[sp.last].slide[side] - samples[sp.first].slide[side];
    for (size_t k = sp.first; k <= sp.last; ++k)
      if (samples[k].fn[side] > o.contact_force)
        st.peak_slip_speed = std::max(st.peak_slip_speed, samples[k].slip[side]);
    g.stances.push_back(st);
  }
  // swings between stances that are not scuffs
  const Span* prev = nullptr;
  int scuffs = 0;
  for (const Span& sp : spans) {
    if (sp.st.scuff) {
      ++scuffs;
      continue;
    }
    if (prev) {
      Swing sw;
      sw.t_off = prev->st.t_off;
      sw.t_on = sp.st.t_on;
      sw.scuffs = scuffs;
      sw.clearance = -std::numeric_limits<double>::infinity();
      for (size_t k = prev->last + 1; k < sp.first; ++k)
        sw.clearance = std::max(sw.clearance, samples[k].sole_z[side]);
      g.swings.push_back(sw);
    }
    prev = &sp;
    scuffs = 0;
  }
  return g;
}

FootfallSummary calcFootfallSummary(const std::array<FootGait, 2>& feet, double t_from) {
  FootfallSummary s;
  std::vector<double> contacts, stance_t, swing_t, slide, clear, stride;
  std::vector<std::pair<double, double>> touchdowns;  // (t, x) of both feet
  for (const FootGait& f : feet) {
    const Stance* last = nullptr;
    for (const Stance& st : f.stances) {
      if (st.scuff) {
        s.scuffs += st.t_on >= t_from;
        continue;
      }
      if (st.t_on >= t_from && !st.cut) {
        ++s.stances;
        contacts.push_back(st.contacts);
        s.max_contacts = std::max(s.max_contacts, st.contacts);
        s.hops += st.hops;
        s.longest_gap = std::max(s.longest_gap, st.longest_gap);
        stance_t.push_back(st.t_off - st.t_on);
        slide.push_back(st.slide);
        s.peak_slip_speed = std::max(s.peak_slip_speed, st.peak_slip_speed);
      }
      if (st.t_on >= t_from && st.t_on > 0) {
        touchdowns.push_back({st.t_on, st.x_on});
        if (last && last->t_on >= t_from)
          stride.push_back(std::hypot(st.x_on - last->x_on, st.y_on - last->y_on));
      }
      last = &st;
    }
    for (const Swing& sw : f.swings) {
      if (sw.t_off < t_from) continue;
      swing_t.push_back(sw.t_on - sw.t_off);
      clear.push_back(sw.clearance);
    }
  }
  std::sort(touchdowns.begin(), touchdowns.end());
  std::vector<double> steps;
  for (size_t k = 1; k < touchdowns.size(); ++k)
    steps.push_back(std::fabs(touchdowns[k].second - touchdowns[k - 1].second));
  s.mean_contacts = calcMean(contacts);
  s.stance_time = calcMean(stance_t);
  s.swing_time = calcMean(swing_t);
  s.duty_factor = s.stance_time / (s.stance_time + s.swing_time);
  s.stride_length = calcMedian(stride);
  s.step_length = calcMedian(steps);
  s.slide_median = calcMedian(slide);
  s.slide_p90 = calcPercentile(slide, 0.9);
  s.slide_max = slide.empty() ? kNaN : *std::max_element(slide.begin(), slide.end());
  s.clearance_min = clear.empty() ? kNaN : *std::min_element(clear.begin(), clear.end());
  s.clearance_p10 = calcPercentile(clear, 0.1);
  s.clearance_median = calcMedian(clear);
  if (s.stances == 0) s.peak_slip_speed = kNaN;
  return s;
}

}  // namespace cpgwalk

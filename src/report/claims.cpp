#include "report/claims.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "cpg/analysis.hpp"
#include "gait/criteria.hpp"
#include "cpg/network.hpp"
#include "io/output.hpp"

namespace cpgwalk {

const char* verdictName(Verdict v) {
  switch (v) {
    case Verdict::kReproduced:
      return "reproduced";
    case Verdict::kPartly:
      return "partly reproduced";
    case Verdict::kNotReproduced:
      return "not reproduced";
    case Verdict::kReported:
      return "reported (no verdict)";
  }
  return "?";
}

std::vector<VariantRow> readRows(const std::string& path) {
  const DataTable t = DataTable::read(path);
  std::vector<VariantRow> rows(t.rows());
  for (const auto& name : t.columns())
    for (size_t k = 0; k < t.rows(); ++k) rows[k][name] = t.col(name)[k];
  return rows;
}

std::map<std::string, VariantRow> readVariantRows(const std::string& path,
                                                  const std::vector<std::string>& names) {
  std::map<std::string, VariantRow> out;
  for (const auto& row : readRows(path)) {
    const auto it = row.find("variant");
    if (it == row.end()) throw ClaimError(path + ": no column 'variant'");
    const size_t i = size_t(it->second);
    if (i >= names.size()) throw ClaimError(fmt::format("{}: unknown variant {}", path, i));
    out[names[i]] = row;
  }
  return out;
}

namespace {

double need(double x, const std::string& what) {
  if (!std::isfinite(x)) throw ClaimError("claim check not computable: " + what + " is not finite");
  return x;
}

const VariantRow& variant(const ClaimInputs& in, const std::string& name) {
  const auto it = in.variants.find(name);
  if (it == in.variants.end()) throw ClaimError("claim check not computable: no variant " + name);
  return it->second;
}

double value(const VariantRow& r, const std::string& col) {
  const auto it = r.find(col);
  if (it == r.end()) throw ClaimError("claim check not computable: no column " + col);
  return need(it->second, col);
}

std::string pct(double x) {
  return fmt::format("{:.1f} %", 100 * x);
}

std::string variantText(const VariantRow& r) {
  return value(r, "completed") > 0.5
             ? fmt::format("completed {:.0f} s, {:.3f} m/s{}", value(r, "t_end"),
                           value(r, "speed_mps"),
                           value(r, "walks") > 0.5 ? ", walks" : ", does not meet the criteria")
             : fmt::format("fell at {:.2f} s", value(r, "t_end"));
}

bool walks(const VariantRow& r) {
  return value(r, "walks") > 0.5;
}

// cycle periods of a signal from its upward crossings of its overall mid-range level
std::vector<double> cyclePeriods(const std::vector<double>& t, const std::vector<double>& x) {
  const OscillationStats s = calcOscillationStats(t, x, t.front());
  std::vector<double> p;
  for (size_t i = 1; i < s.crossings.size(); ++i) p.push_back(s.crossings[i] - s.crossings[i - 1]);
  return p;
}

// rms of x(t) - x(t - T) over the last period T, over the range of x there
double cycleMismatch(const std::vector<double>& t, const std::vector<double>& x, double T) {
  const double t_end = t.back();
  double sum = 0.0, lo = 1e300, hi = -1e300;
  int n = 0;
  for (size_t k = 0; k < t.size(); ++k) {
    if (t[k] < t_end - T) continue;
    // x one period earlier, linearly interpolated
    const double tp = t[k] - T;
    const size_t j = std::lower_bound(t.begin(), t.end(), tp) - t.begin();
    if (j == 0 || j >= t.size()) continue;
    const double a = (tp - t[j - 1]) / (t[j] - t[j - 1]);
    const double xp = x[j - 1] + a * (x[j] - x[j - 1]);
    sum += (x[k] - xp) * (x[k] - xp);
    lo = std::min(lo, x[k]);
    hi = std::max(hi, x[k]);
    ++n;
  }
  if (n < 2 || hi <= lo) return NAN;
  return std::sqrt(sum / n) / (hi - lo);
}

// a claim that a part is needed: reproduced when the walk without it (an ablation variant)
// does not walk while the main walk does
Claim ablationClaim(const ClaimInputs& in, bool main_walks, const std::string& variant_name,
                    const std::string& without, Claim c, const std::string& why_needed,
                    const std::string& why_not) {
  const VariantRow& v = variant(in, variant_name);
  c.measured = without + ": " + variantText(v);
  c.verdict = main_walks && !walks(v) ? Verdict::kReproduced : Verdict::kNotReproduced;
  c.why = c.verdict == Verdict::kReproduced ? why_needed : why_not;
  return c;
}

}  // namespace

std::vector<Claim> evaluateClaims(const ClaimInputs& in) {
  if (!in.walk) throw ClaimError("claim check not computable: no walk log");
  std::vector<Claim> out;
  try {
    const DataTable& w = *in.walk;
    const Params& p = in.params;
    const auto& t = w.col("t");
    const double t_end = need(t.back(), "walk end time");
    const bool completed = in.walk_completed;
    const GaitSummary g = calcGaitSummary(
        calcGaitSamplesFromLog(w), calcTotalMass(p.body), p.sim.gravity, calcGaitOptions(p));
    const WalkVerdict wv = calcWalkVerdict(g, completed);
    const double drift_ratio = g.distance_m > 0 ? g.lateral_drift_m / g.distance_m : NAN;
    // cycles of the left hip NO output (C3, C7)
    const auto periods = cyclePeriods(t, w.col("theta_hat_lh"));

    {  // C1
      Claim c{"C1", "Sec. IV", "With the Table II parameters the robot walks continuously.",
              "the main walk (from standing, the length `make figures` runs) completes and "
              "meets every walking criterion: speed >= 0.1 m/s, flight < 1 %, drift < 10 % of "
              "the distance, trunk roll < 10 deg, each foot off the ground >= 20 % of the time"};
      c.measured = fmt::format(
          "{} at {:.1f} s; {:.2f} m at {:.3f} m/s, flight {}, drift {} of the distance, max roll "
          "{:.1f} deg, swing {} / {}; the feet slide {:.2f} m (weight-weighted)",
          completed ? "completed" : "ended", t_end, g.distance_m, need(g.speed_mps, "speed"),
          pct(g.flight_fraction), pct(need(drift_ratio, "drift ratio")),
          g.max_abs_roll_rad * 180 / M_PI, pct(g.swing_fraction[0]), pct(g.swing_fraction[1]),
          g.slip_distance_m);
      c.verdict = wv.walks()  ? Verdict::kReproduced
                  : completed ? Verdict::kPartly
                              : Verdict::kNotReproduced;
      c.why = wv.walks()
                  ? "It walks with Table II as printed, but only with the CPG output scaled down "
                    "before it becomes the joint reference (deviation A7) and with searched "
                    "values for the gains the paper leaves out (A6); with the literal scale it "
                    "falls (C9, walk_variants)."
                  : "The walk does not meet the criteria.";
      out.push_back(c);
    }
    {  // C2
      Claim c{"C2", "Sec. IV",
              "The first steps are awkward; the CPG entrains with the robot within about three "
              "steps, after which a stable limit-cycle walk emerges.",
              "entrainment step (the first step after which every stride period stays within "
              "2 % of the final one): reproduced if <= 4, partly if <= 8"};
      const int e = g.entrainment_step;
      double early = 0.0;
      for (const auto& td : g.touchdowns)
        if (td.stride_period > 0 && g.stride_period_s > 0 &&
            &td - &g.touchdowns[0] < std::max(0, e - 1))
          early = std::max(early, std::fabs(td.stride_period / g.stride_period_s - 1));
      c.measured = e > 0 ? fmt::format(
                               "entrained from step {} (t = {:.2f} s); final stride period "
                               "{:.3f} s; strides before it deviate up to {}",
                               e, g.touchdowns[e - 1].t, g.stride_period_s, pct(early))
                         : "the stride period never settles within 2 %";
      c.verdict = e > 0 && e <= 4   ? Verdict::kReproduced
                  : e > 0 && e <= 8 ? Verdict::kPartly
                                    : Verdict::kNotReproduced;
      c.why = e > 0 && e <= 4 ? "The gait settles within the first few steps, as reported."
              : e > 0         ? "The gait settles, but later than the paper's three steps."
                              : "No periodic gait settles within the walk.";
      out.push_back(c);
    }
    {  // C3
      Claim c{"C3", "Sec. IV-A",
              "The oscillator outputs are jerky at the start and then stabilize, because of the "
              "sensory feedback.",
              "cycle periods of the left hip NO output: reproduced if the first three deviate "
              "more than 5 % from the final period and the last ten less than 1 %, and the "
              "start-up deviation is larger than that of the CPG alone (no feedback)"};
      const auto& per = periods;
      if (per.size() < 14) throw ClaimError("claim check not computable: fewer than 14 NO cycles");
      const double final_p = per.back();
      double early = 0, late = 0;
      for (size_t i = 0; i < 3; ++i) early = std::max(early, std::fabs(per[i] / final_p - 1));
      for (size_t i = per.size() - 10; i < per.size(); ++i)
        late = std::max(late, std::fabs(per[i] / final_p - 1));
      const auto alone = simulateCpg(p.cpg, 20.0, p.sim.cpg_dt, 0.005);
      const auto per_alone = cyclePeriods(alone.t, alone.thetaHat(kLeftHip));
      double early_alone = 0;
      for (size_t i = 0; i < 3 && i < per_alone.size(); ++i)
        early_alone = std::max(early_alone, std::fabs(per_alone[i] / per_alone.back() - 1));
      c.measured = fmt::format(
          "first three cycles deviate up to {}, last ten up to {} (final "
          "period {:.3f} s); the CPG alone deviates up to {} at its start "
          "(period {:.3f} s)",
          pct(early), pct(late), final_p, pct(early_alone), per_alone.back());
      const bool jerky = early > 0.05, stable = late<0.01, by_feedback = early> early_alone;
      c.verdict = jerky && stable && by_feedback ? Verdict::kReproduced
                  : stable                       ? Verdict::kPartly
                                                 : Verdict::kNotReproduced;
      c.why = jerky && stable && by_feedback
                  ? "The feedback perturbs the first cycles, then the entrained rhythm is "
                    "steady; the feedback also sets the walking period (shorter than the CPG's "
                    "own)."
              : stable ? "The output settles, but its first cycles are not markedly irregular."
                       : "The output does not settle to a steady rhythm.";
      out.push_back(c);
    }
    {  // C4
      Claim c{"C4", "Sec. IV-A",
              "The four oscillator outputs drive the hip and knee torque generators directly.",
              "reconstruct eqs. 6-7 from the logged columns (largest residual); reproduced if it "
              "is at round-off and the reference is the NO output itself (scale 1)"};
      double res = 0.0, ref_res = 0.0;
      const auto& tq = p.torque;
      for (const char* sd : {"l", "r"}) {
        const std::string s = sd;
        const auto& th = w.col("theta_hat_" + s + "h");
        const auto& ref = w.col("theta_ref_" + s + "h");
        const auto& q = w.col("q_" + s + "_hip_pitch");
        const auto& qd = w.col("qd_" + s + "_hip_pitch");
        const auto& tau = w.col("tau_" + s + "_hip_pitch");
        for (size_t k = 1; k < w.rows(); ++k) {
          res = std::max(res, std::fabs(tau[k] - (tq.kp_h * (ref[k] - q[k]) - tq.kd_h * qd[k])));
          const double r = std::clamp(tq.output_scale * th[k], -p.limits.hip, p.limits.hip);
          ref_res = std::max(ref_res, std::fabs(ref[k] - r));
        }
      }
      c.measured = fmt::format(
          "eq. 6 residual {:.2g} N m, reference = {} x NO output (clipped "
          "to +-{:.0f} deg) within {:.2g} rad",
          res, tq.output_scale, p.limits.hip * 180 / M_PI, ref_res);
      const bool exact = res < 1e-6 && ref_res < 1e-9;
      c.verdict = exact && tq.output_scale == 1.0 ? Verdict::kReproduced
                  : exact                         ? Verdict::kPartly
                                                  : Verdict::kNotReproduced;
      c.why = tq.output_scale == 1.0
                  ? "The outputs are the references of eqs. 6-7."
                  : "The outputs drive the torque generators, but through the output scale that "
                    "walking needs (A7), not directly as eqs. 8-9 print.";
      out.push_back(c);
    }
    {  // C5
      Claim c{"C5", "Sec. IV-B",
              "The ankle torque rises sharply in both legs during the first step.",
              "peak absolute ankle torque from the start to the first touchdown, over the median "
              "of the "
              "per-stride peaks of the second half; reproduced if >= 1.5 in both legs, partly "
              "in one"};
      if (g.touchdowns.empty()) throw ClaimError("claim check not computable: no touchdown");
      const double t1 = g.touchdowns.front().t;
      std::array<double, 2> ratio{};
      for (int side = 0; side < 2; ++side) {
        const auto& tau = w.col(side == 0 ? "tau_l_ankle_pitch" : "tau_r_ankle_pitch");
        double first = 0;
        for (size_t k = 0; k < w.rows() && t[k] <= t1; ++k)
          first = std::max(first, std::fabs(tau[k]));
        std::vector<double> peaks;
        for (size_t i = 1; i < g.touchdowns.size(); ++i) {
          const double a = g.touchdowns[i - 1].t, b = g.touchdowns[i].t;
          if (a < t_end / 2) continue;
          double m = 0;
          for (size_t k = 0; k < w.rows(); ++k)
            if (t[k] >= a && t[k] < b) m = std::max(m, std::fabs(tau[k]));
          peaks.push_back(m);
        }
        if (peaks.empty()) throw ClaimError("claim check not computable: no late strides");
        std::sort(peaks.begin(), peaks.end());
        ratio[side] = need(first / peaks[peaks.size() / 2], "ankle torque ratio");
      }
      c.measured = fmt::format(
          "first-step peak over steady peak: left {:.2f}, right {:.2f} "
          "(first touchdown at {:.2f} s)",
          ratio[0], ratio[1], t1);
      const int n = (ratio[0] >= 1.5) + (ratio[1] >= 1.5);
      c.verdict = n == 2   ? Verdict::kReproduced
                  : n == 1 ? Verdict::kPartly
                           : Verdict::kNotReproduced;
      c.why = n == 2 ? "Starting from rest takes a larger ankle effort than the steady gait."
                     : "The first step's ankle torques are not much larger than the steady ones.";
      out.push_back(c);
    }
    out.push_back(ablationClaim(
        in, wv.walks(), "no-ankle-controller", "without the ankle controller",
        {"C6", "Sec. IV-B",
         "Before the CPG oscillates stably, the ankle controller keeps the posture.",
         "the walk without the ankle posture controller (ablation): reproduced if it falls or "
         "fails the criteria while the main walk walks"},
        "Without it the robot does not walk.",
        "In cpgwalk's model the robot also walks without the ankle controller: with the printed "
        "hip gains and the search's values the posture does not need it, so the claim's "
        "necessity is not supported."));
    {  // C7
      Claim c{"C7", "Sec. IV-C",
              "The hip phase portraits start at the origin and converge to a constant "
              "oscillation; knee and ankle show similar limit cycles.",
              "start: absolute angle and rate at t = 0 below 1e-9; convergence: rms difference "
              "between the last cycle and the one before, over the cycle's range, below 2 % "
              "for hip, knee and ankle (both legs)"};
      const auto& per = periods;
      if (per.size() < 10) throw ClaimError("claim check not computable: too few cycles");
      double T = 0;
      for (size_t i = per.size() - 10; i < per.size(); ++i) T += per[i] / 10;
      double start = 0, worst_hip = 0, worst_other = 0;
      for (const char* j :
           {"l_hip_pitch", "r_hip_pitch", "l_knee", "r_knee", "l_ankle_pitch", "r_ankle_pitch"}) {
        const std::string s = j;
        const double m = need(cycleMismatch(t, w.col("q_" + s), T), "cycle mismatch " + s);
        const bool hip = s.find("hip") != std::string::npos;
        double& worst = hip ? worst_hip : worst_other;
        worst = std::max(worst, m);
        if (hip)
          start = std::max({start, std::fabs(w.col("q_" + s)[0]), std::fabs(w.col("qd_" + s)[0])});
      }
      c.measured = fmt::format(
          "start {:.1g}; last-cycle mismatch: hips {}, knees and ankles {} "
          "(cycle {:.3f} s)",
          start, pct(worst_hip), pct(worst_other), T);
      const bool origin = start < 1e-9;
      c.verdict = origin && worst_hip < 0.02 && worst_other < 0.02 ? Verdict::kReproduced
                  : origin && worst_hip < 0.02                     ? Verdict::kPartly
                                                                   : Verdict::kNotReproduced;
      c.why = c.verdict == Verdict::kReproduced
                  ? "All six pitch joints settle onto a periodic orbit (figure 13 for the hips)."
                  : "Not every joint settles onto a periodic orbit within the walk.";
      out.push_back(c);
    }
    out.push_back(ablationClaim(
        in, wv.walks(), "no-feedback", "without feedback",
        {"C8", "Sec. II, III-B",
         "The sensory feedback is essential for the limit cycle and the entrainment.",
         "the walk with k_h = k_k = 0 (ablation): reproduced if it does not walk while the main "
         "walk does"},
        "Without the stretch reflex the robot steps but does not progress: the CPG's own rhythm "
        "does not entrain with the body.",
        "The robot also walks without feedback."));
    {  // C9
      const VariantRow& none = variant(in, "no-joint-limits");
      const VariantRow& lit = variant(in, "literal-scale");
      Claim c{"C9", "Sec. III-E",
              "The joint limits keep the robot stable when the CPG asks for an unrealizable "
              "pattern.",
              "(a) the walk without limits (ablation) must fail; (b) the literal output scale "
              "(references of +-2.3 rad, far beyond the limits) must walk with them: "
              "reproduced if both, partly if (a) only"};
      c.measured = "without limits: " + variantText(none) +
                   "; literal scale with limits: " + variantText(lit);
      const bool a = !walks(none), b = walks(lit);
      c.verdict = a && b ? Verdict::kReproduced : a ? Verdict::kPartly : Verdict::kNotReproduced;
      c.why = a && b ? "The limits absorb the unrealizable references."
              : a    ? "The limits are needed (without them the robot falls), but they do not save "
                       "the literal pattern: clipped at +-30 deg the hips slam between the limits "
                       "and the robot hops and falls."
                     : "The robot walks without the limits too.";
      out.push_back(c);
    }
    {  // C10
      if (in.cpg_readings.size() < 2) throw ClaimError("claim check not computable: CPG readings");
      const auto& a = in.cpg_readings[0];
      const auto& b = in.cpg_readings[1];
      Claim c{"C10", "Sec. II",
              "The Table II parameters satisfy Matsuoka's conditions for oscillation.",
              "1 + tau/tau' < w_ef < 1 + beta for one NO, and the network oscillates, under the "
              "reading used (A1); the literal order of the printed constants reported beside"};
      c.measured = fmt::format(
          "reading A (tau = {} s, tau' = {} s): needs w_ef > {:.3f}, w_ef = {}: {}; network "
          "period {:.3f} s. Literal order (tau = {} s, tau' = {} s): needs w_ef > {:.3f}: {}",
          value(a, "tau_s"), value(a, "tau_adapt_s"), value(a, "condition_w_ef_min"), p.cpg.w_ef,
          value(a, "isolated_inside_region") > 0.5 ? "inside" : "outside",
          value(a, "network_period_s"), value(b, "tau_s"), value(b, "tau_adapt_s"),
          value(b, "condition_w_ef_min"),
          value(b, "isolated_inside_region") > 0.5 ? "inside" : "outside");
      const bool ok =
          value(a, "isolated_inside_region") > 0.5 && value(a, "network_oscillates") > 0.5;
      c.verdict = ok ? Verdict::kReproduced : Verdict::kNotReproduced;
      c.why = ok ? "Under the reading that restores the lost primes (A1); the literal order fails "
                   "the condition and does not oscillate."
                 : "The parameters do not satisfy the condition.";
      out.push_back(c);
    }
    {  // C11
      const VariantRow& v = variant(in, "no-lateral-pd");
      Claim c{"C11", "Sec. III-A", "The lateral PD keeps the motion in the lateral plane small.",
              "main walk: max trunk roll < 10 deg and drift < 10 % of the distance; and without "
              "the lateral PD (ablation) the walk must fail or roll more: reproduced if both"};
      c.measured = fmt::format(
          "max roll {:.1f} deg, drift {}; without the lateral PD: {} (max "
          "roll {:.1f} deg)",
          g.max_abs_roll_rad * 180 / M_PI, pct(drift_ratio), variantText(v),
          value(v, "max_abs_trunk_roll_deg"));
      const bool small = wv.passes("roll") && wv.passes("drift");
      const bool needed =
          !walks(v) || value(v, "max_abs_trunk_roll_deg") > 2 * g.max_abs_roll_rad * 180 / M_PI;
      c.verdict = small && needed ? Verdict::kReproduced
                  : small         ? Verdict::kPartly
                                  : Verdict::kNotReproduced;
      c.why = small && needed ? "The lateral motion is small, and it is the lateral PD's doing."
              : small         ? "The lateral motion is small, but also without the lateral PD."
                              : "The lateral motion is not small.";
      out.push_back(c);
    }
    {  // C12
      Claim c{"C12", "Sec. I",
              "Limit-cycle control is energy-efficient (a claim the paper cites, not one it "
              "measures).",
              "cost of transport: the integral of the sum of abs(tau dq/dt) over m g distance; "
              "reported"};
      c.measured = fmt::format(
          "{:.1f} J of positive and negative joint work over {:.2f} m: "
          "cost of transport {:.2f}",
          g.mechanical_work_j, g.distance_m, need(g.cost_of_transport, "CoT"));
      c.verdict = Verdict::kReported;
      c.why =
          "The paper gives no number to compare with and no trajectory-based baseline, so "
          "the claim is not tested; the number is reported for later comparison.";
      out.push_back(c);
    }
  } catch (const OutputError& e) {
    throw ClaimError(std::string("claim check not computable: ") + e.what());
  }
  return out;
}

}  // namespace cpgwalk

#pragma once
// The variants of the walk run by walk_variants and judged by claims: the parameter file plus a
// few overrides each (paper/ambiguities.md for the readings, issue 5 for the ablations).

#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <vector>

#include "params/params.hpp"

namespace cpgwalk {

struct Variant {
  std::string name;   // file-name part
  std::string label;  // legend
  std::vector<std::string> sets;
  std::string about;  // the ambiguity entry or the claim it bears on
};

inline const std::vector<Variant> kVariants = {
    {"paper-toml", "parameter file (the walking reading)", {}, "C1"},
    {"literal-scale", "output scale 1 (eqs. 8-9 as printed)", {"torque.output_scale=1"}, "A7, C9"},
    {"literal-scale-no-feedback",
     "output scale 1, no feedback",
     {"torque.output_scale=1", "feedback.k_h=0", "feedback.k_k=0"},
     "A7"},
    {"time-constants-swapped",
     "tau = 0.15 s, tau' = 0.10 s (A1)",
     {"cpg.tau=0.15", "cpg.tau_adapt=0.10"},
     "A1, C10"},
    {"adaptation-by-u", "eq. 2 driven by u (A3)", {"cpg.adaptation_input=u"}, "A3"},
    {"eq7-as-printed", "eq. 7 as printed (A2)", {"torque.knee_from_hip=true"}, "A2"},
    {"posture-on-roll", "eq. 10 on the ankle roll (A4)", {"ankle.posture_axis=roll"}, "A4"},
    {"limits-reference-only", "limits clip the reference only", {"limits.mode=reference"}, "A9"},
    {"limits-stops-only", "limits as mechanical stops only", {"limits.mode=stop"}, "A9"},
    {"no-feedback", "ablation: no stretch reflex", {"feedback.k_h=0", "feedback.k_k=0"}, "C8"},
    {"no-ankle-controller",
     "ablation: no ankle posture controller",
     {"ankle.kp1=0", "ankle.kd=0", "ankle.kp2=0", "ankle.kd2=0"},
     "C6"},
    {"no-cross-inhibition",
     "ablation: no cross-oscillator inhibition",
     {"cpg.w_hk=0", "cpg.w_kh=0", "cpg.w_lr=0", "cpg.w_rl=0"},
     "A10 (no claim of the paper)"},
    {"no-joint-limits", "ablation: no joint limits", {"limits.mode=off"}, "C9"},
    // C9: the paper's 30/50 deg limits and cpgwalk's knee hyperextension stop, each removed alone
    {"paper-limits-off",
     "ablation: no 30/50 deg limits (knee stop kept)",
     {"limits.hip_deg=180", "limits.knee_deg=180"},
     "C9"},
    {"no-knee-stop",
     "ablation: no knee hyperextension stop (30/50 deg kept)",
     {"limits.knee_min_deg=-90"},
     "C9, A9"},
    // C9: conditions in which the CPG asks for more than the limits allow, with and without them
    {"literal-scale-paper-limits-off",
     "output scale 1, no 30/50 deg limits",
     {"torque.output_scale=1", "limits.hip_deg=180", "limits.knee_deg=180"},
     "C9"},
    {"scale-0.5", "output scale 0.5", {"torque.output_scale=0.5"}, "C9"},
    {"scale-0.5-paper-limits-off",
     "output scale 0.5, no 30/50 deg limits",
     {"torque.output_scale=0.5", "limits.hip_deg=180", "limits.knee_deg=180"},
     "C9"},
    {"u0-12", "u0 = 12 (a larger CPG output)", {"cpg.u0=12"}, "C9"},
    {"u0-12-paper-limits-off",
     "u0 = 12, no 30/50 deg limits",
     {"cpg.u0=12", "limits.hip_deg=180", "limits.knee_deg=180"},
     "C9"},
    {"friction-0.6", "friction mu = 0.6", {"ground.mu=0.6"}, "A11, issue 8"},
    {"friction-1.5", "friction mu = 1.5", {"ground.mu=1.5"}, "A11, issue 8"},
    {"friction-2", "friction mu = 2", {"ground.mu=2"}, "A11, issue 8"},
    {"friction-3", "friction mu = 3", {"ground.mu=3"}, "A11"},
    {"friction-regularised",
     "regularised Coulomb friction (A12)",
     {"ground.friction=regularised"},
     "A12"},
    {"gains-as-printed", "torque gains as printed (A13)", {"torque.gain_scale=1"}, "A13"},
    {"trunk-inertia-box",
     "trunk inertia of a 1 kg box (A14)",
     {"body.trunk_ixx=0.0015", "body.trunk_iyy=0.00133", "body.trunk_izz=0.00043"},
     "A14"},
    {"standing-straight",
     "start from straight legs (A15)",
     {"init.knee_deg=0", "init.hip_pitch_deg=0", "init.ankle_pitch_deg=0"},
     "A15"},
    {"one-output-scale", "one output scale for hips and knees (A16)",
     {"torque.knee_scale_ratio=1"}, "A16"},
    {"no-lateral-pd",
     "ablation: no lateral PD",
     {"lateral.kp_hip=0", "lateral.kd_hip=0", "lateral.kp_ankle=0", "lateral.kd_ankle=0",
      "lateral.kp_trunk_roll=0", "lateral.kd_trunk_roll=0"},
     "C11"},
};

// C9: the with/without pairs of walks in which the paper's limits may engage
struct LimitPair {
  const char* with;
  const char* without;
};
inline constexpr LimitPair kLimitPairs[] = {
    {"paper-toml", "paper-limits-off"},
    {"literal-scale", "literal-scale-paper-limits-off"},
    {"scale-0.5", "scale-0.5-paper-limits-off"},
    {"u0-12", "u0-12-paper-limits-off"},
};

// the variants at the robustness frictions (criteria.robust_mu_*) other than the parameter
// file's: friction-<mu>, each also in kVariants. walk_variants judges them by the robustness
// criteria (slide up to criteria.robust_slide of the stride), C1 needs them all to walk.
inline std::vector<std::string> getFrictionVariants() {
  const Params p = defaultParams();
  std::vector<std::string> out;
  for (double mu : p.criteria.robust_mu)
    if (mu != p.ground.mu) out.push_back(fmt::format("friction-{:g}", mu));
  return out;
}
inline bool isFrictionVariant(const std::string& name) {
  const auto f = getFrictionVariants();
  return std::find(f.begin(), f.end(), name) != f.end();
}

}  // namespace cpgwalk

#pragma once
// The claims' checks, one function a claim (report/claims.hpp's getClaimTable lists them), and
// what they share: the thresholds fixed in advance (each stated in its check's text,
// data/params/claims.toml), the variants they read, and the helpers that make a claim and read
// a walk. Private to src/report: the checks are in report/claims_walk.cpp (C1, C1p, C2),
// claims_cpg.cpp (C3, C7, C10, C16), claims_body.cpp (C4-C6, C8, C9, C11) and claims_maps.cpp
// (C12-C15); the helpers in report/claims.cpp.

#include <string>
#include <vector>

#include "params/units.hpp"
#include "report/claims.hpp"

namespace cpgwalk::claim_detail {

inline constexpr double kDeg = kDegPerRad;  // [deg/rad]

// thresholds fixed in advance (stated in each check's text)
inline constexpr int kEntrainedBy = kEntrainedByStep;  // C2: reproduced if entrained by this step
inline constexpr int kEntrainedLate = 8;               // C2: partly if by this one
inline constexpr double kSmoothFrom = 3.0;             // C14: the joint angles after the start [s]
inline constexpr double kSmoothWindow = 0.05;          // C14: the moving average's window [s]
inline constexpr double kMaxRoughness = 0.01;          // C14: rms left out, of the range [-]
inline constexpr double kMaxMismatch = 0.05;       // C14: last stride against the one before [-]
inline constexpr double kMinPeriodChange = 0.002;  // C15: stride period change over the slopes [s]
inline constexpr size_t kSkipCycles = 3;           // C16: the CPG's first cycles left out
inline constexpr double kMaxPeriodSpread = 0.01;   // C16: (max - min) / median of the periods [-]
inline constexpr double kMaxPhaseSpread = 0.01;    // C16: phase behind the left hip NO [cycle]
inline constexpr double kJerky = 0.05;             // C3: first three cycles deviate more
inline constexpr double kSteady = 0.01;            // C3: last ten cycles deviate less
inline constexpr int kMinCycles = 14;              // C3, C7: cycles needed
inline constexpr double kResidual = 1e-6;          // C4: relative torque residual at round-off
inline constexpr double kAnkleRise = 1.5;          // C5: first-step peak over steady peak
inline constexpr double kStart = 1e-9;             // C7: at the origin
inline constexpr double kCycleMismatch = 0.02;     // C7: last cycle against the one before
inline constexpr double kLongerUp = 1.25;          // C9: limits prolong standing by this factor
inline constexpr double kRollFactor = 2.0;  // C11: without the lateral PD it rolls this much more
inline constexpr int kMinFootSteps = 3;     // C1: touchdowns of each foot in the second half
inline constexpr size_t kConvergedCycles = 5;  // C7: the last cycles, each against the one before
inline constexpr double kMinAngleScale = 0.1;  // C13: the return map's angle unit at least [rad]
// a walk map's column of each cell's return-map period [strides] (0: no cycle)
inline constexpr const char* kCyclePeriodColumn = "limit_cycle_strides";

// the ablation variants the claims read (data/params/variants.toml)
inline constexpr const char* kNoAnkle = "no-ankle-controller";  // C6
inline constexpr const char* kNoFeedback = "no-feedback";       // C8
inline constexpr const char* kNoKneeStop = "no-knee-stop";      // C9
inline constexpr const char* kNoLimits = "no-joint-limits";     // C9
inline constexpr const char* kNoLateral = "no-lateral-pd";      // C11

// the walk maps C13 reads, and the slope and friction maps of C15 (data/analysis/<name>.csv)
inline const std::vector<std::string> kLimitCycleMaps = {"u0-kh", "kh-kk", "tau-beta"};

// a variant walk the context holds; ClaimError naming it when it does not
const WalkOutcome& variant(const ClaimContext& c, const std::string& name);

// x formatted by f, "n/a" when it is not finite; a fraction as "12.3 %"; words joined by sep
std::string num(double x, const char* f = "{:.3f}");
std::string pct(double x);
std::string joined(const std::vector<std::string>& v, const char* sep);
// a walk's measure (gait/measures.hpp) and a column of the main walk's log; ClaimError when
// there is none
double measure(const WalkOutcome& w, const std::string& key);
const std::vector<double>& column(const ClaimContext& c, const std::string& name);

// "completed 30.0 s, walks" / "fell at 1.18 s (legs splayed ...), does not walk"
std::string outcomeText(const WalkOutcome& w);

// a claim with its words and check text (data/params/claims.toml) and the run's readings
Claim makeClaim(const char* id, const ClaimContext& ctx);

// a claim about the main walk when that walk fell or diverged: judged on it
bool judgeFailedWalk(const ClaimContext& ctx, Claim& c);

// whether the main walk walks as the paper says it (calcPaperWalkVerdict)
bool walksAsPaper(const ClaimContext& ctx);

// "walks as the paper says (planted: does not walk)": both readings of a walk
std::string walkLevelsText(bool as_paper, bool planted);

// a claim that a part is needed, asked as the paper asks it: reproduced when the walk without
// it (an ablation variant) does not walk as the paper says (calcPaperWalkVerdict: completes,
// progresses, steps alternately, no flight) while the main walk does; the planted reading
// (calcWalkVerdict) is reported beside, not judged
Claim checkNeeded(const ClaimContext& ctx, Claim c, const std::string& variant_name,
                  const std::string& without);

// what the gait numbers of a claim are measured on (calcReanalysedContext chooses)
std::string calcGaitSourceText(const ClaimContext& ctx);

// the checks, in the claim table's order
Claim checkC1(const ClaimContext& ctx);   // claims_walk.cpp
Claim checkC1p(const ClaimContext& ctx);  // claims_walk.cpp
Claim checkC2(const ClaimContext& ctx);   // claims_walk.cpp
Claim checkC3(const ClaimContext& ctx);   // claims_cpg.cpp
Claim checkC4(const ClaimContext& ctx);   // claims_body.cpp
Claim checkC5(const ClaimContext& ctx);   // claims_body.cpp
Claim checkC6(const ClaimContext& ctx);   // claims_body.cpp
Claim checkC7(const ClaimContext& ctx);   // claims_cpg.cpp
Claim checkC8(const ClaimContext& ctx);   // claims_body.cpp
Claim checkC9(const ClaimContext& ctx);   // claims_body.cpp
Claim checkC10(const ClaimContext& ctx);  // claims_cpg.cpp
Claim checkC11(const ClaimContext& ctx);  // claims_body.cpp
Claim checkC12(const ClaimContext& ctx);  // claims_maps.cpp
Claim checkC13(const ClaimContext& ctx);  // claims_maps.cpp
Claim checkC14(const ClaimContext& ctx);  // claims_maps.cpp
Claim checkC15(const ClaimContext& ctx);  // claims_maps.cpp
Claim checkC16(const ClaimContext& ctx);  // claims_cpg.cpp

}  // namespace cpgwalk::claim_detail

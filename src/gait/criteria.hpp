#pragma once
// What "walks" means in cpgwalk (the planted-walk criteria), and the search objective built on it.
//
// Over the second half of a run that completed (flight and roll: over the whole run), with the
// limits of the parameter file's [criteria] keys named in brackets:
//   forward speed >= [min_speed]; both feet unloaded in < [max_flight] of the samples (no
//   hopping, running); lateral drift < [max_drift] of the distance; |trunk roll| < [max_roll_deg];
//   planted: no airborne gap over analysis.max_gap inside any stance and no scuff of a swing
//     foot (the planted-walk criteria's "one loaded contact per stance": shorter flickers of the
//     contact are counted as loaded contacts and reported, not judged);
//   slide: the 90th percentile of the per-stance loaded slide <= [max_slide] of the stride;
//   clearance: the 10th percentile of the swing clearance >= [min_clearance];
//   at least [min_stances] stances (a robot that stands still has none).
// Robustness (the planted-walk criteria): the same parameters meet these over robust_duration_s at
// each friction of robust_mu, with slide <= robust_slide_ratio of the stride there (search_walk
// checks its finalists so; tests/test_walk.cpp checks the chosen walk at every one). A gait that
// meets them at one friction value only is not a walk. Every limit is a key of the parameter
// file's [criteria] section (Params::criteria).

#include <string>
#include <vector>

#include "gait/gait.hpp"
#include "params/params.hpp"

namespace cpgwalk {

// the criteria at a robustness friction: slide up to robust_slide_ratio
WalkCriteria calcRobustCriteria(const WalkCriteria& c);
// The one rule of which criteria judge a walk with parameters p (judgeWalk, every caller):
// p.criteria, except at a robustness friction (criteria.robust_mu_*) other than the package
// parameter file's ground.mu, where they are calcRobustCriteria(p.criteria) (slide up to
// criteria.robust_slide). A friction outside robust_mu_* is judged by p.criteria.
WalkCriteria calcJudgingCriteria(const Params& p);
// whether p's friction is one of the robustness frictions other than the package file's
bool isRobustnessFriction(const Params& p);

// one criterion: what was measured, against what, and whether it holds
struct CriterionCheck {
  std::string name;       // "speed", "flight", ...
  double measured = 0.0;  // in the unit of `text`
  double threshold = 0.0;
  bool pass = false;
  std::string text;  // "speed 0.21 m/s >= 0.1"
};

struct WalkVerdict {
  bool completed = false;
  std::vector<CriterionCheck> checks;  // in a fixed order
  bool walks() const;
  // whether the check of that name passes (false for an unknown name)
  bool passes(const std::string& name) const;
  // the names of the failed checks ("completed" first), comma-separated; "" when it walks
  std::string failed() const;
};

WalkVerdict calcWalkVerdict(const GaitSummary& g, bool completed, const WalkCriteria& c);

// "Walks continuously" as the paper says it (C1's first level, the ladder's admissible walks):
// completed; speed >= [paper_min_speed]; flight < [max_flight]; at least [min_stances] stances;
// steps alternately (a clean stride period: the later touchdowns alternate feet within
// analysis.stride_spread, gait/cadence.hpp); lifts its swing feet (10th percentile of the swing
// clearance >= [paper_min_clearance]: a foot dragged along the ground takes no step); does not
// skate (each stance slides at most [paper_max_slide] of a step, the median distance between
// consecutive touchdowns of the two feet, 90th percentile), hop (at most [paper_max_hops]
// in-stance airborne gaps per stance) nor drag its swing feet (at most [paper_max_scuffs]
// touches of a swing foot per stance). No drift or roll limit.
WalkVerdict calcPaperWalkVerdict(const GaitSummary& g, bool completed, const WalkCriteria& c);

// How far a walk climbs the two levels, higher is better (the ladder's objective):
//   [0, 1)  fell: t_end / duration;
//   (1, 2)  completed, not a paper-level walk: 1 + 1 / (1 + shortfalls of calcPaperWalkVerdict);
//   (2, 3)  a paper-level walk without planted feet: 2 + 1 / (1 + shortfalls of calcWalkVerdict);
//   [3, 4]  planted (calcWalkVerdict walks): 3 + the margins of calcWalkScore.
double calcLadderScore(const GaitSummary& g, bool completed, double t_end, double duration,
                       const WalkCriteria& c);
// A planted walk (`score` >= 3) kept at level 3 only when planted at every robustness friction
// too (`passed` of `total`, the planted-walk criteria's robustness, as paper.toml's walk is
// judged): else 2.95 + 0.04 passed / total (level 2, above every other level-2 score but those
// within 0.05 of 3). Scores below 3 are returned unchanged.
double calcRobustLadderScore(double score, int passed, int total);
// the level of a ladder score: 0 fell, 1 completed, 2 walks as the paper says, 3 planted
int getLadderLevel(double score);

// Search objective, higher is better: t_end / duration (< 1) for a walk that fell;
// 1 + 1 / (1 + penalties) (in (1, 2)) for one that completed but misses a criterion, each
// criterion adding its shortfall relative to its threshold; for a walk that meets them all
// 2 + 0.5 (speed margin up to twice the threshold) + 0.25 (1 - slide ratio / its limit)
// + 0.25 (clearance margin up to twice the threshold), in [2, 3].
double calcWalkScore(const GaitSummary& g, bool completed, double t_end, double duration,
                     const WalkCriteria& c);

}  // namespace cpgwalk

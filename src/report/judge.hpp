#pragma once
// Every claim judged on one parameter set, in process: the main walk (a log row every
// sim.log_every, as data/walk.csv), every walk variant on it (data/params/variants.toml, as
// walk_variants), the CPG under both readings of its time constants (as cpg_time_constants),
// then evaluateClaims over that context. The ladder judges each rung and each population walk
// so, each on its own walks; for the parameter file itself it gives the verdicts of
// paper/claims.md (which make figures computes from the written files instead).

#include <vector>

#include "report/claims.hpp"
#include "report/outcomes.hpp"

namespace cpgwalk {

struct JudgeOptions {
  double walk_duration = 60.0;     // [s] the main walk
  double variant_duration = 30.0;  // [s] each variant
  int threads = 2;                 // parallel variant walks
  bool all_variants = true;        // every variant, or only those the claims read
};

struct Judgement {
  WalkOutcome main;             // the main walk's outcome ("main")
  bool walks_as_paper = false;  // the main walk meets calcPaperWalkVerdict
  bool planted = false;         // ... and calcWalkVerdict
  std::vector<Claim> claims;    // evaluateClaims, in getClaimTable()'s order
};

Judgement judgeClaims(const Params& p, const JudgeOptions& o);

}  // namespace cpgwalk

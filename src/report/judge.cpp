#include "report/judge.hpp"

#include <algorithm>

#include "cpg/summary.hpp"
#include "gait/criteria.hpp"
#include "gait/walk_result.hpp"
#include "io/table.hpp"
#include "report/variant_runs.hpp"

namespace cpgwalk {

namespace {
// cpg_time_constants' run: 8 s of each reading
constexpr double kCpgDuration = 8.0;  // [s]
// walk_variants' log interval
constexpr double kVariantLogEvery = 0.01;  // [s]
}  // namespace

Judgement judgeClaims(const Params& p, const JudgeOptions& o) {
  Judgement j;
  WalkResult r;
  {
    WalkOptions wo(p);
    wo.duration = o.walk_duration;
    r = runWalk(p, wo);
  }
  j.main = WalkOutcome{"main", "", {}, "", outcomeName(r.outcome), r.reason, r.t_end, false, {}};
  const DataTable log = DataTable::parse(r.log.str(), "main walk");
  SampleGait sample;  // what the claims measure on every sample
  sample.present = true;
  sample.no_up_crossings = r.no_up_crossings;
  sample.gait = r.gait;
  sample.samples = std::move(r.samples);  // the gait record: the claims measure on every sample
  r = WalkResult{};

  std::vector<Variant> variants;
  const std::vector<std::string> needed = getClaimVariants();
  for (const auto& v : getVariants())
    if (o.all_variants || std::find(needed.begin(), needed.end(), v.name) != needed.end())
      variants.push_back(v);
  const std::vector<Params> vp = calcVariantParams(p, variants);
  const std::vector<WalkResult> vr =
      runVariantWalks(vp, o.variant_duration, kVariantLogEvery, o.threads);
  std::vector<WalkOutcome> outcomes;
  for (size_t i = 0; i < variants.size(); ++i)
    outcomes.push_back(calcVariantOutcome(variants[i], p, vp[i], vr[i]));

  const ClaimContext ctx = makeClaimContext(
      p, log, j.main, outcomes, calcTimeConstantReadings(p.cpg, kCpgDuration, p.sim.cpg_dt),
      std::move(sample));
  j.walks_as_paper = calcPaperWalkVerdict(ctx.gait, j.main.completed(), p.criteria).walks();
  j.planted = ctx.criteria.walks();
  j.main.walks = j.planted;
  j.claims = evaluateClaims(ctx);
  return j;
}

}  // namespace cpgwalk

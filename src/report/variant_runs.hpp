#pragma once
// The walk variants (data/params/variants.toml) walked on a parameter set, and each walk's
// outcome as the claims read it: the one place that turns a variant's walk into a WalkOutcome
// (walk_variants writes them, the ladder judges every rung and population walk with them).
//
// A variant walks `duration` s from standing with base + its sets, a log row every `log_every`
// s. It walks when it meets the walking criteria: at a robustness friction (friction-<mu>) the
// robustness criteria (slide up to criteria.robust_slide), else the variant's own. Its limit
// use is measured against the base's limits (the paper's 30/50 deg).

#include <vector>

#include "gait/walk_result.hpp"
#include "report/outcomes.hpp"
#include "report/variants.hpp"

namespace cpgwalk {

// every variant's parameters: base with its sets
std::vector<Params> calcVariantParams(const Params& base, const std::vector<Variant>& variants);

// every variant's walk, in parallel on `threads` threads (one Walker each); walk i pushed by
// pushes[i] where given
std::vector<WalkResult> runVariantWalks(const std::vector<Params>& params, double duration,
                                        double log_every, int threads,
                                        const std::vector<TrunkPush>& pushes = {});

// the outcome of variant v (parameters vp, walk r) on the base parameters
WalkOutcome calcVariantOutcome(const Variant& v, const Params& base, const Params& vp,
                               const WalkResult& r);

}  // namespace cpgwalk

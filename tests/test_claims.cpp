// The claim checks: computed from data, able to fail, and never silently skipped.
#include <catch2/catch.hpp>

#include "report/claims.hpp"
#include "sim/walker.hpp"

using namespace cpgwalk;

namespace {

// a 12 s walk of the parameter file, read back as `make figures` reads its log
const DataTable& shortWalk() {
  static const DataTable table = [] {
    const Params p = defaultParams();
    Walker w(p);
    WalkOptions o(p);
    o.duration = 12.0;
    const WalkResult r = w.run(o);
    return DataTable::parse(r.log.str(), "12 s walk");
  }();
  return table;
}

ClaimInputs inputs(bool feedback_variant_walks) {
  ClaimInputs in;
  in.walk = &shortWalk();
  in.walk_completed = true;
  const VariantRow walking = {{"completed", 1},
                              {"t_end", 30},
                              {"speed_mps", 0.2},
                              {"walks", 1},
                              {"max_abs_trunk_roll_deg", 1.0},
                              {"distance_m", 6},
                              {"steps", 90}};
  VariantRow fallen = walking;
  fallen["completed"] = 0;
  fallen["walks"] = 0;
  fallen["t_end"] = 1.0;
  for (const char* n : {"no-ankle-controller", "no-joint-limits", "literal-scale", "no-lateral-pd"})
    in.variants[n] = fallen;
  in.variants["no-feedback"] = feedback_variant_walks ? walking : fallen;
  in.cpg_readings = {{{"tau_s", 0.1},
                      {"tau_adapt_s", 0.15},
                      {"condition_w_ef_min", 1.667},
                      {"isolated_inside_region", 1},
                      {"network_oscillates", 1},
                      {"network_period_s", 0.88}},
                     {{"tau_s", 0.15},
                      {"tau_adapt_s", 0.1},
                      {"condition_w_ef_min", 2.5},
                      {"isolated_inside_region", 0},
                      {"network_oscillates", 1},
                      {"network_period_s", 0.56}}};
  return in;
}

const Claim& find(const std::vector<Claim>& cs, const std::string& id) {
  for (const auto& c : cs)
    if (c.id == id) return c;
  throw std::runtime_error("no claim " + id);
}

}  // namespace

TEST_CASE("every claim C1-C12 gets a check and a verdict from the data") {
  const auto claims = evaluateClaims(inputs(false));
  REQUIRE(claims.size() == 12);
  for (const auto& c : claims) {
    INFO(c.id << ": " << c.measured);
    CHECK_FALSE(c.check.empty());
    CHECK_FALSE(c.measured.empty());
  }
  CHECK(find(claims, "C7").verdict == Verdict::kReproduced);  // the walk settles on a cycle
  CHECK(find(claims, "C12").verdict == Verdict::kReported);
}

TEST_CASE("a claim check can fail: feedback is not essential if the robot walks without it") {
  CHECK(find(evaluateClaims(inputs(false)), "C8").verdict == Verdict::kReproduced);
  CHECK(find(evaluateClaims(inputs(true)), "C8").verdict == Verdict::kNotReproduced);
  ClaimInputs in = inputs(false);
  in.walk_completed = false;  // a walk that fell does not reproduce C1
  CHECK(find(evaluateClaims(in), "C1").verdict == Verdict::kNotReproduced);
}

TEST_CASE("a check that cannot be computed is an error, not a verdict") {
  ClaimInputs in = inputs(false);
  in.variants.erase("no-feedback");
  CHECK_THROWS_AS(evaluateClaims(in), ClaimError);
  in = inputs(false);
  in.cpg_readings.clear();
  CHECK_THROWS_AS(evaluateClaims(in), ClaimError);
  in = inputs(false);
  in.walk = nullptr;
  CHECK_THROWS_AS(evaluateClaims(in), ClaimError);
}

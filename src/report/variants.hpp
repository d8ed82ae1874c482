#pragma once
// The variants of the walk run by walk_variants and judged by claims: the parameter file plus a
// few overrides each (paper/ambiguities.md for the readings, the ablations' list). The
// list lives in data/params/variants.toml, embedded at build time and parsed by getVariants().

#include <string>
#include <string_view>
#include <vector>

namespace cpgwalk {

struct Variant {
  std::string name;               // file-name part
  std::string label;              // legend
  std::vector<std::string> sets;  // `section.key=value` overrides of the parameter file
  std::string about;              // the ambiguity entry or the claim it bears on
};

// C9: a with/without pair of walks in which the paper's limits may engage
struct LimitPair {
  std::string with, without;  // names of variants
};

struct VariantList {
  std::vector<Variant> variants;       // in the file's order: the order of every output
  std::vector<LimitPair> limit_pairs;  // likewise
};

// Parses a variants file's text ([[variant]] tables of name, label, sets, about;
// [[limit_pair]] tables of with, without) and validates it: unique names that can be part of a
// file name, every variant's sets applied cleanly to defaultParams() as `--set` would, pairs
// naming variants. Throws ParamError, one line naming `source`, the key, the value and what
// is allowed.
VariantList parseVariantText(const std::string& text, const std::string& source);

// the text of data/params/variants.toml, embedded at build time
std::string_view getVariantsToml();

// data/params/variants.toml as embedded, parsed once (throws ParamError if it is invalid)
const std::vector<Variant>& getVariants();
const std::vector<LimitPair>& getLimitPairs();

// the variant of that name; throws ParamError naming the variants
const Variant& getVariant(const std::string& name);

// the variants at the robustness frictions (criteria.robust_mu_*) other than the parameter
// file's: friction-<mu>, each also in getVariants(). walk_variants judges them by the
// robustness criteria (slide up to criteria.robust_slide of the stride), C1 needs them all to
// walk.
std::vector<std::string> getFrictionVariants();

}  // namespace cpgwalk

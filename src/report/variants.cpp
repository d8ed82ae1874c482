#include "report/variants.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <set>
#include <utility>

#include "cpgwalk/variants_toml.hpp"
#include "params/params.hpp"
#include "params/toml_reader.hpp"
#include "params/toml_text.hpp"

namespace cpgwalk {
VariantList parseVariantText(const std::string& text, const std::string& source) {
  const toml::table doc = parseTomlText(text, source);
  for (auto&& [k, v] : doc)
    if (k != "variant" && k != "limit_pair")
      throw ParamError(
          fmt::format("{}: {} = {}: unknown key (allowed: [[variant]], [[limit_pair]])", source,
                      k.str(), calcNodeText(v)));
  VariantList list;
  std::set<std::string> names, folded;  // as written, and in lower case (file names)
  const Params base = defaultParams();
  const auto variants = getTablesOf(doc, "variant", source);
  for (size_t i = 0; i < variants.size(); ++i) {
    const TableReader r(source, "variant", *variants[i], int(i),
                        {"name", "label", "sets", "about"});
    Variant v{r.getString("name", checkFileNamePart), r.getString("label"), r.getStrings("sets"),
              r.getString("about")};
    std::string lower = v.name;
    for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (!names.insert(v.name).second || !folded.insert(lower).second)
      r.fail("name", r.textOf("name"),
             "must be unique, also ignoring case (an earlier variant has it)");
    Params p = base;
    try {
      applyOverrides(p, v.sets);
    } catch (const ParamError& e) {
      r.fail("sets", r.textOf("sets"),
             fmt::format("must apply to the parameter file: {}", e.what()));
    }
    list.variants.push_back(std::move(v));
  }
  if (list.variants.empty())
    throw ParamError(fmt::format("{}: variant: must have at least one [[variant]] table", source));
  const auto pairs = getTablesOf(doc, "limit_pair", source);
  for (size_t i = 0; i < pairs.size(); ++i) {
    const TableReader r(source, "limit_pair", *pairs[i], int(i), {"with", "without"});
    LimitPair pair{r.getString("with"), r.getString("without")};
    for (const auto& [key, name] : {std::pair{"with", pair.with}, {"without", pair.without}})
      if (!names.count(name)) r.fail(key, r.textOf(key), "must name a [[variant]] of the file");
    if (pair.without == pair.with)
      r.fail("without", r.textOf("without"), "must name another variant than with");
    for (const auto& earlier : list.limit_pairs)
      if (earlier.with == pair.with && earlier.without == pair.without)
        r.fail("with", r.textOf("with"), "must not repeat an earlier pair");
    list.limit_pairs.push_back(std::move(pair));
  }
  return list;
}

std::string_view getVariantsToml() {
  return kVariantsTomlText;
}

namespace {
const VariantList& builtinVariants() {
  static const VariantList list =
      parseVariantText(std::string(getVariantsToml()), "data/params/variants.toml (built in)");
  return list;
}
}  // namespace

const std::vector<Variant>& getVariants() {
  return builtinVariants().variants;
}

const std::vector<LimitPair>& getLimitPairs() {
  return builtinVariants().limit_pairs;
}

const Variant& getVariant(const std::string& name) {
  const auto& all = getVariants();
  const auto it =
      std::find_if(all.begin(), all.end(), [&](const Variant& v) { return v.name == name; });
  if (it != all.end()) return *it;
  std::string names;
  for (const auto& v : all) names += (names.empty() ? "" : ", ") + v.name;
  throw ParamError(fmt::format("variant '{}': no such variant (variants: {})", name, names));
}

std::vector<std::string> getFrictionVariants() {
  const Params p = defaultParams();
  std::vector<std::string> out;
  for (double mu : p.criteria.robust_mu)
    if (mu != p.ground.mu) out.push_back(fmt::format("friction-{:g}", mu));
  return out;
}

}  // namespace cpgwalk

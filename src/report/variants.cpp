#include "report/variants.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>
#include <utility>

#include "cpgwalk/variants_toml.hpp"
#include "params/params.hpp"
#include "params/toml_text.hpp"

namespace cpgwalk {
namespace {

// a node as written in the file, on one line
std::string nodeText(const toml::node& n) {
  std::ostringstream os;
  n.visit([&os](auto&& v) { os << v; });
  std::string s = os.str();
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

// reads the tables of one [[kind]] array, each with exactly `keys`
class TableReader {
 public:
  TableReader(const std::string& source, const std::string& kind, const toml::table& tbl,
              size_t index, std::vector<std::string> keys)
      : where_(fmt::format("{}:{}: {}[{}]", source, tbl.source().begin.line, kind, index + 1)),
        tbl_(tbl),
        keys_(std::move(keys)) {
    for (auto&& [k, v] : tbl)
      if (std::find(keys_.begin(), keys_.end(), std::string(k.str())) == keys_.end())
        fail(std::string(k.str()), nodeText(v), "unknown key (keys: " + keyList() + ")");
  }

  // a key that must be a string; `allowed` checks it ("" when fine, else what is allowed)
  std::string getString(const std::string& key,
                        std::string (*allowed)(const std::string&) = nullptr) const {
    const toml::node* n = tbl_.get(key);
    if (!n) fail(key, "(missing)", "must be given (keys: " + keyList() + ")");
    const auto* s = n->as_string();
    if (!s) fail(key, nodeText(*n), "must be a string");
    if (allowed)
      if (const std::string e = allowed(s->get()); !e.empty()) fail(key, nodeText(*n), e);
    return s->get();
  }

  std::vector<std::string> getStrings(const std::string& key) const {
    const toml::node* n = tbl_.get(key);
    if (!n) fail(key, "(missing)", "must be given, [] for none (keys: " + keyList() + ")");
    const auto* a = n->as_array();
    if (!a || !std::all_of(a->begin(), a->end(), [](auto&& e) { return e.is_string(); }))
      fail(key, nodeText(*n), "must be an array of strings");
    std::vector<std::string> out;
    for (auto&& e : *a) out.push_back(e.as_string()->get());
    return out;
  }

  // the value of a key as written
  std::string textOf(const std::string& key) const { return nodeText(*tbl_.get(key)); }

  [[noreturn]] void fail(const std::string& key, const std::string& value,
                         const std::string& why) const {
    throw ParamError(fmt::format("{}: {} = {}: {}", where_, key, value, why));
  }

 private:
  std::string keyList() const {
    std::string out;
    for (const auto& k : keys_) out += (out.empty() ? "" : ", ") + k;
    return out;
  }
  std::string where_;
  const toml::table& tbl_;
  std::vector<std::string> keys_;
};

// a name becomes part of a file name: data/walk-variant-<name>.csv
std::string checkName(const std::string& name) {
  const bool ok = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
  });
  return ok ? "" : "must be a non-empty name of letters, digits, '-', '_' and '.'";
}

// the tables of the array `kind` (none when absent)
std::vector<const toml::table*> tablesOf(const toml::table& doc, const std::string& kind,
                                         const std::string& source) {
  std::vector<const toml::table*> out;
  const toml::node* n = doc.get(kind);
  if (!n) return out;
  const auto* a = n->as_array();
  if (!a || !std::all_of(a->begin(), a->end(), [](auto&& e) { return e.is_table(); }))
    throw ParamError(
        fmt::format("{}: {} = {}: must be [[{}]] tables", source, kind, nodeText(*n), kind));
  for (auto&& e : *a) out.push_back(e.as_table());
  return out;
}

}  // namespace

VariantList parseVariantText(const std::string& text, const std::string& source) {
  const toml::table doc = parseTomlText(text, source);
  for (auto&& [k, v] : doc)
    if (k != "variant" && k != "limit_pair")
      throw ParamError(
          fmt::format("{}: {} = {}: unknown key (allowed: [[variant]], [[limit_pair]])", source,
                      k.str(), nodeText(v)));
  VariantList list;
  std::set<std::string> names, folded;  // as written, and in lower case (file names)
  const Params base = defaultParams();
  const auto variants = tablesOf(doc, "variant", source);
  for (size_t i = 0; i < variants.size(); ++i) {
    const TableReader r(source, "variant", *variants[i], i, {"name", "label", "sets", "about"});
    Variant v{r.getString("name", checkName), r.getString("label"), r.getStrings("sets"),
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
  const auto pairs = tablesOf(doc, "limit_pair", source);
  for (size_t i = 0; i < pairs.size(); ++i) {
    const TableReader r(source, "limit_pair", *pairs[i], i, {"with", "without"});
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

bool isFrictionVariant(const std::string& name) {
  const auto f = getFrictionVariants();
  return std::find(f.begin(), f.end(), name) != f.end();
}

}  // namespace cpgwalk

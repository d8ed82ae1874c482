#include "params/toml_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <utility>

namespace cpgwalk {

std::string calcNodeText(const toml::node& n) {
  std::ostringstream os;
  n.visit([&os](auto&& v) { os << v; });
  std::string s = os.str();
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

std::string checkFileNamePart(const std::string& name) {
  const bool ok = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
  });
  return ok ? "" : "must be a non-empty name of letters, digits, '-', '_' and '.'";
}

std::vector<const toml::table*> getTablesOf(const toml::table& doc, const std::string& kind,
                                            const std::string& source) {
  std::vector<const toml::table*> out;
  const toml::node* n = doc.get(kind);
  if (!n) return out;
  const auto* a = n->as_array();
  if (!a || !std::all_of(a->begin(), a->end(), [](auto&& e) { return e.is_table(); }))
    throw ParamError(
        fmt::format("{}: {} = {}: must be [[{}]] tables", source, kind, calcNodeText(*n), kind));
  for (auto&& e : *a) out.push_back(e.as_table());
  return out;
}

TableReader::TableReader(const std::string& source, const std::string& kind, const toml::table& tbl,
                         int index, std::vector<std::string> keys)
    : source_(source),
      where_(index < 0
                 ? fmt::format("{}:{}: [{}]", source, tbl.source().begin.line, kind)
                 : fmt::format("{}:{}: {}[{}]", source, tbl.source().begin.line, kind, index + 1)),
      tbl_(tbl),
      keys_(std::move(keys)) {
  for (auto&& [k, v] : tbl)
    if (std::find(keys_.begin(), keys_.end(), std::string(k.str())) == keys_.end())
      fail(std::string(k.str()), calcNodeText(v), "unknown key (keys: " + keyList() + ")");
}

const toml::node& TableReader::need(const std::string& key, const char* what) const {
  const toml::node* n = tbl_.get(key);
  if (!n) fail(key, "(missing)", fmt::format("must be given: {} (keys: {})", what, keyList()));
  return *n;
}

std::string TableReader::getString(const std::string& key,
                                   std::string (*allowed)(const std::string&)) const {
  const toml::node& n = need(key, "a string");
  const auto* s = n.as_string();
  if (!s) fail(key, calcNodeText(n), "must be a string");
  if (allowed)
    if (const std::string e = allowed(s->get()); !e.empty()) fail(key, calcNodeText(n), e);
  return s->get();
}

std::vector<std::string> TableReader::getStrings(const std::string& key) const {
  const toml::node& n = need(key, "an array of strings, [] for none");
  const auto* a = n.as_array();
  if (!a || !std::all_of(a->begin(), a->end(), [](auto&& e) { return e.is_string(); }))
    fail(key, calcNodeText(n), "must be an array of strings");
  std::vector<std::string> out;
  for (auto&& e : *a) out.push_back(e.as_string()->get());
  return out;
}

double TableReader::getNumber(const std::string& key, double lo, double hi) const {
  const toml::node& n = need(key, "a number");
  const std::optional<double> v =
      n.is_integer() ? std::optional<double>(double(*n.value<int64_t>())) : n.value<double>();
  if (!v || !std::isfinite(*v) || *v < lo || *v > hi)
    fail(key, calcNodeText(n), fmt::format("must be a number in [{}, {}]", lo, hi));
  return *v;
}

long long TableReader::getInteger(const std::string& key, long long lo, long long hi) const {
  const toml::node& n = need(key, "an integer");
  const auto v = n.value_exact<int64_t>();
  if (!n.is_integer() || !v || *v < lo || *v > hi)
    fail(key, calcNodeText(n), fmt::format("must be an integer in [{}, {}]", lo, hi));
  return *v;
}

bool TableReader::getBool(const std::string& key) const {
  const toml::node& n = need(key, "true or false");
  if (!n.is_boolean()) fail(key, calcNodeText(n), "must be true or false");
  return *n.value<bool>();
}

std::vector<TableReader> TableReader::getTables(const std::string& key,
                                                std::vector<std::string> keys) const {
  const toml::node& n = need(key, "an array of tables");
  const auto* a = n.as_array();
  if (!a || a->empty() || !std::all_of(a->begin(), a->end(), [](auto&& e) { return e.is_table(); }))
    fail(key, calcNodeText(n), "must be a non-empty array of { ... } tables");
  std::vector<TableReader> out;
  int i = 0;
  for (auto&& e : *a)
    out.emplace_back(source_, where_.substr(where_.rfind(": ") + 2) + "." + key, *e.as_table(), i++,
                     keys);
  return out;
}

void TableReader::fail(const std::string& key, const std::string& value,
                       const std::string& why) const {
  throw ParamError(fmt::format("{}: {} = {}: {}", where_, key, value, why));
}

std::string TableReader::keyList() const {
  std::string out;
  for (const auto& k : keys_) out += (out.empty() ? "" : ", ") + k;
  return out;
}

}  // namespace cpgwalk

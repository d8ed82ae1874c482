#pragma once
// Reading the package's own TOML data files (data/params/variants.toml, data/params/ladder.toml)
// table by table, with one-line errors `source:line: kind[index]: key = value: what is allowed`
// (ParamError). A table may hold only the keys it is read with.

#include <toml++/toml.h>

#include <string>
#include <vector>

#include "params/params.hpp"

namespace cpgwalk {

// a node as written in the file, on one line
std::string calcNodeText(const toml::node& n);

// "" for a name that can be part of a file name (letters, digits, '-', '_', '.'), else what
// is allowed
std::string checkFileNamePart(const std::string& name);

// the tables of the array `kind` of `doc` (none when absent); throws ParamError when `kind` is
// not an array of tables
std::vector<const toml::table*> getTablesOf(const toml::table& doc, const std::string& kind,
                                            const std::string& source);

// reads one table of a [[kind]] array (or a [kind] table: index < 0), each with only `keys`
class TableReader {
 public:
  TableReader(const std::string& source, const std::string& kind, const toml::table& tbl, int index,
              std::vector<std::string> keys);

  bool has(const std::string& key) const { return tbl_.get(key) != nullptr; }
  // a key that must be a string; `allowed` checks it ("" when fine, else what is allowed)
  std::string getString(const std::string& key,
                        std::string (*allowed)(const std::string&) = nullptr) const;
  // an array of strings; [] allowed
  std::vector<std::string> getStrings(const std::string& key) const;
  // a finite number in [lo, hi] (an integer is read as a number)
  double getNumber(const std::string& key, double lo, double hi) const;
  // an integer in [lo, hi]
  long long getInteger(const std::string& key, long long lo, long long hi) const;
  bool getBool(const std::string& key) const;
  // an array of inline tables, each read by its own TableReader named `key[i]`
  std::vector<TableReader> getTables(const std::string& key, std::vector<std::string> keys) const;

  // the value of a key as written
  std::string textOf(const std::string& key) const { return calcNodeText(*tbl_.get(key)); }
  // where the table is: "source:line: kind[index]"
  const std::string& where() const { return where_; }

  [[noreturn]] void fail(const std::string& key, const std::string& value,
                         const std::string& why) const;

 private:
  const toml::node& need(const std::string& key, const char* what) const;
  std::string keyList() const;
  std::string source_;
  std::string where_;
  const toml::table& tbl_;
  std::vector<std::string> keys_;
};

}  // namespace cpgwalk

#pragma once
// TOML text parsed with the package's one-line syntax error: `source:line:column: TOML syntax
// error: why` (for data/params/paper.toml, a --params file and data/params/variants.toml).

#include <fmt/format.h>
#include <toml++/toml.h>

#include <string>

#include "params/params.hpp"

namespace cpgwalk {

// throws ParamError naming `source` and the place of the first syntax error
inline toml::table parseTomlText(const std::string& text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw ParamError(fmt::format("{}:{}:{}: TOML syntax error: {}", source, e.source().begin.line,
                                 e.source().begin.column, std::string(e.description())));
  }
}

}  // namespace cpgwalk

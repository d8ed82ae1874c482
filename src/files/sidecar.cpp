#include "files/sidecar.hpp"

#include <fmt/format.h>

#include <sstream>

#include "params/params.hpp"
#include "util/input.hpp"

namespace cpgwalk {

Sidecar parseSidecar(const std::string& text, const std::string& name) {
  Sidecar s;
  std::istringstream in(text);
  bool header = true, first = true;
  for (std::string line; std::getline(in, line); first = false) {
    if (header && line.rfind("# ", 0) == 0) {
      const auto value = [&](const char* key) {
        const std::string k = std::string("# ") + key + ": ";
        return line.rfind(k, 0) == 0 ? line.substr(k.size()) : std::string();
      };
      if (first && line.rfind("# written by cpgwalk ", 0) == 0) s.version = line.substr(21);
      for (auto [key, field] : {std::pair{"command", &s.command},
                                {"output", &s.output},
                                {"rerun", &s.rerun},
                                {"outcome", &s.outcome}})
        if (field->empty()) *field = value(key);
      continue;
    }
    header = false;
    if (line == kUnitsComment) break;
    s.parameters += line + "\n";
  }
  while (s.parameters.size() > 1 && s.parameters.substr(s.parameters.size() - 2) == "\n\n")
    s.parameters.pop_back();
  toml::table doc;
  try {
    doc = toml::parse(text, name);
  } catch (const toml::parse_error& err) {
    throw InputError(fmt::format("{}:{}: not a sidecar: {}", name, err.source().begin.line,
                                 std::string(err.description())));
  }
  if (const toml::table* units = doc[kUnitsSection].as_table())
    for (auto&& [column, unit] : *units)
      if (const auto u = unit.value<std::string>()) s.units[std::string(column.str())] = *u;
  return s;
}

Sidecar readSidecar(const std::filesystem::path& path) {
  return parseSidecar(readInputText(path, "sidecar"), path.string());
}

}  // namespace cpgwalk

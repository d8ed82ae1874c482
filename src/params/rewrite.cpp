#include "params/rewrite.hpp"

#include <fmt/format.h>

#include <set>
#include <sstream>

#include "params/params.hpp"

namespace cpgwalk {

std::string rewriteParamText(const std::string& text,
                             const std::map<std::string, RewriteValue>& values,
                             const std::string& marker, const std::string& marker_text) {
  std::istringstream in(text);
  std::string out, section, line;
  std::set<std::string> done;
  bool marker_written = false;
  while (std::getline(in, line)) {
    if (!marker.empty() && line.rfind(marker, 0) == 0) {
      if (!marker_written) {
        std::istringstream mt(marker_text);
        for (std::string m; std::getline(mt, m);) out += marker + " " + m + "\n";
        marker_written = true;
      }
      continue;
    }
    if (!line.empty() && line[0] == '[') {
      section = line.substr(1, line.find(']') - 1);
    } else if (const auto eq = line.find('='); eq != std::string::npos && line[0] != '#') {
      std::string name = line.substr(0, eq);
      name.erase(name.find_last_not_of(' ') + 1);
      const auto it = values.find(section + "." + name);
      if (it != values.end()) {
        out += fmt::format("{} = {}  # {}\n", name, it->second.value, it->second.comment);
        done.insert(it->first);
        continue;
      }
    }
    out += line + "\n";
  }
  for (const auto& [key, v] : values)
    if (!done.count(key))
      throw ParamError(fmt::format("cannot write {}: the parameter file has no such line", key));
  return out;
}

}  // namespace cpgwalk

#pragma once
// Writing values back into a parameter file, its comments kept (the search writes its result
// into data/params/paper.toml itself: nothing is copied by hand).

#include <map>
#include <string>

namespace cpgwalk {

// Replaces, in the TOML text of a parameter file, the value of each `section.key` of `values`
// (file units, as TOML text) and that line's comment by `# [unit] note`, and every line that
// starts with `marker` by `marker` + ` ` + `marker_text` (lines of a multi-line text each get
// the marker). Throws ParamError naming a key that the text does not have.
struct RewriteValue {
  std::string value;  // TOML text, e.g. "0.25"
  std::string comment;  // the new comment, without "#"
};
std::string rewriteParamText(const std::string& text,
                             const std::map<std::string, RewriteValue>& values,
                             const std::string& marker, const std::string& marker_text);

}  // namespace cpgwalk

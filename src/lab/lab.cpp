#include "lab/lab.hpp"

#include <fmt/format.h>

#include <type_traits>

#include "cpgwalk/lab_module_js.hpp"
#include "cpgwalk/lab_page_html.hpp"
#include "view/viewer.hpp"

namespace cpgwalk {

namespace {

// The lab's sliders: the key and the slider's span (file units). A value given outside the
// span (--params, --set, the query string) widens it; the key's bounds (visitParams) are
// checked by the module.
struct LabSlider {
  const char* key;
  const char* label;
  double min, max;
};
constexpr LabSlider kSliders[] = {
    {"cpg.u0", "u0", 0.5, 10.0},        {"cpg.beta", "beta", 0.0, 6.0},
    {"cpg.tau", "tau", 0.02, 0.5},      {"cpg.tau_adapt", "tau'", 0.02, 1.0},
    {"cpg.w_ef", "w_ef", 0.0, 6.0},     {"cpg.w_lr", "w_lr", 0.0, 6.0},
    {"cpg.w_rl", "w_rl", 0.0, 6.0},     {"cpg.w_hk", "w_hk", 0.0, 4.0},
    {"cpg.w_kh", "w_kh", 0.0, 4.0},     {"feedback.k_h", "k_h", 0.0, 30.0},
    {"feedback.k_k", "k_k", 0.0, 30.0},
};

// every key of p in file units as a JSON object (a choice: the index of its word, a boolean:
// 0 or 1), what the page hands the module key by key (lab_set)
std::string valuesJson(const Params& p) {
  std::string out = "{";
  visitParams(p, [&](const std::string& key, const Bounds& b, const auto& field) {
    using T = std::remove_cv_t<std::remove_reference_t<decltype(field)>>;
    double v = 0.0;
    if constexpr (std::is_enum_v<T> || std::is_same_v<T, bool> || std::is_same_v<T, int>)
      v = double(int(field));
    else
      v = field / b.scale;
    out += fmt::format("{}{}:{}", out.size() > 1 ? "," : "", makeJsonString(key), v);
  });
  return out + "}";
}

std::string slidersJson() {
  std::string out = "[";
  for (const auto& s : kSliders) {
    const KeyDoc& doc = getKeyDoc(s.key);
    out +=
        fmt::format("{}{{\"key\":{},\"label\":{},\"unit\":{},\"note\":{},\"min\":{},\"max\":{}}}",
                    out.size() > 1 ? "," : "", makeJsonString(s.key), makeJsonString(s.label),
                    makeJsonString(doc.unit), makeJsonString(doc.note), s.min, s.max);
  }
  return out + "]";
}

// the page (src/lab/lab.html, embedded at build time); @CONFIG@ and @MODULE@ are filled in by
// makeLabHtml
const char* const kPage = kLabPageHtml;

}  // namespace

bool hasLabModule() {
  return sizeof(kLabModuleJs) > 1;
}

std::string makeLabHtml(const Params& p, const LabOptions& o) {
  if (!hasLabModule())
    throw LabUnavailable(
        "lab: this cpgwalk was built without Emscripten: install it (apt-get install emscripten, "
        "or make deps as root), then configure and build again");
  const std::string module = kLabModuleJs;
  const std::string config =
      fmt::format("{{\"title\":{},\"duration\":{},\"values\":{},\"sliders\":{}}}",
                  makeJsonString(o.title), o.duration, valuesJson(p), slidersJson());
  std::string page = kPage;
  if (page.rfind(kLabPageStart, 0) != 0) throw std::logic_error("the lab page's start changed");
  replacePlaceholder(page, "@ERRORS@", kPageErrorScript);
  replacePlaceholder(page, "@CONFIG@", makeScriptSafe(config));
  replacePlaceholder(page, "@MODULE@", makeScriptSafe(module));
  return page;
}

}  // namespace cpgwalk

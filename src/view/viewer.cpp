#include "view/viewer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

#include "cpgwalk/page_errors_html.hpp"
#include "cpgwalk/viewer_page_html.hpp"
#include "files/output.hpp"
#include "params/units.hpp"

namespace cpgwalk {

namespace fs = std::filesystem;

namespace {

// the skeleton points the page draws (names of logcol::point)
std::vector<std::string> viewerPoints() {
  std::vector<std::string> pts = logcol::kTrunkPoints;
  for (const std::string s : {"l_", "r_"})
    for (const auto& n : logcol::kLegPoints) pts.push_back(s + n);
  return pts;
}

// a JSON array of column values at the chosen rows, `digits` after the point
std::string jsonArray(const std::vector<double>& x, const std::vector<size_t>& rows, int digits,
                      double scale = 1.0) {
  std::string out = "[";
  for (size_t i = 0; i < rows.size(); ++i) {
    const double v = x[rows[i]] * scale;
    out += (i ? "," : "") + (std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "null");
  }
  return out + "]";
}

// text safe in HTML, as an element's text or an attribute's value
std::string htmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

std::string readAsset(const fs::path& file) {
  if (!fs::exists(file))
    throw OutputError(
        fmt::format("{}: missing: cpgwalk view needs Debian's libjs-three (make deps installs it)",
                    file.string()));
  return readTextFile(file);
}

// the page (src/view/viewer.html, embedded at build time); @TITLE@, @KIND@, @HEADLINE@,
// @DETAIL@, @THREE@, @ORBIT@ and @RUN@ are filled in by makeViewerHtml
const char* const kPage = kViewerPageHtml;

}  // namespace

// src/view/page-errors.html, embedded at build time
const char* const kPageErrorScript = kPageErrorsHtml;

std::string makeScriptSafe(std::string s) {
  for (size_t at = 0; (at = s.find("</", at)) != std::string::npos; at += 3)
    s.replace(at, 2, "<\\/");
  return s;
}

std::string makeJsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

void replacePlaceholder(std::string& page, const std::string& key, const std::string& value) {
  const size_t at = page.find(key);
  page.replace(at, key.size(), value);
}

fs::path getThreeJsDir() {
  const char* env = std::getenv("CPGWALK_THREE_DIR");
  return env && *env ? fs::path(env) : fs::path("/usr/share/javascript/three");
}

std::string makeViewerHtml(const RunLog& log, const ViewerOptions& o) {
  if (!log.isWalk())
    throw OutputError(fmt::format("{}: not a walk log (cpgwalk walk --out): nothing to view",
                                  log.path().string()));
  const auto pts = viewerPoints();
  std::vector<std::string> need = {logcol::q("l_hip_pitch"), logcol::q("r_hip_pitch"),
                                   logcol::normalForce("l"), logcol::normalForce("r")};
  for (const char* n : kOscNames) need.push_back(logcol::thetaHat(n));
  for (const auto& p : pts)
    for (char a : {'x', 'y', 'z'}) need.push_back(logcol::point(p, a));
  log.require(need);
  const fs::path dir = getThreeJsDir();
  const std::string three = readAsset(dir / "three.min.js");
  const std::string orbit = readAsset(dir / "examples/js/controls/OrbitControls.js");

  // the embedded frames: every frame_dt of the log
  const auto& t = log.time();
  std::vector<size_t> rows;
  for (double tf = t.front(); tf <= t.back() + 1e-9; tf += o.frame_dt) {
    const size_t k = log.rowAt(tf);
    if (rows.empty() || k != rows.back()) rows.push_back(k);
  }
  std::string run = "{\"title\":" + makeJsonString(o.title) +
                    ",\"name\":" + makeJsonString(o.run_name) +
                    fmt::format(",\"contact_force\":{}", formatNumber(o.contact_force)) +
                    ",\"t\":" + jsonArray(t, rows, 4) + ",\"pts\":{";
  for (size_t i = 0; i < pts.size(); ++i) {
    const auto &x = log.col(logcol::point(pts[i], 'x')), &y = log.col(logcol::point(pts[i], 'y')),
               &z = log.col(logcol::point(pts[i], 'z'));
    run += (i ? ",\"" : "\"") + pts[i] + "\":[";
    for (size_t r = 0; r < rows.size(); ++r)
      for (const auto* c : {&x, &y, &z})  // JSON has no NaN: a value that is not finite is null
        run += (r || c != &x ? "," : "") +
               (std::isfinite((*c)[rows[r]]) ? fmt::format("{:.4f}", (*c)[rows[r]]) : "null");
    run += "]";
  }
  const double deg = kDegPerRad;
  run += "},\"hip_l\":" + jsonArray(log.col(logcol::q("l_hip_pitch")), rows, 2, deg) +
         ",\"hip_r\":" + jsonArray(log.col(logcol::q("r_hip_pitch")), rows, 2, deg) +
         ",\"fn_l\":" + jsonArray(log.col(logcol::normalForce("l")), rows, 2) +
         ",\"fn_r\":" + jsonArray(log.col(logcol::normalForce("r")), rows, 2);
  for (const char* n : kOscNames)
    run += fmt::format(",\"th_{}\":", n) + jsonArray(log.col(logcol::thetaHat(n)), rows, 3);
  run += "}";

  std::string page = kPage;
  replacePlaceholder(page, "@ERRORS@", kPageErrorScript);
  replacePlaceholder(page, "@TITLE@",
                     htmlEscape(o.outcome.headline + " - " + o.run_name + " - cpgwalk view"));
  replacePlaceholder(page, "@KIND@", htmlEscape(o.outcome.kind));
  replacePlaceholder(page, "@HEADLINE@", htmlEscape(o.outcome.headline));
  replacePlaceholder(page, "@DETAIL@", htmlEscape(o.outcome.detail));
  replacePlaceholder(page, "@THREE@", makeScriptSafe(three));
  replacePlaceholder(page, "@ORBIT@", makeScriptSafe(orbit));
  replacePlaceholder(page, "@RUN@", makeScriptSafe(run));
  return page;
}

}  // namespace cpgwalk

// The CPG lab (`cpgwalk lab`): the page runs the package's CPG code compiled to WebAssembly in
// headless Chromium (no software WebGL: a 2D canvas and wasm only) and shows the network period
// that the native `cpgwalk cpg --summary` prints for the same parameters, digit for digit, with
// the page's values and with a slider's value set by the query string. Registered only when the
// build found Emscripten (tests/CMakeLists.txt).
#include <catch2/catch.hpp>
#include <filesystem>
#include <regex>
#include <string>

#include "chromium.hpp"
#include "cli_runner.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kTmp = fs::path(CPGWALK_TEST_TMP) / "lab";

using clitest::slurp;
const auto& sh = clitest::shellStatus;

// the first group of `pattern` in `text` ("" when it does not match)
std::string find(const std::string& text, const std::string& pattern) {
  std::smatch m;
  return std::regex_search(text, m, std::regex(pattern)) ? m[1].str() : "";
}

// `cpgwalk cpg --summary ARGS`: the network period and Matsuoka's prediction, as printed (into
// `name`.txt: ctest runs the test cases at once)
struct NativePeriods {
  std::string network, matsuoka;
};
NativePeriods nativeSummary(const std::string& args, const std::string& name) {
  const fs::path out = kTmp / (name + ".txt");
  REQUIRE(sh(std::string(CPGWALK_BINARY) + " cpg --summary " + args + " >" + out.string()) == 0);
  const std::string text = slurp(out);
  NativePeriods n;
  n.network = find(text, "network period ([0-9.]+) s beside");
  n.matsuoka = find(text, "Matsuoka's prediction ([0-9.]+) s");
  REQUIRE(!n.network.empty());
  REQUIRE(!n.matsuoka.empty());
  return n;
}

// the page opened with `query`: its DOM after the scripts ran
std::string openLab(const fs::path& html, const std::string& query) {
  const fs::path dom = fs::path(html).replace_extension(".dom.html");
  REQUIRE(clitest::runChromium(kTmp, "file://" + fs::absolute(html).string() + query, "--dump-dom",
                               dom, false) == 0);
  return slurp(dom);
}

std::string element(const std::string& dom, const std::string& id) {
  return find(dom, "id=\"" + id + "\"[^>]*>([^<]*)<");
}

}  // namespace

TEST_CASE("the lab page shows the period of cpgwalk cpg --summary, computed in WebAssembly") {
  fs::create_directories(kTmp);
  const fs::path html = kTmp / "lab.html";
  REQUIRE(sh(std::string(CPGWALK_BINARY) + " lab --out " + html.string() + " >/dev/null") == 0);
  const std::string page = slurp(html);
  // self-contained: the module's wasm inlined as base64, nothing fetched
  CHECK(page.find("src=\"http") == std::string::npos);
  CHECK(page.find("<script src") == std::string::npos);
  CHECK(page.find("data:application/octet-stream;base64,") != std::string::npos);
  // the same inputs, the same bytes
  const fs::path again = kTmp / "lab-again.html";
  REQUIRE(sh(std::string(CPGWALK_BINARY) + " lab --out " + again.string() + " >/dev/null") == 0);
  CHECK(slurp(again) == page);

  const NativePeriods native = nativeSummary("", "summary");
  const std::string dom = openLab(html, "");
  INFO("title: " << find(dom, "<title>([^<]*)</title>"));
  CHECK(find(dom, "<title>([^<]*)</title>") == "cpgwalk lab ok period=" + native.network);
  CHECK(element(dom, "period") == native.network);
  CHECK(element(dom, "matsuoka-period") == native.matsuoka);
  // Table II: 1 + tau/tau' = 1.6667 < w_ef = 2 < 1 + beta = 4
  CHECK(element(dom, "region-min") == "1.6667");
  CHECK(element(dom, "region-max") == "4.0000");
}

TEST_CASE("a slider's value from the query string changes the lab's period as --set does") {
  fs::create_directories(kTmp);
  const fs::path html = kTmp / "lab-tau.html";
  REQUIRE(sh(std::string(CPGWALK_BINARY) + " lab --out " + html.string() + " >/dev/null") == 0);
  const NativePeriods base = nativeSummary("", "summary-base");
  const NativePeriods slow = nativeSummary("--set cpg.tau=0.13", "summary-tau");
  // the period grows with tau (Matsuoka: both time constants set it)
  REQUIRE(std::stod(slow.network) > std::stod(base.network));
  const std::string dom = openLab(html, "?cpg.tau=0.13");
  CHECK(element(dom, "period") == slow.network);
  CHECK(element(dom, "matsuoka-period") == slow.matsuoka);
}

TEST_CASE("the lab's page says which key of the query string is bad") {
  fs::create_directories(kTmp);
  const fs::path html = kTmp / "lab-bad.html";
  REQUIRE(sh(std::string(CPGWALK_BINARY) + " lab --out " + html.string() + " >/dev/null") == 0);
  const std::string dom = openLab(html, "?cpg.tau=-1");
  CHECK(find(dom, "<title>([^<]*)</title>").rfind("ERROR: cpg.tau = -1", 0) == 0);
}

// The CPG lab (`cpgwalk lab`): the page runs the package's CPG code compiled to WebAssembly in
// headless Chromium (no software WebGL: a 2D canvas and wasm only) and shows the network period
// that the native `cpgwalk cpg --summary` prints for the same parameters, digit for digit, with
// the page's values and with a slider's value set by the query string. The lab's C API, compiled
// natively into this test, runs the page's values live: the period of the summary without
// feedback, another with the stand-in feedback. Registered only when the build found Emscripten
// (tests/CMakeLists.txt).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "chromium.hpp"
#include "cli_runner.hpp"

namespace fs = std::filesystem;

// the lab's C API (src/lab/wasm/lab_api.cpp), compiled natively into this test too
extern "C" {
int lab_set(const char* key, double value);
int lab_ready();
const char* lab_summary(double duration);
void lab_reset();
int lab_advance(int samples, int feedback, double window);
double lab_live_period();
}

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
                               dom) == 0);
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
  // its own page is written again; a file it did not write only with --force
  REQUIRE(sh(std::string(CPGWALK_BINARY) + " lab --out " + again.string() + " >/dev/null") == 0);
  const fs::path notes = kTmp / "lab-notes.html";
  std::ofstream(notes) << "my notes\n";
  CHECK(sh(std::string(CPGWALK_BINARY) + " lab --out " + notes.string() + " 2>/dev/null") == 2);
  CHECK(slurp(notes) == "my notes\n");
  REQUIRE(sh(std::string(CPGWALK_BINARY) + " lab --out " + notes.string() +
             " --force >/dev/null") == 0);
  CHECK(slurp(notes) == page);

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
  // the header says what changed, and the link shares it
  CHECK_THAT(element(dom, "about"), Catch::Contains("changed here: --set cpg.tau=0.13"));
  CHECK(find(dom, "id=\"share\" href=\"([^\"]*)\"") == "?cpg.tau=0.13");
}

TEST_CASE("the lab shows the summary's phase lags, one oscillator alone, no period outside") {
  fs::create_directories(kTmp);
  const fs::path html = kTmp / "lab-lags.html";
  REQUIRE(sh(std::string(CPGWALK_BINARY) + " lab --out " + html.string() + " >/dev/null") == 0);
  // the lags `cpgwalk cpg --summary` prints for lk, rh, rk
  const fs::path txt = kTmp / "summary-lags.txt";
  REQUIRE(sh(std::string(CPGWALK_BINARY) + " cpg --summary >" + txt.string()) == 0);
  const std::string native = slurp(txt);
  const std::string dom = openLab(html, "");
  for (const char* no : {"lk", "rh", "rk"})
    CHECK(element(dom, std::string("lag-") + no) ==
          find(native, std::string("\n") + no + " +yes +[0-9.]+ +[0-9.]+ +([0-9.]+)"));
  CHECK(element(dom, "lag-rh") == "0.500");
  // one oscillator: the cross weights zero, the period of one NO alone
  const NativePeriods alone = nativeSummary(
      "--set cpg.w_lr=0 --set cpg.w_rl=0 --set cpg.w_hk=0 --set cpg.w_kh=0", "summary-alone");
  const std::string one = openLab(html, "?single=1");
  CHECK(element(one, "period") == alone.network);
  CHECK_THAT(element(one, "about"), Catch::Contains("one oscillator"));
  CHECK(find(one, "id=\"share\" href=\"([^\"]*)\"") == "?single=1");
  // below Matsuoka's region there is no oscillation, and no predicted period
  CHECK(element(openLab(html, "?cpg.w_ef=1.5"), "matsuoka-period") == "none");
}

TEST_CASE("the lab's page says which key of the query string is bad") {
  fs::create_directories(kTmp);
  const fs::path html = kTmp / "lab-bad.html";
  REQUIRE(sh(std::string(CPGWALK_BINARY) + " lab --out " + html.string() + " >/dev/null") == 0);
  const std::string dom = openLab(html, "?cpg.tau=-1");
  CHECK(find(dom, "<title>([^<]*)</title>").rfind("ERROR: cpg.tau = -1", 0) == 0);
}

TEST_CASE("the lab's live run has the summary's period, and its stand-in feedback changes it") {
  fs::create_directories(kTmp);
  const fs::path html = kTmp / "lab-live.html";
  REQUIRE(sh(std::string(CPGWALK_BINARY) + " lab --out " + html.string() + " >/dev/null") == 0);
  // every value the page hands the module, as the page does
  const std::string page = slurp(html);
  const std::string values = find(page, "\"values\":\\{([^}]*)\\}");
  const std::regex pair("\"([^\"]+)\":([-+.eE0-9]+)");
  int n = 0;
  for (auto it = std::sregex_iterator(values.begin(), values.end(), pair);
       it != std::sregex_iterator(); ++it, ++n)
    REQUIRE(lab_set((*it)[1].str().c_str(), std::stod((*it)[2].str())) == 1);
  REQUIRE(lab_ready() == 1);
  const std::string summary = lab_summary(10.0);
  const std::string period = find(summary, "\"period\":\"([0-9.]+)\"");
  REQUIRE(period == nativeSummary("", "summary-live").network);
  // 12 s of controller samples (sim.ts) without feedback: the left hip NO's period over the last
  // 5 s is the network's
  const auto run = [](int feedback) {
    lab_reset();
    for (int k = 0; k < 2400; ++k) REQUIRE(lab_advance(10, feedback, 10.0) == 1);
    return lab_live_period();
  };
  CHECK(run(0) == Approx(std::stod(period)).margin(5e-4));
  // the stand-in (each joint on its reference, the stretch reflex of eqs. 4-5 at the file's
  // k_h, k_k) feeds each NO its own output: it still oscillates, faster
  const double fed = run(1);
  INFO("stand-in period " << fed << " s");
  CHECK(fed < 0.9 * std::stod(period));
  CHECK(fed > 0.5 * std::stod(period));
}

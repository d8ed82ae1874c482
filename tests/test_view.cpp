// The browser view of a walk (`cpgwalk view`) in plain headless Chromium (no GPU, no
// --enable-unsafe-swiftshader): the page draws without a JavaScript error, with WebGL if the
// browser gives it and else (--disable-webgl, as a browser without WebGL) in the 2D fallback,
// whose screenshot shows both legs and the ground marks every 10 cm. The banner says the outcome
// the run's summary records, or "outcome unknown" without one; the keys step frames and change
// the speed. A page with a broken script must be reported as broken.
#include <fmt/format.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "chromium.hpp"
#include "cli_runner.hpp"
#include "png_pixels.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kTmp = fs::path(CPGWALK_TEST_TMP) / "view";
const uint32_t kLeft = 0x0072B2, kRight = 0xD55E00, kMark = 0x8C6D46;
// the view is the window (1200 x 800) less the side panel (360 px) and the control bar (56 px)
const int kViewW = 1200 - 360, kViewH = 800 - 56;

using clitest::slurp;
const auto& sh = clitest::shellStatus;

// headless Chromium (tests/chromium.hpp), `flags` more flags
int chromium(const std::string& url, const std::string& what, const fs::path& out,
             const std::string& flags = "") {
  return clitest::runChromium(kTmp, url, what, out, flags);
}

// the text between `open` and the next `close` in `s` ("" if none)
std::string between(const std::string& s, const std::string& open, const std::string& close) {
  const size_t a = s.find(open);
  if (a == std::string::npos) return "";
  const size_t b = s.find(close, a + open.size());
  return b == std::string::npos ? "" : s.substr(a + open.size(), b - a - open.size());
}
std::string title(const std::string& dom) {
  return between(dom, "<title>", "</title>");
}
// a body attribute of the dumped DOM, e.g. data-drawn
std::string bodyAttr(const std::string& dom, const std::string& name) {
  return between(between(dom, "<body", ">"), name + "=\"", "\"");
}

const fs::path kLog = kTmp / "walk.csv", kSummary = kTmp / "walk.json";

// the view of a 3 s walk (its log and its summary beside it)
void makeView(const fs::path& html, const std::string& more = "") {
  if (!fs::exists(kLog) || !fs::exists(kSummary))
    REQUIRE(sh(std::string(CPGWALK_BINARY) + " walk --duration 3 --quiet --out " + kLog.string() +
               " --summary " + kSummary.string() + " >/dev/null") == 0);
  REQUIRE(sh(std::string(CPGWALK_BINARY) + " view --force " + kLog.string() + " --out " +
             html.string() + more + " >/dev/null") == 0);
}

// the mark-coloured runs along the row with the most of them, in the view
int countMarksAcross(const pngtest::Image& img) {
  int best = 0;
  for (int y = 0; y < std::min(kViewH, img.height); ++y) {
    int runs = 0;
    bool in = false;
    for (int x = 0; x < std::min(kViewW, img.width); ++x) {
      const uint8_t* p = img.at(x, y);
      const bool m = std::abs(p[0] - int(kMark >> 16)) <= 24 &&
                     std::abs(p[1] - int(kMark >> 8 & 0xff)) <= 24 &&
                     std::abs(p[2] - int(kMark & 0xff)) <= 24;
      runs += m && !in;
      in = m;
    }
    best = std::max(best, runs);
  }
  return best;
}

}  // namespace

TEST_CASE("the view draws in plain headless Chromium without a JavaScript error", "[slow]") {
  fs::create_directories(kTmp);
  const fs::path html = kTmp / "walk.html";
  makeView(html);
  const std::string page = slurp(html);
  // self-contained: three.js inlined, nothing fetched
  CHECK(page.find("src=\"http") == std::string::npos);
  CHECK(page.find("THREE") != std::string::npos);

  const std::string url = "file://" + fs::absolute(html).string() + "#t=2.0";
  // with the browser's own WebGL (if any), and without WebGL: the 2D fallback
  for (const std::string flags : {"", "--disable-webgl"}) {
    INFO("chromium flags: " << flags);
    const fs::path dom = kTmp / "dom.html";
    REQUIRE(chromium(url, "--dump-dom", dom, flags) == 0);
    const std::string d = slurp(dom);
    INFO("page title: " << title(d));
    CHECK(title(d).rfind("ERROR", 0) != 0);
    CHECK(between(d, "<pre id=\"errors\">", "</pre>").empty());
    CHECK(bodyAttr(d, "data-drawn") == "t=2.000");
    CHECK(bodyAttr(d, "data-playing") == "no");
    const std::string renderer = bodyAttr(d, "data-renderer");
    INFO("renderer: " << renderer);
    if (!flags.empty())
      CHECK(renderer == "2d");
    else
      CHECK((renderer == "webgl" || renderer == "2d"));

    const fs::path shot = kTmp / "shot.png";
    fs::remove(shot);
    REQUIRE(chromium(url, "--screenshot=" + shot.string(), kTmp / "shot.out", flags) == 0);
    const auto img = pngtest::readPng(shot.string());
    REQUIRE(img.width == 1200);
    const int left = pngtest::countColour(img, kLeft, kViewW, kViewH);
    const int right = pngtest::countColour(img, kRight, kViewW, kViewH);
    const int marks = countMarksAcross(img);
    INFO("left-leg pixels " << left << ", right-leg pixels " << right
                            << ", ground marks across one row " << marks);
    CHECK(left > 300);
    CHECK(right > 300);
    // marks every 10 cm: at least 6 across the view (it shows about a metre of ground)
    CHECK(marks >= 6);
  }
}

TEST_CASE("the banner and the title give the outcome the run's summary records") {
  fs::create_directories(kTmp);
  const fs::path html = kTmp / "banner.html";
  makeView(html);
  const auto j = nlohmann::json::parse(slurp(kSummary));
  const std::string outcome = j.at("outcome");
  const bool walks = j.at("walks");
  const std::string expect =
      outcome == "completed" ? (walks ? "walks" : "completed") : outcome + " at t = ";
  const std::string page = slurp(html);
  const std::string headline = between(page, "<div id=\"headline\">", "</div>");
  INFO("summary outcome " << outcome << ", walks " << walks << "; headline: " << headline);
  CHECK(headline.rfind(expect, 0) == 0);
  const std::string t = title(page);
  CHECK(t.rfind(headline, 0) == 0);
  CHECK(t.find(kLog.string()) != std::string::npos);
  const std::string detail = between(page, "<div id=\"detail\">", "</div>");
  INFO("detail: " << detail);
  CHECK(detail.find(fmt::format("speed {:.3f} m/s", double(j.at("speed_mps")))) !=
        std::string::npos);
  CHECK(detail.find(fmt::format("distance {:.3f} m", double(j.at("distance_m")))) !=
        std::string::npos);

  SECTION("without a summary of the run the outcome is unknown") {
    const fs::path alone = kTmp / "alone.csv", out = kTmp / "alone.html";
    fs::copy_file(kLog, alone, fs::copy_options::overwrite_existing);
    fs::copy_file(kLog.string() + ".params.toml", alone.string() + ".params.toml",
                  fs::copy_options::overwrite_existing);
    REQUIRE(sh(std::string(CPGWALK_BINARY) + " view --force " + alone.string() + " --out " +
               out.string() + " >/dev/null") == 0);
    const std::string p = slurp(out);
    CHECK(between(p, "<div id=\"headline\">", "</div>") == "outcome unknown");
    CHECK(title(p).rfind("outcome unknown", 0) == 0);
    CHECK(between(p, "<div id=\"detail\">", "</div>").find("--summary") != std::string::npos);
  }
  SECTION("a summary of another run is refused with a one-line error") {
    const fs::path other = kTmp / "other.json", out = kTmp / "other.html", err = kTmp / "other.err";
    fs::copy_file(kSummary, other, fs::copy_options::overwrite_existing);
    std::string side = slurp(kSummary.string() + ".params.toml");
    const size_t at = side.find("\nu0 = ");
    REQUIRE(at != std::string::npos);
    side.insert(at + 6, "1");  // another tonic input: another run
    std::ofstream(other.string() + ".params.toml") << side;
    fs::remove(out);
    CHECK(sh(std::string(CPGWALK_BINARY) + " view --force " + kLog.string() + " --summary " +
             other.string() + " --out " + out.string() + " >/dev/null 2>" + err.string()) != 0);
    const std::string e = slurp(err);
    INFO("stderr: " << e);
    CHECK(e.find(other.string()) != std::string::npos);
    CHECK(std::count(e.begin(), e.end(), '\n') == 1);
    CHECK(!fs::exists(out));
  }
}

TEST_CASE("the banner of a walk that falls says when") {
  fs::create_directories(kTmp);
  // without the ankle posture controller the robot falls within half a second
  const fs::path log = kTmp / "fall.csv", summary = kTmp / "fall.json", html = kTmp / "fall.html";
  REQUIRE(sh(std::string(CPGWALK_BINARY) +
             " walk --duration 3 --quiet --set ankle.kp1=0 --set ankle.kd=0 --set ankle.kp2=0 "
             "--set ankle.kd2=0 --out " +
             log.string() + " --summary " + summary.string() + " >/dev/null") == 0);
  REQUIRE(sh(std::string(CPGWALK_BINARY) + " view --force " + log.string() + " --out " +
             html.string() + " >/dev/null") == 0);
  const auto j = nlohmann::json::parse(slurp(summary));
  REQUIRE(j.at("outcome") == "fell");
  const std::string headline = between(slurp(html), "<div id=\"headline\">", "</div>");
  INFO("headline: " << headline);
  CHECK(headline == fmt::format("fell at t = {:.3f} s", double(j.at("t_end"))));
}

TEST_CASE("the keys step frames, change the speed and play") {
  fs::create_directories(kTmp);
  const fs::path html = kTmp / "walk.html", keyed = kTmp / "keys.html";
  makeView(html);
  std::string page = slurp(html);
  // the keys pressed once the page has drawn: 3 frames forward, 1 back, speed up twice and
  // down once, then space
  const std::string press =
      "<script>function press(k) { document.dispatchEvent(new KeyboardEvent('keydown', "
      "{ key: k, bubbles: true })); }"
      "['ArrowRight', 'ArrowRight', 'ArrowRight', 'ArrowLeft', '+', '+', '-'].forEach(press);"
      "document.body.setAttribute('data-after-keys', document.body.getAttribute('data-drawn'));"
      "press(' ');</script>";
  const size_t at = page.rfind("</body>");
  REQUIRE(at != std::string::npos);
  page.insert(at, press);
  std::ofstream(keyed) << page;
  const fs::path dom = kTmp / "keys-dom.html";
  REQUIRE(chromium("file://" + fs::absolute(keyed).string() + "#t=2.0", "--dump-dom", dom) == 0);
  const std::string d = slurp(dom);
  INFO("page title: " << title(d));
  CHECK(bodyAttr(d, "data-after-keys") == "t=2.040");  // frames every 0.02 s
  CHECK(bodyAttr(d, "data-speed") == "2");
  CHECK(bodyAttr(d, "data-playing") == "yes");
  CHECK(title(d).rfind("ERROR", 0) != 0);
}

TEST_CASE("a script error in the page is caught and reported in its title") {
  fs::create_directories(kTmp);
  const fs::path html = kTmp / "walk.html", broken = kTmp / "broken.html";
  makeView(html);
  std::string page = slurp(html);
  const size_t at = page.find("var N = RUN.t.length;");
  REQUIRE(at != std::string::npos);
  page.replace(at, 21, "var N = RUN.nosuch.length;");
  std::ofstream(broken) << page;
  const fs::path dom = kTmp / "broken-dom.html";
  REQUIRE(chromium("file://" + fs::absolute(broken).string(), "--dump-dom", dom) == 0);
  const std::string t = title(slurp(dom));
  INFO("page title: " << t);
  CHECK(t.rfind("ERROR", 0) == 0);
}

TEST_CASE("asked for the 2D views by view=2d, the page does not blame WebGL") {
  fs::create_directories(kTmp);
  const fs::path html = kTmp / "walk-2d.html";
  makeView(html);
  const fs::path dom = kTmp / "dom-2d.html";
  REQUIRE(chromium("file://" + fs::absolute(html).string() + "#view=2d", "--dump-dom", dom) == 0);
  const std::string d = slurp(dom);
  CHECK(bodyAttr(d, "data-renderer") == "2d");
  const std::string howto = between(d, "id=\"howto\">", "<");
  CHECK_THAT(howto, Catch::Contains("as #view=2d asks"));
  CHECK_THAT(howto, !Catch::Contains("not available"));
}

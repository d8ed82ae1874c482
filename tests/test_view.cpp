// The browser view of a walk (`cpgwalk view`): the page opens in headless Chromium without a
// JavaScript error, and a screenshot at t = 2 s shows the robot (pixels of both leg colours in
// the 3D view). A page with a broken script must be reported as broken.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "chromium.hpp"
#include "cli_runner.hpp"
#include "png_pixels.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kTmp = fs::path(CPGWALK_TEST_TMP) / "view";

using clitest::slurp;
const auto& sh = clitest::shellStatus;

int chromium(const std::string& url, const std::string& what, const fs::path& out) {
  return clitest::runChromium(kTmp, url, what, out, true);
}

std::string title(const std::string& dom) {
  const size_t a = dom.find("<title>"), b = dom.find("</title>");
  return a == std::string::npos || b == std::string::npos ? "" : dom.substr(a + 7, b - a - 7);
}

void makeView(const fs::path& html) {
  const fs::path log = kTmp / "walk.csv";
  if (!fs::exists(log))
    REQUIRE(sh(std::string(CPGWALK_BINARY) + " walk --duration 3 --quiet --out " + log.string() +
               " >/dev/null") == 0);
  REQUIRE(sh(std::string(CPGWALK_BINARY) + " view " + log.string() + " --out " + html.string() +
             " >/dev/null") == 0);
}

}  // namespace

TEST_CASE("the view opens in Chromium without a JavaScript error and shows the robot") {
  fs::create_directories(kTmp);
  const fs::path html = kTmp / "walk.html";
  makeView(html);
  const std::string page = slurp(html);
  // self-contained: three.js inlined, nothing fetched
  CHECK(page.find("src=\"http") == std::string::npos);
  CHECK(page.find("THREE") != std::string::npos);

  const std::string url = "file://" + fs::absolute(html).string() + "#t=2.0";
  const fs::path dom = kTmp / "dom.html";
  REQUIRE(chromium(url, "--dump-dom", dom) == 0);
  const std::string t = title(slurp(dom));
  INFO("page title: " << t);
  CHECK(t == "cpgwalk view ok t=2.000");

  const fs::path shot = kTmp / "shot.png";
  fs::remove(shot);
  REQUIRE(chromium(url, "--screenshot=" + shot.string(), kTmp / "shot.out") == 0);
  const auto img = pngtest::readPng(shot.string());
  REQUIRE(img.width == 1200);
  // the 3D view is the window less the side panel (360 px) and the control bar (56 px)
  const int w = 1200 - 360, h = 800 - 56;
  const int left = pngtest::countColour(img, 0x0072B2, w, h);
  const int right = pngtest::countColour(img, 0xD55E00, w, h);
  const int background = pngtest::countColour(img, 0xF2F4F7, w, h, 4);
  INFO("left-leg pixels " << left << ", right-leg pixels " << right << ", background "
                          << background);
  CHECK(left > 300);
  CHECK(right > 300);
  CHECK(background < w * h * 0.95);  // not blank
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

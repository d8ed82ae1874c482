// Figures: PNGs wide enough for slides; a gnuplot error is reported and leaves no file behind.
#include <catch2/catch.hpp>
#include <filesystem>

#include "plot/figure.hpp"
#include "png_pixels.hpp"

using namespace cpgwalk;
namespace fs = std::filesystem;

TEST_CASE("a figure renders to PDF and PNG, a broken script throws and writes nothing") {
  const fs::path dir = fs::path(CPGWALK_TEST_TMP) / "plot";
  fs::create_directories(dir);
  renderFigure(dir, {"ok", "plot sin(x) title 'sin'\n", 3.0, 2.0});
  CHECK(fs::file_size(dir / "ok.png") > 1000);
  CHECK(fs::file_size(dir / "ok.pdf") > 1000);
  // PNGs for slides: at least 1600 px wide, whatever the figure's size in inches
  CHECK(pngtest::readPng((dir / "ok.png").string()).width >= 1600);
  CHECK_THROWS_AS(renderFigure(dir, {"broken", "plot nosuchfunction(x) title 'it's'\n"}),
                  PlotError);
  CHECK_FALSE(fs::exists(dir / "broken.pdf"));
  CHECK_FALSE(fs::exists(dir / "broken.png"));
  // gnuplot's exit status decides, not the words it prints
  renderFigure(dir, {"says", "print 'an error bar of 1 %'\nplot sin(x)\n", 3.0, 2.0});
  CHECK(fs::file_size(dir / "says.png") > 1000);
  for (const auto& e : fs::directory_iterator(dir))
    CHECK(e.path().filename().string().find(".tmp.") == std::string::npos);
}

#include "plot/figure.hpp"

#include <fmt/format.h>
#include <gnuplot-iostream.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "io/output.hpp"
#include "io/temp_file.hpp"

namespace cpgwalk {

namespace fs = std::filesystem;

std::string plotStyle() {
  return R"(set encoding utf8
set termoption enhanced
set datafile separator ','
set grid lc rgb '#d9d9d9' lw 0.6
set border lw 0.8
set tics out nomirror
set key opaque box lc rgb '#bbbbbb' samplen 2.5 spacing 1.1
set style line 1 lc rgb '#0072B2' lw 1.6
set style line 2 lc rgb '#D55E00' lw 1.6
set style line 3 lc rgb '#009E73' lw 1.6
set style line 4 lc rgb '#CC79A7' lw 1.6
set style line 5 lc rgb '#E69F00' lw 1.6
set style line 6 lc rgb '#56B4E9' lw 1.6
set style line 7 lc rgb '#000000' lw 1.2
set style line 8 lc rgb '#999999' lw 1.0 dt 2
)";
}

std::string gpQuote(const fs::path& p) {
  std::string s = p.string(), out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

namespace {

// runs one gnuplot process writing `target`; throws PlotError with gnuplot's errors
void renderOne(const fs::path& target, const std::string& terminal, const Figure& f) {
  checkOutputPath(target, "figure");
  fs::path tmp = target, log = target;
  tmp += fmt::format(".tmp.{}", ::getpid());
  log += fmt::format(".log.{}", ::getpid());
  fs::path status = target;
  status += fmt::format(".status.{}", ::getpid());
  // removed on every way out, a signal included (io/temp_file.hpp)
  TempPath tmp_guard(tmp), log_guard(log), status_guard(status);
  {
    // the shell records gnuplot's exit status: gnuplot-iostream does not report it
    Gnuplot gp("gnuplot 2>" + gpQuote(log) + "; echo $? >" + gpQuote(status));
    gp << terminal << "\nset output " << gpQuote(tmp) << "\n"
       << plotStyle() << f.script << "\nunset output\nexit\n";
  }  // the destructor closes the pipe and waits for gnuplot
  std::ifstream in(log);
  std::stringstream messages;
  messages << in.rdbuf();
  int exit_status = -1;
  std::ifstream(status) >> exit_status;
  std::error_code ec;
  fs::remove(log, ec);
  fs::remove(status, ec);
  const std::string text = messages.str();
  // gnuplot's exit status says whether it failed (its text may mention "error" harmlessly)
  const bool failed = exit_status != 0 || !fs::exists(tmp) || fs::file_size(tmp, ec) == 0;
  if (failed) {
    fs::remove(tmp, ec);
    throw PlotError(fmt::format("{}: gnuplot failed: {}", target.string(),
                                text.empty() ? std::string("no output") : text));
  }
  if (!text.empty()) fmt::print(stderr, "{}: gnuplot says: {}", target.string(), text);
  fs::rename(tmp, target, ec);
  if (ec)
    throw PlotError(
        fmt::format("{}: cannot rename into place ({})", target.string(), ec.message()));
  tmp_guard.release();
}

}  // namespace

// GIFs at kGifDensity px/in (a 6.4 in wide animation is 1280 px), the fonts and lines scaled
// with it from the 9 pt at 100 px/in they were drawn for; frames stored as their differences
// from the frame before (optimize), which keeps the file small
constexpr double kGifDensity = 200.0;  // [px/in]

void renderAnimation(const fs::path& dir, const Figure& f, int delay_cs) {
  const double scale = kGifDensity / 100.0;
  renderOne(dir / (f.stem + ".gif"),
            fmt::format("set terminal gif animate delay {} loop 0 optimize size {},{} font "
                        "'DejaVu Sans,9' fontscale {:g} linewidth {:g}",
                        delay_cs, int(f.width_in * kGifDensity), int(f.height_in * kGifDensity),
                        scale, scale),
            f);
}

namespace {

const char* const kFont = "font 'DejaVu Sans,9'";

std::string pdfTerminal(const Figure& f) {
  return fmt::format("set terminal pdfcairo size {}in,{}in {}", f.width_in, f.height_in, kFont);
}

// PNGs for slides: at least kPngMinWidth px wide, drawn as at 110 px/in and scaled up (fonts
// and lines with it), so that every PNG looks like its PDF
constexpr double kPngBaseDensity = 110.0;  // [px/in]
constexpr double kPngMinWidth = 1600.0;    // [px]

std::string pngTerminal(const Figure& f) {
  const double density = std::max(2 * kPngBaseDensity, kPngMinWidth / f.width_in);
  const double scale = density / kPngBaseDensity;
  return fmt::format(
      "set terminal pngcairo size {},{} {} fontscale {:.3f} linewidth {:.3f} pointscale {:.3f}",
      int(std::ceil(f.width_in * density)), int(std::ceil(f.height_in * density)), kFont, scale,
      scale, scale);
}

}  // namespace

void renderFigure(const fs::path& dir, const Figure& f) {
  renderOne(dir / (f.stem + ".pdf"), pdfTerminal(f), f);
  renderOne(dir / (f.stem + ".png"), pngTerminal(f), f);
}

void renderFigureFile(const fs::path& file, const Figure& f) {
  const std::string ext = file.extension().string();
  if (ext != ".png" && ext != ".pdf")
    throw PlotError(fmt::format("{}: the figure's file must end in .png or .pdf", file.string()));
  renderOne(file, ext == ".pdf" ? pdfTerminal(f) : pngTerminal(f), f);
}

}  // namespace cpgwalk

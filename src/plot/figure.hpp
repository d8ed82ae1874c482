#pragma once
// Figures: gnuplot scripts rendered headless by a gnuplot child process to PDF (vector) and PNG.
//
// A figure is a gnuplot script body (everything after the terminal is set) plus a size. The
// shared style (fonts, Okabe-Ito colours as line styles 1-8, grid, CSV input) comes first, so
// every figure of the package looks alike. Output goes to "<dir>/<stem>.pdf" and ".png" through
// temporaries; a gnuplot error throws PlotError with gnuplot's message in one line and leaves
// no file (a full disk: WriteError naming it).
//
// Data is read by gnuplot from the CSV files the experiments write (columns by name, e.g.
// using "t":"theta_hat_lh"), so every figure can be re-plotted from data/.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace cpgwalk {

class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Figure {
  std::string stem;        // file name without extension, e.g. "fig06-neural-activity"
  std::string script;      // gnuplot commands: labels, ranges, plot / multiplot
  double width_in = 7.0;   // [in]
  double height_in = 4.2;  // [in]
};

// the shared style preamble (also usable by scripts that need to reset it)
std::string plotStyle();

// a gnuplot single-quoted string literal of text (a path, a title); quotes are doubled
std::string gpQuote(const std::filesystem::path& p);

// Renders f into dir as PDF (vector) and PNG (at least 1600 px wide, for slides); throws
// PlotError.
void renderFigure(const std::filesystem::path& dir, const Figure& f);

// Renders f into one file, PDF or PNG by its extension; throws PlotError for any other.
void renderFigureFile(const std::filesystem::path& file, const Figure& f);

// Renders f, whose script draws one plot (or multiplot) per frame, as an animated GIF
// "<dir>/<stem>.gif" (200 px per inch of the figure's size) with `delay_cs` hundredths of a
// second per frame; throws PlotError.
void renderAnimation(const std::filesystem::path& dir, const Figure& f, int delay_cs);

}  // namespace cpgwalk

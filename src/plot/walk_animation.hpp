#pragma once
// The walking robot as a stick figure: one log row drawn as gnuplot data, and the animated
// GIF of a whole walk (side and front view, following the trunk). Used by the paper's
// figures (5 and the animation) and by `cpgwalk animate`.

#include <filesystem>
#include <string>
#include <vector>

#include "io/table.hpp"

namespace cpgwalk {

// Stick-figure segments of log row k in the x-z (side) or y-z (front) plane, as gnuplot data
// blocks "a,b" separated by blank lines; offset shifts the horizontal coordinate [m].
std::string calcStickFigure(const DataTable& log, size_t k, bool side, double offset);

struct AnimationOptions {
  double t_max = 8.0;      // last frame time [s] (clipped to the log)
  double frame_dt = 0.05;  // time between frames [s]
  int delay_cs = 5;        // display time of a frame [1/100 s]
};

// Renders "<fig_dir>/<stem>.gif" from a walk log; the frames' data go to temporary files in
// work_dir and are removed. Returns the log time of each frame [s]. Throws PlotError.
std::vector<double> renderWalkAnimation(const DataTable& log, const std::filesystem::path& fig_dir,
                                        const std::filesystem::path& work_dir,
                                        const std::string& stem, const AnimationOptions& o);

}  // namespace cpgwalk

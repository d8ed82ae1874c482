#pragma once
// The walking robot as a stick figure: one log row drawn as gnuplot data, and the animated
// GIF of a whole walk (side and front view, following the trunk). Used by the paper's
// figures (5 and the animation) and by `cpgwalk animate`.

#include <filesystem>
#include <string>
#include <vector>

#include "io/table.hpp"

namespace cpgwalk {

// The stick figure of log row k in the x-z (side) or y-z (front) plane, in the world frame, as
// four gnuplot data sets "a,b" separated by two blank lines: index 0 the trunk, 1 the left leg,
// 2 the right leg, 3 the sole points (heel, toe) that are below the ground at that row, i.e.
// loaded (a dummy point far below the view when there are none). offset shifts the horizontal
// coordinate [m].
std::string calcStickFigure(const DataTable& log, size_t k, bool side, double offset = 0.0);

// the gnuplot plot clauses that draw one such figure, whose data sets start at index `first`
// of the file: trunk black, left leg blue, right leg orange, loaded sole points as red dots
std::string getStickFigurePlot(const std::string& quoted_file, int first = 0, bool titles = true);

// gnuplot commands for a ground at z = 0: a grey band below it and tick marks every 0.05 m on
// it (for a view whose x axis is world x or y)
std::string getGroundCommands();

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

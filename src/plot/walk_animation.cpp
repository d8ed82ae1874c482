#include "plot/walk_animation.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>

#include "files/output.hpp"
#include "files/temp_file.hpp"
#include "plot/figure.hpp"
#include "tools/run_log.hpp"

namespace cpgwalk {

namespace fs = std::filesystem;

std::string calcStickFigure(const DataTable& log, size_t k, bool side, double offset) {
  const char h = side ? 'x' : 'y';
  auto pt = [&](const std::string& n) {
    return fmt::format("{},{}\n", log.col(logcol::point(n, h))[k] + offset,
                       log.col(logcol::point(n, 'z'))[k]);
  };
  std::string out = pt("trunk_top") + pt("trunk_bottom") + "\n\n";
  std::string loaded;
  for (const std::string s : {"l_", "r_"}) {
    out += pt("trunk_bottom");
    for (const auto& n : logcol::kLegPoints) out += pt(s + n);
    out += pt(s + "ankle") + "\n\n";
    for (const char* n : {"heel", "toe"})
      if (log.col(logcol::point(s + n, 'z'))[k] < 0.0) loaded += pt(s + n);
  }
  return out + (loaded.empty() ? std::string("0,-1\n") : loaded);
}

std::string getStickFigurePlot(const std::string& f, int first, bool titles) {
  auto title = [&](const char* t) { return titles ? fmt::format("title '{}'", t) : "notitle"; };
  return fmt::format(
      "{0} index {1} using 1:2 with lines lc rgb '#000000' lw 3 notitle, "
      "{0} index {2} using 1:2 with lines lc rgb '#0072B2' lw 2.5 {5}, "
      "{0} index {3} using 1:2 with lines lc rgb '#E69F00' lw 2.5 {6}, "
      "{0} index {4} using 1:2 with points pt 7 ps 0.9 lc rgb '#D55E00' {7}",
      f, first, first + 1, first + 2, first + 3, title("left leg"), title("right leg"),
      title("loaded sole point"));
}

std::string getGroundCommands() {
  return "set object 1 rect from graph 0, first -0.03 to graph 1, first 0 fc rgb '#d9d9d9' "
         "fs solid noborder behind\nset xzeroaxis lt 1 lc rgb '#555555' lw 1.5\n"
         "set xtics axis 0.05 scale 1.5 nomirror format '%.2f' font ',8'\n";
}

std::vector<double> renderWalkAnimation(const DataTable& log, const fs::path& fig_dir,
                                        const fs::path& work_dir, const std::string& stem,
                                        const AnimationOptions& o) {
  const auto& t = log.col(logcol::kTime);
  std::vector<double> times;
  // every frame's stick figures in one data file (8 index blocks a frame), removed on every way
  // out (a signal included: files/temp_file.hpp)
  const TempPath dat(work_dir / fmt::format("{}-frames.dat.{}", stem, ::getpid()));
  std::string frames, data;
  const double t_max = std::min(o.t_max, t.back());
  for (double tf = 0; tf <= t_max + 1e-9; tf += o.frame_dt) {
    const size_t k = std::min<size_t>(std::lower_bound(t.begin(), t.end(), tf - 1e-9) - t.begin(),
                                      log.rows() - 1);
    // the world frame: the view follows the trunk, the robot is drawn where it is
    const double x0 = log.col(logcol::kTrunkX)[k];
    const double y0 = log.col(logcol::point("trunk_bottom", 'y'))[k];
    const int first = 8 * int(times.size());
    data += (data.empty() ? "" : "\n\n") + calcStickFigure(log, k, true) + "\n\n" +
            calcStickFigure(log, k, false);
    times.push_back(t[k]);
    frames += fmt::format(
        "set multiplot layout 1,2 title 't = {0:.2f} s, trunk at x = {1:.3f} m'\n"
        "set title 'side (x-z)'\nset xlabel 'x [m] (world)' offset 0,-1.4\nset ylabel 'z [m]'\n"
        "set xrange [{2:.4f}:{3:.4f}]\nset key below horizontal font ',7' samplen 2\nplot {4}\n"
        "set title 'front (y-z)'\nset xlabel 'y [m] (world)' offset 0,-1.4\nunset ylabel\nunset "
        "key\n"
        "set xrange [{5:.4f}:{6:.4f}]\nplot {7}\nunset multiplot\n",
        t[k], x0, x0 - 0.2, x0 + 0.2, getStickFigurePlot(gpQuote(dat.path()), first), y0 - 0.2,
        y0 + 0.2,
        getStickFigurePlot(gpQuote(dat.path()), first + 4,
                           false));  // the front's follow the side's
  }
  writeTextFile(dat.path(), data);
  renderAnimation(
      fig_dir,
      {stem,
       "set size ratio -1\nset yrange [-0.03:0.3]\nset ytics 0.1\n" + getGroundCommands() +
           // numbers every 10 cm, a tick every 5 cm (the numbers of every tick would collide)
           "set xtics 0.1 format '%.1f'\nset mxtics 2\nset bmargin 4\n" + frames,
       6.4, 3.2},
      o.delay_cs);
  return times;
}

}  // namespace cpgwalk

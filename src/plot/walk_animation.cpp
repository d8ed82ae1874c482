#include "plot/walk_animation.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>

#include "io/output.hpp"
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
  std::string out = pt("trunk_top") + pt("trunk_bottom") + "\n";
  for (const std::string s : {"l_", "r_"}) {
    out += pt("trunk_bottom");
    for (const auto& n : logcol::kLegPoints) out += pt(s + n);
    out += pt(s + "ankle") + "\n";
  }
  return out;
}

std::vector<double> renderWalkAnimation(const DataTable& log, const fs::path& fig_dir,
                                        const fs::path& work_dir, const std::string& stem,
                                        const AnimationOptions& o) {
  const auto& t = log.col(logcol::kTime);
  std::vector<double> times;
  std::vector<fs::path> files;
  std::string frames;
  const double t_max = std::min(o.t_max, t.back());
  for (double tf = 0; tf <= t_max + 1e-9; tf += o.frame_dt) {
    const size_t k = std::min<size_t>(std::lower_bound(t.begin(), t.end(), tf - 1e-9) - t.begin(),
                                      log.rows() - 1);
    const double x0 = log.col(logcol::kTrunkX)[k];
    const fs::path dat =
        work_dir / fmt::format("{}-{:03d}.dat.{}", stem, int(times.size()), ::getpid());
    writeTextFile(
        dat, calcStickFigure(log, k, true, -x0) + "\n\n" + calcStickFigure(log, k, false, 0.0));
    files.push_back(dat);
    times.push_back(t[k]);
    frames += fmt::format(
        "set multiplot layout 1,2 title 't = {0:.2f} s, x = {1:.2f} m'\nset title 'side'\n"
        "set xrange [-0.2:0.2]\nplot {2} index 0 using 1:2 with lines ls 1 lw 3, 0 with "
        "lines ls 8\nset title 'front'\nset xrange [-0.2:0.2]\nplot {2} index 1 using 1:2 "
        "with lines ls 2 lw 3, 0 with lines ls 8\nunset multiplot\n",
        t[k], x0, gpQuote(dat));
  }
  auto cleanup = [&] {
    std::error_code ec;
    for (const auto& f : files) fs::remove(f, ec);
  };
  try {
    renderAnimation(
        fig_dir,
        {stem, "set size ratio -1\nunset key\nset yrange [-0.02:0.3]\nset xtics 0.1\n" + frames,
         6.4, 3.2},
        o.delay_cs);
  } catch (...) {
    cleanup();
    throw;
  }
  cleanup();
  return times;
}

}  // namespace cpgwalk

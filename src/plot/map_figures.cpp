#include "plot/map_figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "report/claims.hpp"

namespace cpgwalk {

namespace fs = std::filesystem;

namespace {

// gnuplot tics at the cell indices, labelled with the values
std::string indexTics(const std::vector<double>& v) {
  std::string t;
  for (size_t i = 0; i < v.size(); ++i) t += fmt::format("{}'{:.3g}' {}", i ? ", " : "", v[i], i);
  return "(" + t + ")";
}

}  // namespace

// the figure of a walk map: 1-D: speed and cost of transport against the value, outcome as
// the marker; 2-D: heat maps of the colour measure and of the cost of transport, the cells that
// fall grey. Speed has a sign (< 0: the robot goes backward), so it is drawn on a diverging
// map centred on 0 (red backward, blue forward, symmetric range); the settling step and the cost
// of transport only grow, on a sequential one.
// the figure of a walk map drawn from its CSV `csv`
Figure makeWalkMapFigure(const WalkMap& m, const MapTable& t, double duration,
                         const fs::path& csv) {
  const std::string file = gpQuote(csv);
  const std::string title = fmt::format(
      "{} ({} s walks from standing; the parameter file's walk otherwise)", m.title, duration);
  if (!m.b) {
    const std::string x = axisColumn(m.a);
    // the same range in both panels, half a step beyond the ends
    const auto& v = m.a.values;
    const double margin = v.size() > 1 ? 0.5 * (v[1] - v[0]) : 0.5;
    const double x0 = v.front() - margin, x1 = v.back() + margin;
    size_t completing = 0;
    for (size_t c : t.cells) completing += t.getNumber(c, "outcome_code") > 0;
    // the lines both scripts begin with
    const std::string head =
        fmt::format(R"gp(set multiplot layout 1,2 title {title}
set xlabel {xl}
set xrange [{x0}:{x1}]
set key below font ',9'
set bmargin 7
set ylabel 'forward speed, second half [m/s]'
)gp",
                    fmt::arg("title", gpQuote(title)), fmt::arg("xl", gpQuote(m.a.label)),
                    fmt::arg("x0", x0), fmt::arg("x1", x1));
    if (completing == 0) {  // a result too: the figure says so (nothing to draw a speed of)
      const std::string script =
          head + fmt::format(
                     R"gp(set yrange [-1:1]
set label 1 'every cell falls' at graph 0.5,0.75 center font ',12'
plot {f} using (column("outcome_code")==0 ? column("{x}") : NaN):(0) with points ls 6 pt 2 ps 1.8 lw 2 title 'falls (at speed 0)'
unset label 1
set ylabel 'cost of transport (C12) [-]'
set yrange [0:1]
set label 2 'every cell falls: no walk to measure' at graph 0.5,0.5 center font ',12'
plot NaN notitle
unset multiplot
)gp",
                     fmt::arg("title", gpQuote(title)), fmt::arg("xl", gpQuote(m.a.label)),
                     fmt::arg("f", file), fmt::arg("x", x), fmt::arg("x0", x0), fmt::arg("x1", x1));
      return {"analysis-" + m.name, script, 12.0, 4.6};
    }
    const std::string script =
        head + fmt::format(
                   R"gp(set yrange [*:*]
plot {f} using (column("outcome_code")==2 ? column("{x}") : NaN):"speed_mps" with linespoints ls 1 pt 7 title 'walks (the planted-walk criteria)', \
     {f} using (column("outcome_code")==1 ? column("{x}") : NaN):"speed_mps" with points ls 2 pt 5 ps 1.3 title 'completes, does not walk', \
     {f} using (column("outcome_code")==0 ? column("{x}") : NaN):(0) with points ls 6 pt 2 ps 1.8 lw 2 title 'falls (at speed 0)'
set ylabel 'cost of transport (C12) [-]'
plot {f} using (column("outcome_code")==2 ? column("{x}") : NaN):"cost_of_transport" with linespoints ls 1 pt 7 title 'walks', \
     {f} using (column("outcome_code")==1 ? column("{x}") : NaN):"cost_of_transport" with points ls 2 pt 5 ps 1.3 title 'completes, does not walk'
unset multiplot
)gp",
                   fmt::arg("title", gpQuote(title)), fmt::arg("xl", gpQuote(m.a.label)),
                   fmt::arg("f", file), fmt::arg("x", x), fmt::arg("x0", x0), fmt::arg("x1", x1));
    return {"analysis-" + m.name, script, 12.0, 4.6};
  }
  const bool entrain = m.colour == Colour::kEntrainment;
  const std::string measure = entrain ? "entrainment_step" : "speed_mps";
  const std::string cb =
      entrain ? "stride settling step (C2's third measure; blank: never, grey: falls)"
              : "forward speed [m/s] (< 0: backward; grey: falls)";
  const std::string sequential = "set palette defined (0 '#fde725', 0.5 '#21918c', 1 '#440154')";
  std::string palette = sequential + "\nset cbrange [*:*]";
  if (!entrain) {
    double top = 0.05;  // [m/s] the range: +-(the largest |speed| of a cell that completes)
    for (size_t c : t.cells)
      if (t.getNumber(c, "outcome_code") > 0 && std::isfinite(t.getNumber(c, measure)))
        top = std::max(top, std::fabs(t.getNumber(c, measure)));
    top = std::ceil(top / 0.05) * 0.05;
    palette = fmt::format(
        "set palette defined (-1 '#d73027', -0.5 '#fc8d59', 0 '#ffffbf', 0.5 '#91bfdb', 1 "
        "'#4575b4')\nset cbrange [{0:.2f}:{1:.2f}]",
        -top, top);
  }
  // the cells that fall, grey under both panels
  const std::string grey = fmt::format(
      "{} using (column(\"outcome_code\")==0 ? column(\"ia\") : NaN):\"ib\":(0.5):(0.5) with "
      "boxxyerror fs solid 1.0 noborder lc rgb '#d0d0d0' notitle",
      file);
  const std::string script = fmt::format(
      R"gp(set multiplot layout 1,2 title {title}
set xlabel {xl}."\n"
set ylabel {yl}
set xtics {xt}
set ytics {yt}
set xrange [-0.5:{xmax}]
set yrange [-0.5:{ymax}]
set key below font ',9'
{palette}
set cblabel {cb}
set title {t1}
plot {grey}, \
     {f} using (column("outcome_code")>0 ? column("ia") : NaN):"ib":(0.5):(0.5):"{m}" with boxxyerror fs solid 1.0 noborder lc palette notitle, \
     {f} using (column("outcome_code")==2 ? column("ia") : NaN):"ib" with points pt 6 ps 1.6 lc rgb '#000000' title 'walks (the planted-walk criteria)', \
     {f} using (column("outcome_code")==0 ? column("ia") : NaN):"ib" with points pt 2 ps 1.6 lw 2 lc rgb '#d55e00' title 'falls', \
     {f} using (column("entrained_as_c2")==1 ? column("ia") : NaN):"ib" with points pt 1 ps 1.2 lw 2 lc rgb '#cc79a7' title 'C2 holds: the CPG entrained by step {c2}', \
     '+' using ({fa}):({fb}) every ::0::0 with points pt 4 ps 2.6 lw 2 lc rgb '#000000' title 'the parameter file'
{sequential}
set cbrange [*:*]
set cblabel 'cost of transport (C12) [-] (grey: falls; blank: no forward progress)'
set title 'cost of transport (walks that complete)'
plot {grey}, \
     {f} using (column("outcome_code")>0 ? column("ia") : NaN):"ib":(0.5):(0.5):"cost_of_transport" with boxxyerror fs solid 1.0 noborder lc palette notitle, \
     '+' using ({fa}):({fb}) every ::0::0 with points pt 4 ps 2.6 lw 2 lc rgb '#000000' title 'the parameter file'
unset multiplot
)gp",
      fmt::arg("title", gpQuote(title)), fmt::arg("xl", gpQuote(m.a.label)),
      fmt::arg("yl", gpQuote(m.b->label)), fmt::arg("xt", indexTics(m.a.values)),
      fmt::arg("yt", indexTics(m.b->values)), fmt::arg("xmax", m.a.values.size() - 0.5),
      fmt::arg("ymax", m.b->values.size() - 0.5), fmt::arg("cb", gpQuote(cb)),
      fmt::arg("t1", gpQuote(entrain ? "stride settling step" : "forward speed")),
      fmt::arg("f", file), fmt::arg("m", measure), fmt::arg("c2", kEntrainedByStep),
      fmt::arg("fa", calcFileIndex(m.a)), fmt::arg("fb", calcFileIndex(*m.b)),
      fmt::arg("palette", palette), fmt::arg("sequential", sequential), fmt::arg("grey", grey));
  return {"analysis-" + m.name, script, 13.0, 5.6};
}

// the push map's figure drawn from its CSV `csv`
Figure makePushFigure(const PushMap& pm, const fs::path& csv) {
  const std::string file = gpQuote(csv);
  // three outcomes, three colours: a key of three boxes below the panels (no colour scale)
  struct Category {
    int code;
    const char* colour;
    std::string text;
  };
  const std::vector<Category> categories = {{kPushRecovers, "#009e73", "recovers"},
                                            {kPushWalksOn, "#f0e442", "walks on"},
                                            {kPushFalls, "#d55e00", "falls"}};
  std::string colour = "0x000000", key;
  for (const auto& c : categories) {
    colour =
        fmt::format("(column(\"outcome_code\")=={} ? 0x{} : {})", c.code, c.colour + 1, colour);
    key += fmt::format(", keyentry with boxes fs solid 1.0 fc rgb '{}' title {}", c.colour,
                       gpQuote(c.text));
  }
  std::string script = fmt::format(
      "set multiplot layout 1,3 title {}\nset xlabel 'phase of the push [stride from left "
      "touchdown]'\nset ylabel 'impulse [N s]'\nset xrange [{}:{}]\nset yrange [{}:{}]\n"
      "unset key\nset bmargin 6\n",
      gpQuote(fmt::format("push recovery: a {:.0f} ms force on the trunk after {} s of walking "
                          "(recovers: within {} strides of the push every stride period back "
                          "within {:.0f} % of the unpushed walk's; walks on: does not fall, does "
                          "not come back)",
                          kPushDuration * 1000, pm.converge, kRecoverStrides,
                          kRecoverTolerance * 100)),
      -0.5 / pm.phases, 1 - 0.5 / pm.phases, 0.5 * pm.max_impulse / pm.magnitudes,
      pm.max_impulse * (1 + 0.5 / pm.magnitudes));
  for (int d = 0; d < 3; ++d) {
    // the key once, centred below the three panels
    if (d == 1)
      script +=
          "set key at screen 0.5,0.03 center bottom horizontal maxrows 1 nobox noopaque "
          "width 3\n";
    script += fmt::format(
        "set title '{}'\nplot {} using (column(\"direction_code\")=={} ? column(\"phase\") : "
        "NaN):\"impulse_Ns\":({}):({}):{} with boxxyerror fs solid 1.0 noborder "
        "lc rgb variable notitle{}\n",
        getPushDirections()[d].name, file, d, 0.5 / pm.phases, 0.5 * pm.max_impulse / pm.magnitudes,
        colour, d == 1 ? key : "");
    if (d == 1) script += "unset key\n";
  }
  script += "unset multiplot\n";
  return {"analysis-push", script, 15.0, 5.0};
}

}  // namespace cpgwalk

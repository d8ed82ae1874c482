#pragma once
// The walk maps (analysis_maps): one axis or two of parameter values, one walk from standing per
// cell (analysis/map.hpp runs the cells), each walk judged by judgeWalk and measured into the
// columns of getWalkMapMeasures().
//
//   slope      ground.slope_deg from -10 to +10 in 1 deg steps (> 0 uphill)
//   friction   ground.mu from 0.3 to 3
//   u0-kh      cpg.u0 x feedback.k_h                 colour: speed
//   tau-beta   cpg.tau x cpg.beta (tau' held)        colour: speed
//   kh-kk      feedback.k_h x feedback.k_k           colour: the stride's settling step
//
// A map's CSV columns: each axis's key's last part ("u0", "k_h"), "ia", "ib" (the cell's
// indices on the axes), then the measures. Outcome codes (the figures' colours): kFalls,
// kCompletes, kWalks.

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "analysis/map.hpp"
#include "io/csv_table.hpp"
#include "params/params.hpp"

namespace cpgwalk {

// a walk map cell's outcome, as its outcome_code
constexpr int kFalls = 0, kCompletes = 1, kWalks = 2;
// the labels of a walk map's coded columns (outcome, by kFalls, kCompletes, kWalks)
const MapLabels& getWalkMapLabels();

// the measures of every walk map's cells, in their order after the map's own columns:
// outcome, outcome_code, t_end_s, walks, speed_mps, stride_length_m, stride_period_s,
// entrainment_step, entrained_as_c2 (C2 on its own measure), cost_of_transport (C12's),
// limit_cycle_strides (C13's: the period of the strides' attracting cycle, 0 none)
const std::vector<std::string>& getWalkMapMeasures();

// a number as the maps write it ("nan" when not finite)
std::string formatMapNumber(double x);
// a time or a difference of sample times, rounded to 1 ns (no float noise in the CSV)
std::string formatMapTime(double t);

// one walk with parameters p for `duration` s from standing, judged and measured (the texts of
// getWalkMapMeasures())
std::vector<std::string> calcWalkRow(const Params& p, double duration);

// one axis of a walk map: a parameter key and its values (file units)
struct Axis {
  std::string key;    // "cpg.u0"
  std::string label;  // for the figure (gnuplot enhanced text)
  std::vector<double> values;
  double file = NAN;  // the parameter file's value (file units), marked in the figure
};

// the index of the file's value on an axis, -10 (off the plot) when it is not a cell
double calcFileIndex(const Axis& x);
// the column of an axis: its key's last part ("u0", "k_h", "slope_deg")
std::string axisColumn(const Axis& x);

// what a map's figure and fragment show
enum class Colour { kSpeed, kEntrainment };

struct WalkMap {
  std::string name, title;
  Axis a;
  std::optional<Axis> b;  // none: a one-dimensional map
  Colour colour = Colour::kSpeed;
  std::string about;  // the report fragment's first sentence
};

// the walk maps of the parameter file p; quick: the first and last value of each axis
std::vector<WalkMap> makeWalkMaps(const Params& p, bool quick);
size_t cellCount(const WalkMap& m);
// the map's CSV columns (without the leading `cell`)
std::vector<std::string> walkMapColumns(const WalkMap& m);
// the unit of each (the sidecar's [units] table): an axis its key's, the others the measures'
ColumnUnits walkMapUnits(const WalkMap& m);
// cell's row: its axis values and indices, then calcWalkRow of base with those values set
std::vector<std::string> calcWalkMapRow(const WalkMap& m, const Params& base, double duration,
                                        size_t cell);

}  // namespace cpgwalk

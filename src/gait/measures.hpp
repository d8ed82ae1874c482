#pragma once
// The measures of a walk, each named once: its name (the CSV column, the JSON key), its unit,
// what it is, and how it is read from the walk's gait summary (gait/gait.hpp) and outcome.
// The walk summary (`cpgwalk walk --summary`), the walk variants, the maps, the searches, the
// ladder and the claims take their names and values from here.
//
// A measure that cannot be taken is NaN (the JSON writes null): no stride period of a gait
// that does not step cleanly, no entrainment step of one that never settles, no cost of
// transport without forward progress.

#include <string>
#include <vector>

#include "gait/gait.hpp"

namespace cpgwalk {

// what the measures read: the gait and how the walk ended
struct MeasureInput {
  const GaitSummary& gait;
  double t_end;    // [s]
  bool completed;  // did not fall or diverge
};

struct WalkMeasure {
  const char* name;         // "speed_mps"
  const char* unit;         // "m/s"; "-" for a ratio or a count
  const char* description;  // one line
  double (*get)(const MeasureInput&);
  bool integer = false;    // a count (the JSON writes it without a decimal point)
  bool footfall = false;   // one of the footfalls of the second half (gait/footfall.hpp)
  bool in_summary = true;  // written in `cpgwalk walk --summary`
};

// every measure, in the order of the walk summary
const std::vector<WalkMeasure>& getWalkMeasures();
// the measure of that name; throws std::invalid_argument naming it and the known names
const WalkMeasure& getWalkMeasure(const std::string& name);
// the unit of a CSV column (the sidecars' [units] tables): a walk log column's
// (robot/walk_log.hpp), a measure's, else the unit its name ends in by the package's naming rule
// (_s, _m, _mps, _Ns, _N, _deg, _j, _w, _hz), else "" (unknown)
std::string findColumnUnit(const std::string& column);
// findColumnUnit, "-" (dimensionless) for a name it does not know: for tables whose other
// columns are ratios, counts, flags or the CPG's dimensionless states
std::string findColumnUnitOrDimensionless(const std::string& column);
// its value
double calcWalkMeasure(const std::string& name, const MeasureInput& in);
// the values of several, in the order of names
std::vector<double> calcWalkMeasures(const std::vector<std::string>& names, const MeasureInput& in);

}  // namespace cpgwalk

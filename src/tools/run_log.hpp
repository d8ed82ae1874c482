#pragma once
// A run's CSV log read by column name: the one place the coursework tools (plot, compare,
// animate, view, exercises) name the columns of `cpgwalk walk` and `cpgwalk cpg`, so that a
// change of the log schema is one change here.

#include <algorithm>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "cpg/analysis.hpp"
#include "io/table.hpp"
#include "robot/walk_log.hpp"

namespace cpgwalk {

namespace logcol {
// the walk log's names (robot/walk_log.hpp) by the names students type
inline const std::string kTime = walklog::time();
inline const std::string kTrunkX = walklog::trunk(walklog::kX);
// joint angle, e.g. q("l_hip_pitch") [rad]
inline std::string q(const std::string& joint) {
  const auto it = std::find(kJointNames.begin(), kJointNames.end(), joint);
  if (it == kJointNames.end()) throw std::invalid_argument("no joint " + joint);
  return walklog::q(int(it - kJointNames.begin()));
}
// theta_hat of an oscillator lh lk rh rk (walk and cpg logs)
inline std::string thetaHat(const std::string& osc) {
  const auto it = std::find(kOscNames.begin(), kOscNames.end(), osc);
  if (it == kOscNames.end()) throw std::invalid_argument("no oscillator " + osc);
  return walklog::thetaHat(int(it - kOscNames.begin()));
}
// normal ground force under a foot, side "l" or "r" [N]
inline std::string normalForce(const std::string& side) {
  return walklog::fn(side == "l" ? kLeft : kRight);
}
// a stick-figure point coordinate, e.g. point("l_knee", 'x') [m]
inline std::string point(const std::string& name, char axis) {
  return walklog::point(name, axis - 'x');
}
// the stick-figure points, in drawing order per chain (robot/walk_log.hpp)
using walklog::kLegPoints;
using walklog::kTrunkPoints;
}  // namespace logcol

class RunLog {
 public:
  // reads a CSV log; throws OutputError naming the file
  static RunLog read(const std::filesystem::path& path);

  const std::filesystem::path& path() const { return path_; }
  const DataTable& table() const { return table_; }
  size_t rows() const { return table_.rows(); }
  bool has(const std::string& column) const { return table_.has(column); }
  // throws OutputError naming the file and the column
  const std::vector<double>& col(const std::string& column) const { return table_.col(column); }
  const std::vector<double>& time() const { return col(logcol::kTime); }
  // a log of `cpgwalk walk` (it has the stick-figure points)
  bool isWalk() const;
  // the row at or just after time t (the last row past the end)
  size_t rowAt(double t) const;
  // throws OutputError unless every column exists, naming the first missing one and the file
  void require(const std::vector<std::string>& columns) const;

 private:
  std::filesystem::path path_;
  DataTable table_;
};

// What a run's sidecar (<log>.params.toml, files/output.hpp) says of it, for the titles and axis
// labels of `cpgwalk plot` and `cpgwalk compare`.
struct RunSidecar {
  bool found = false;
  // how the run ended: the sidecar's "outcome:" line ("completed at t = 60.000 s"), else what
  // the log's last row says against the run's duration; "" without a sidecar
  std::string outcome;
  // the parameters not as in the built-in parameter file (data/params/paper.toml), "cpg.u0 = 4.0"
  std::vector<std::string> changed;
  std::map<std::string, std::string> units;  // its [units] table: column -> unit
};
// reads the sidecar of the log (none: found = false); throws ParamError for a sidecar whose
// parameters do not load, naming it
RunSidecar readRunSidecar(const RunLog& log);
// a column's unit: the sidecar's, else gait/measures.hpp's findColumnUnit; "" unknown
std::string findLogUnit(const RunSidecar& s, const std::string& column);
// the run in two lines: "walk.csv: completed at t = 60.000 s", "parameters: cpg.u0 = 4.0" (at
// most four named, then how many more; "the parameter file's values" when none differ)
std::vector<std::string> calcRunTitle(const RunLog& log, const RunSidecar& s);

// Period and amplitude of one column over the second half of the log (the window every
// coursework measurement uses: `cpgwalk plot --stats` and the exercises' reference answers).
OscillationStats calcColumnOscillation(const DataTable& log, const std::string& column);

}  // namespace cpgwalk

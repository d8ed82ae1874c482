#pragma once
// A run's CSV log read by column name: the one place the coursework tools (plot, compare,
// animate, view, exercises) name the columns of `cpgwalk walk` and `cpgwalk cpg`, so that a
// change of the log schema is one change here.

#include <filesystem>
#include <string>
#include <vector>

#include "cpg/analysis.hpp"
#include "io/table.hpp"

namespace cpgwalk {

namespace logcol {
inline const std::string kTime = "t";
inline const std::string kTrunkX = "trunk_x";
// joint angle, e.g. q("l_hip_pitch") [rad]
inline std::string q(const std::string& joint) {
  return "q_" + joint;
}
// theta_hat of an oscillator lh lk rh rk (walk and cpg logs)
inline std::string thetaHat(const std::string& osc) {
  return "theta_hat_" + osc;
}
// normal ground force under a foot, side "l" or "r" [N]
inline std::string normalForce(const std::string& side) {
  return "fn_" + side;
}
// a stick-figure point coordinate, e.g. point("l_knee", 'x') [m]
inline std::string point(const std::string& name, char axis) {
  return "p_" + name + "_" + std::string(1, axis);
}
// the stick-figure points, in drawing order per chain
inline const std::vector<std::string> kTrunkPoints = {"trunk_top", "trunk_bottom"};
inline const std::vector<std::string> kLegPoints = {"hip", "knee", "ankle", "heel", "toe"};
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

// Period and amplitude of one column over the second half of the log (the window every
// coursework measurement uses: `cpgwalk plot --stats` and the exercises' reference answers).
OscillationStats calcColumnOscillation(const DataTable& log, const std::string& column);

}  // namespace cpgwalk

#include "app/cpg_table.hpp"

#include <fmt/format.h>

#include "gait/measures.hpp"

namespace cpgwalk {

CsvTable calcCpgTable(const CpgTrace& trace, bool single) {
  std::vector<std::string> cols = {"t"};
  const int n_osc = single ? 1 : 4;
  for (int i = 0; i < n_osc; ++i)
    for (const char* v : {"u_e", "u_f", "v_e", "v_f", "y_e", "y_f", "theta_hat"})
      cols.push_back(single ? std::string(v) : fmt::format("{}_{}", v, kOscNames[i]));
  CsvTable table(cols);
  std::vector<double> row(cols.size());
  for (size_t k = 0; k < trace.t.size(); ++k) {
    const auto& x = trace.x[k];
    const auto th = CpgNetwork::calcThetaHat(x);
    size_t c = 0;
    row[c++] = trace.t[k];
    for (int i = 0; i < n_osc; ++i) {
      const double* s = &x[kVarsPerOsc * i];
      row[c++] = s[kUe];
      row[c++] = s[kUf];
      row[c++] = s[kVe];
      row[c++] = s[kVf];
      row[c++] = neuronOutput(s[kUe]);
      row[c++] = neuronOutput(s[kUf]);
      row[c++] = th[i];
    }
    table.addRow(row);
  }
  // Matsuoka's states and outputs are dimensionless; time in s
  table.setUnits(findColumnUnitOrDimensionless);
  return table;
}

}  // namespace cpgwalk

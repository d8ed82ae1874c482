#pragma once
// The table of `cpgwalk cpg --out` (and of the Python layer's simulate_cpg): t, then per
// oscillator (lh lk rh rk) u_e, u_f, v_e, v_f, y_e, y_f and theta_hat, each column named
// "u_e_lh" (single: the left hip NO alone, columns without the oscillator suffix).

#include "cpg/network.hpp"
#include "io/csv_table.hpp"

namespace cpgwalk {

CsvTable calcCpgTable(const CpgTrace& trace, bool single);

}  // namespace cpgwalk

#pragma once
// The one place the report code reads walk-log columns by name (the log schema may change:
// switching to other accessors is a change here only).

#include <string>
#include <vector>

#include "io/table.hpp"

namespace cpgwalk {

// a column of a walk log written by `cpgwalk walk`; throws OutputError naming it when absent
inline const std::vector<double>& getLogColumn(const DataTable& log, const std::string& name) {
  return log.col(name);
}

}  // namespace cpgwalk

#pragma once
// The errors of reading and writing the package's files: a file that cannot be read as the
// package writes it, or an output that cannot be made (exit status 2), and a write that failed
// (exit status 1).

#include <stdexcept>

namespace cpgwalk {

// "an output cannot be made there" or "a data file does not read as the package wrote it"
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A write that failed once the run was done (a full disk, a file-size limit, standard output
// closed or full): not bad input but a run that could not be completed (exit status 1); the
// message names the cause
class WriteError : public OutputError {
 public:
  using OutputError::OutputError;
};

}  // namespace cpgwalk

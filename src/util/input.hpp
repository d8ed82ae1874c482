#pragma once
// Input files read whole, with bounds: a regular file (never a device, FIFO or folder, which
// would read forever or as empty) of at most a given size.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace cpgwalk {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// the largest input file read whole: a one-hour walk's log at the default 5 ms rows is
// about 0.5 GB
constexpr std::uintmax_t kMaxInputBytes = std::uintmax_t(2) << 30;  // [byte] 2 GiB

// what a file of this st_mode is, for a message: "a folder", "a character device", "a FIFO",
// "a block device", "a socket", "a symbolic link" (a regular file: "not a regular file")
const char* describeFileMode(unsigned mode);

// Reads `path` whole. Throws InputError "<path>: cannot open <what> (No such file or
// directory)", "... is a folder, not a <what>", "... is <n> bytes; a <what> is at most <max>".
std::string readInputText(const std::filesystem::path& path, const std::string& what,
                          std::uintmax_t max_bytes = kMaxInputBytes);

}  // namespace cpgwalk

#pragma once
// Temporary files that never outlive the program: removed when their owner goes out of scope
// and, through a handler for SIGINT, SIGTERM and SIGHUP, when the program is stopped.
//
// A TempPath registers its path in a fixed table of slots; the handler unlinks every
// registered path (unlink() is async-signal-safe) and then ends the program by the signal's
// default action, so that the shell still sees "killed by SIGTERM". The table has
// kMaxTempFiles slots; a program holding more temporaries at once gets an OutputError naming
// the limit (the package holds at most a few: a log and its sidecar, a figure's three files).

#include <cstddef>
#include <filesystem>

namespace cpgwalk {

constexpr size_t kMaxTempFiles = 256;

class TempPath {
 public:
  TempPath() = default;
  // registers `path` (which need not exist yet) and installs the signal handler once
  explicit TempPath(std::filesystem::path path);
  ~TempPath();  // removes the file unless release() was called
  TempPath(const TempPath&) = delete;
  TempPath& operator=(const TempPath&) = delete;
  TempPath(TempPath&& other) noexcept;
  TempPath& operator=(TempPath&& other) noexcept;

  const std::filesystem::path& path() const { return path_; }
  // the file is no longer temporary (it was renamed away): forget it without removing it
  void release();
  // removes the file now (if it exists) and forgets it
  void remove();

 private:
  std::filesystem::path path_;
  int slot_ = -1;  // index in the signal handler's table, -1 when not registered
};

// the number of temporaries registered now (for tests)
size_t countTempFiles();

// installs the handler that removes every registered temporary on SIGINT, SIGTERM and SIGHUP
// (the first TempPath does it; call it again after something else replaced the handlers)
void installTempFileCleanup();

}  // namespace cpgwalk

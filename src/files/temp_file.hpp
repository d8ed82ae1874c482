#pragma once
// Temporary files that never outlive the program: removed when their owner goes out of scope
// and, through a handler for SIGINT, SIGTERM and SIGHUP, when the program is stopped.
//
// A TempPath registers its path in a fixed table of slots; the handler first kills and reaps
// the registered child processes that write temporaries (gnuplot: TempChild), so that none is
// written after it, then unlinks every registered path (kill, waitpid and unlink are
// async-signal-safe) and ends the program by the signal's default action, so that the shell
// still sees "killed by SIGTERM". The table has
// kMaxTempFiles slots; a program holding more temporaries at once gets an OutputError naming
// the limit (the package holds at most a few: a log and its sidecar, a figure's three files).

#include <sys/types.h>

#include <cstddef>
#include <filesystem>
#include <string>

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

// Creates a new temporary beside `target`: "<target>.tmp.<pid>.<random><suffix>", opened for
// writing with O_CREAT | O_EXCL (never an existing file, whatever its name; the random part
// is drawn again when the name is taken). Registers it in `temp` and returns its descriptor;
// throws OutputError naming the cause.
int createTempFile(const std::filesystem::path& target, TempPath& temp,
                   const std::string& suffix = "");

// A child process that writes temporaries (gnuplot): while it is registered, the signal
// handler kills it (SIGKILL) and waits for it before removing the temporaries.
class TempChild {
 public:
  explicit TempChild(pid_t pid);
  ~TempChild();  // forgets the child (the caller has waited for it)
  TempChild(const TempChild&) = delete;
  TempChild& operator=(const TempChild&) = delete;

 private:
  int slot_ = -1;
};

// the number of temporaries registered now (for tests)
size_t countTempFiles();

// installs the handler that removes every registered temporary on SIGINT, SIGTERM and SIGHUP
// (the first TempPath does it; call it again after something else replaced the handlers)
void installTempFileCleanup();

}  // namespace cpgwalk

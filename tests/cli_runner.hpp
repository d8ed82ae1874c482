#pragma once
// What the command-line tests share: running a shell command or `cpgwalk ARGS` for its exit
// status, and reading a whole file.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace clitest {

// exit status of a shell command (-1 if it did not exit normally)
inline int shellStatus(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// exit status of `cpgwalk ARGS`, its output discarded
inline int runCpgwalk(const std::string& args) {
  return shellStatus(std::string(CPGWALK_BINARY) + " " + args + " >/dev/null 2>&1");
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace clitest

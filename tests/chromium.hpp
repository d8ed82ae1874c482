#pragma once
// Headless Debian Chromium for the tests of the browser pages (`cpgwalk view`, `cpgwalk lab`).
#include <unistd.h>

#include <filesystem>
#include <string>

#include "cli_runner.hpp"

namespace clitest {

// headless Chromium as root with a fresh profile in `tmp`, no network services; `what` is
// "--dump-dom" or "--screenshot=FILE", `flags` more flags (e.g. --disable-webgl); stdout goes
// to `out`. No unsafe flag: the pages must draw in a plain headless Chromium (the view falls
// back to its 2D canvas without WebGL). The profile and the error file are named by the process
// too: ctest runs the test cases in parallel processes.
inline int runChromium(const std::filesystem::path& tmp, const std::string& url,
                       const std::string& what, const std::filesystem::path& out,
                       const std::string& flags = "") {
  static int profile = 0;
  const std::string me = std::to_string(::getpid());
  const std::filesystem::path dir = tmp / ("profile-" + me + "-" + std::to_string(profile++));
  std::filesystem::remove_all(dir);
  const std::string cmd =
      std::string("timeout 120 chromium --headless --no-sandbox --disable-gpu ") + flags +
      " --disable-quic --no-first-run --disable-background-networking "
      "--disable-component-update --disable-sync --user-data-dir=" +
      dir.string() + " --window-size=1200,800 --virtual-time-budget=3000 " + what + " '" + url +
      "' >" + out.string() + " 2>" + (tmp / ("chromium-" + me + ".err")).string();
  const int rc = shellStatus(cmd);
  std::filesystem::remove_all(dir);
  return rc;
}

}  // namespace clitest

#include "plot/figure.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <pthread.h>
#include <spawn.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "files/output.hpp"
#include "files/temp_file.hpp"

extern char** environ;

namespace cpgwalk {

namespace fs = std::filesystem;

std::string plotStyle() {
  return R"(set encoding utf8
set termoption enhanced
set datafile separator ','
set grid lc rgb '#d9d9d9' lw 0.6
set border lw 0.8
set tics out nomirror
set key opaque box lc rgb '#bbbbbb' samplen 2.5 spacing 1.1
set style line 1 lc rgb '#0072B2' lw 1.6
set style line 2 lc rgb '#D55E00' lw 1.6
set style line 3 lc rgb '#009E73' lw 1.6
set style line 4 lc rgb '#CC79A7' lw 1.6
set style line 5 lc rgb '#E69F00' lw 1.6
set style line 6 lc rgb '#56B4E9' lw 1.6
set style line 7 lc rgb '#000000' lw 1.2
set style line 8 lc rgb '#999999' lw 1.0 dt 2
)";
}

std::string gpQuote(const fs::path& p) {
  std::string s = p.string(), out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

namespace {

// writes text whole to fd (a temporary of ours) and closes it; throws WriteError naming target
void writeWhole(int fd, const std::string& text, const fs::path& target) {
  FdBuffer buf;
  buf.adopt(fd);
  std::ostream out(&buf);
  out << text;
  out.flush();
  if (!buf.close() || !out)
    throw WriteError(fmt::format("{}: write failed ({})", target.string(),
                                 std::strerror(buf.error() != 0 ? buf.error() : EIO)));
}

// gnuplot's messages in one line: the error (the last line naming a line of the script, else
// the last line), the script's temporary name replaced by what it is
std::string summarizeGnuplotLog(const std::string& log, const fs::path& script) {
  std::string last, error;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) {
    const auto a = line.find_first_not_of(" \t\r^");
    if (a == std::string::npos) continue;
    line = line.substr(a);
    if (const auto at = line.find("\"" + script.string() + "\""); at != std::string::npos)
      line.replace(at, script.string().size() + 2, "the figure's script,");
    last = line;
    if (line.find("the figure's script,") != std::string::npos) error = line;
  }
  return formatOneLine(error.empty() ? last : error);
}

// whether the file system of `path` has no space left (gnuplot then names a symptom, e.g. an
// empty range of a data file it could not read whole, not the cause)
bool isDiskFull(const fs::path& path) {
  struct statvfs vfs {};
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  return ::statvfs(dir.c_str(), &vfs) == 0 && vfs.f_bavail == 0;
}

// runs one gnuplot process (a child of this program, in its process group) writing `target`
// through a temporary; throws PlotError with gnuplot's error in one line. Its script, its
// messages and its output are temporaries created with O_EXCL; on SIGINT, SIGTERM or SIGHUP
// the child is killed and reaped before they are removed (files/temp_file.hpp).
void renderOne(const fs::path& target, const std::string& terminal, const Figure& f) {
  checkOutputPath(target, "figure");
  TempPath out_tmp, script_tmp, log_tmp;
  ::close(createTempFile(target, out_tmp));  // gnuplot writes it (set output)
  writeWhole(createTempFile(target, script_tmp, ".gp"),
             terminal + "\nset output " + gpQuote(out_tmp.path()) + "\n" + plotStyle() + f.script +
                 "\nunset output\nexit\n",
             target);
  const int log_fd = createTempFile(target, log_tmp, ".log");

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, log_fd, 1);
  posix_spawn_file_actions_adddup2(&actions, log_fd, 2);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // the stopping signals are held until the child is registered, so that the handler kills it
  sigset_t stops, before;
  sigemptyset(&stops);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&stops, sig);
  pthread_sigmask(SIG_BLOCK, &stops, &before);
  posix_spawnattr_setsigmask(&attr, &before);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK);
  std::string program = "gnuplot", script = script_tmp.path().string();
  char* argv[] = {program.data(), script.data(), nullptr};
  pid_t pid = 0;
  // gnuplot in one locale whatever the user's: C.UTF-8 (every Debian has it) reads the scripts'
  // UTF-8 (the degree sign) without iconv's warning where no locale is set, and writes its
  // numbers the same way everywhere
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "LC_", 3) != 0 && std::strncmp(*e, "LANG=", 5) != 0 &&
        std::strncmp(*e, "LANGUAGE=", 9) != 0)
      env.push_back(*e);
  env.push_back("LC_ALL=C.UTF-8");
  std::vector<char*> envp;
  for (std::string& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  const int spawned = posix_spawnp(&pid, "gnuplot", &actions, &attr, argv, envp.data());
  std::optional<TempChild> child;
  if (spawned == 0) {
    try {
      child.emplace(pid);
    } catch (...) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
      pthread_sigmask(SIG_SETMASK, &before, nullptr);
      throw;
    }
  }
  pthread_sigmask(SIG_SETMASK, &before, nullptr);
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&actions);
  ::close(log_fd);
  if (spawned != 0)
    throw PlotError(
        fmt::format("{}: cannot run gnuplot ({})", target.string(), std::strerror(spawned)));
  // wait for its end without reaping it, forget it, then reap it: the handler never signals a
  // process id that may have been given to another process
  siginfo_t info{};
  while (::waitid(P_PID, id_t(pid), &info, WEXITED | WNOWAIT) != 0 && errno == EINTR) {
  }
  child.reset();
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::string text;
  {
    std::ifstream in(log_tmp.path());
    std::stringstream messages;
    messages << in.rdbuf();
    text = messages.str();
  }
  std::error_code ec;
  // gnuplot's exit status says whether it failed (its text may mention "error" harmlessly)
  const bool failed = !WIFEXITED(status) || WEXITSTATUS(status) != 0 ||
                      fs::file_size(out_tmp.path(), ec) == 0 || ec;
  if (failed) {
    if (isDiskFull(target))
      throw WriteError(
          fmt::format("{}: write failed ({})", target.string(), std::strerror(ENOSPC)));
    throw PlotError(fmt::format(
        "{}: gnuplot failed: {}", target.string(),
        text.empty() ? std::string("no output") : summarizeGnuplotLog(text, script_tmp.path())));
  }
  if (!text.empty())
    fmt::print(stderr, "{}: gnuplot says: {}\n", target.string(),
               summarizeGnuplotLog(text, script_tmp.path()));
  checkOutputPath(target, "figure");  // it may have become something else meanwhile
  if (::rename(out_tmp.path().c_str(), target.c_str()) != 0)
    throw WriteError(
        fmt::format("{}: cannot rename into place ({})", target.string(), std::strerror(errno)));
  out_tmp.release();
  noteRunOutput(target);
}

}  // namespace

// GIFs at kGifDensity px/in (a 6.4 in wide animation is 1280 px), the fonts and lines scaled
// with it from the 9 pt at 100 px/in they were drawn for; frames stored as their differences
// from the frame before (optimize), which keeps the file small
constexpr double kGifDensity = 200.0;  // [px/in]

void renderAnimation(const fs::path& dir, const Figure& f, int delay_cs) {
  const double scale = kGifDensity / 100.0;
  renderOne(dir / (f.stem + ".gif"),
            fmt::format("set terminal gif animate delay {} loop 0 optimize size {},{} font "
                        "'DejaVu Sans,9' fontscale {:g} linewidth {:g}",
                        delay_cs, int(f.width_in * kGifDensity), int(f.height_in * kGifDensity),
                        scale, scale),
            f);
}

namespace {

const char* const kFont = "font 'DejaVu Sans,9'";

std::string pdfTerminal(const Figure& f) {
  return fmt::format("set terminal pdfcairo size {}in,{}in {}", f.width_in, f.height_in, kFont);
}

// PNGs for slides: at least kPngMinWidth px wide, drawn as at 110 px/in and scaled up (fonts
// and lines with it), so that every PNG looks like its PDF
constexpr double kPngBaseDensity = 110.0;  // [px/in]
constexpr double kPngMinWidth = 1600.0;    // [px]

std::string pngTerminal(const Figure& f) {
  const double density = std::max(2 * kPngBaseDensity, kPngMinWidth / f.width_in);
  const double scale = density / kPngBaseDensity;
  return fmt::format(
      "set terminal pngcairo size {},{} {} fontscale {:.3f} linewidth {:.3f} pointscale {:.3f}",
      int(std::ceil(f.width_in * density)), int(std::ceil(f.height_in * density)), kFont, scale,
      scale, scale);
}

}  // namespace

void renderFigure(const fs::path& dir, const Figure& f) {
  renderOne(dir / (f.stem + ".pdf"), pdfTerminal(f), f);
  renderOne(dir / (f.stem + ".png"), pngTerminal(f), f);
}

void renderFigureFile(const fs::path& file, const Figure& f) {
  const std::string ext = file.extension().string();
  if (ext != ".png" && ext != ".pdf")
    throw PlotError(fmt::format("{}: the figure's file must end in .png or .pdf", file.string()));
  renderOne(file, ext == ".pdf" ? pdfTerminal(f) : pngTerminal(f), f);
}

}  // namespace cpgwalk
